// The dynamics algorithms do not allocate once Data exists. Every heap
// allocation is counted for this test program only
// (catchopt/test_support/allocation_counter.hpp: malloc replaced, or the
// sanitizer's allocation hooks under AddressSanitizer).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/test_support/allocation_counter.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

TEST(NoAllocation, AlgorithmsDoNotAllocateOnceDataExists) {
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(30);
  const auto [q, qd, qdd] = test::randomState(model, rng, 2.0, 5.0);
  Eigen::MatrixXd J(6, model.nq);
  const CubicPath path(q, test::randomConfiguration(model, rng), qd, Eigen::VectorXd::Zero(model.nq));
  const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(50, 0.0, 1.0);
  PathDynamicsCoefficients coefficients;
  coefficients.resize(model.nq, 50);

  const long before = test::allocationCount();
  double energy = 0.0;
  forwardKinematics(model, data, q);
  computeJacobian(model, data, q, model.nq, J);
  rnea(model, data, q, qd, qdd);
  rneaNoGravity(model, data, q, qd, qdd);
  crba(model, data, q);
  computeGravity(model, data, q);
  computeCoriolisMatrix(model, data, q, qd);
  computeFriction(model, data, qd);
  forwardDynamics(model, data, q, qd, qdd);
  energy += kineticEnergy(model, data, q, qd);
  energy += potentialEnergy(model, data, q);
  computePathDynamics(model, data, path, grid, coefficients);
  const long after = test::allocationCount();

  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(energy));
  // The counter works: an Eigen temporary of dynamic size allocates, and so
  // does operator new.
  const long probe = test::allocationCount();
  const Eigen::VectorXd copy = data.M * qd;
  EXPECT_GT(test::allocationCount(), probe);
  EXPECT_TRUE(copy.allFinite());
  const long probe_new = test::allocationCount();
  const auto boxed = std::make_unique<double>(1.0);
  EXPECT_GT(test::allocationCount(), probe_new);
  EXPECT_EQ(*boxed, 1.0);
}

}  // namespace
}  // namespace catchopt
