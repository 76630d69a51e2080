// PathParameterProblem::update: the numbers of new data with the structure
// kept (setup once, update many times), nothing allocated in update or in
// any evaluation, and a refused update leaves the problem as it was. Every
// heap allocation is counted for this test program only
// (catchopt/test_support/allocation_counter.hpp: malloc replaced, or the
// sanitizer's allocation hooks under AddressSanitizer).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/test_support/allocation_counter.hpp"
#include "catchopt/test_support/synthetic_data.hpp"

namespace catchopt {
namespace {

// Every number a backend reads from a problem, at x, in preallocated storage.
struct Snapshot {
  explicit Snapshot(const NonlinearProgram& p)
      : x_lower(p.numVariables()), x_upper(p.numVariables()), g_lower(p.numConstraints()),
        g_upper(p.numConstraints()), gradient(p.numVariables()), g(p.numConstraints()),
        jacobian(p.jacobianStructure().size()), hessian(p.hessianStructure().size()), r(p.numResiduals()),
        residual_jacobian(p.residualJacobianStructure().size()), multipliers(p.numConstraints()) {
    multipliers.setLinSpaced(-1.0, 2.0);
  }
  void take(const NonlinearProgram& p, const Eigen::VectorXd& x) {
    p.variableBounds(x_lower, x_upper);
    p.constraintBounds(g_lower, g_upper);
    f = p.objective(x);
    p.objectiveGradient(x, gradient);
    p.constraints(x, g);
    p.jacobianValues(x, jacobian);
    p.hessianValues(x, 0.7, multipliers, hessian);
    p.residuals(x, r);
    p.residualJacobianValues(x, residual_jacobian);
  }
  bool operator==(const Snapshot& o) const {
    return x_lower == o.x_lower && x_upper == o.x_upper && g_lower == o.g_lower && g_upper == o.g_upper &&
           f == o.f && gradient == o.gradient && g == o.g && jacobian == o.jacobian && hessian == o.hessian &&
           r == o.r && residual_jacobian == o.residual_jacobian;
  }
  Eigen::VectorXd x_lower, x_upper, g_lower, g_upper;
  double f = 0.0;
  Eigen::VectorXd gradient, g, jacobian, hessian, r, residual_jacobian, multipliers;
};

PathParameterData limitedData(unsigned seed, double s_begin = 0.0) {
  PathParameterData d = testing::randomData(3, 12, seed);
  if (s_begin > 0.0) {
    d.s_begin = s_begin;
    d.ds = (1.0 - s_begin) / (d.num_points - 1);
  }
  d.b_init = 0.6;
  d.b_end = 0.0;
  d.t_catch = 2.0;
  testing::setVelocityLimits(d, Eigen::Vector3d(3.0, 4.0, 5.0));
  d.acceleration_limit = Eigen::Vector3d(10.0, 12.0, 14.0);
  return d;
}

class ProblemUpdate : public ::testing::TestWithParam<std::tuple<SqrtDevice, bool>> {
 protected:
  PathProblemOptions options() const {
    PathProblemOptions o;
    o.device = std::get<0>(GetParam());
    o.eliminate_acceleration = std::get<1>(GetParam());
    return o;
  }
  Eigen::VectorXd point(const PathParameterProblem& p) const {
    Eigen::VectorXd x(p.numVariables());
    p.startingPoint(x);
    return x.array() + 0.05;  // off the boundary values, inside the domain
  }
};

TEST_P(ProblemUpdate, GivesTheNumbersOfAFreshProblemWithoutAllocating) {
  const PathObjectiveSpec objective{PathObjective::kTimeEnergy, 0.4};
  auto problem = makePathParameterProblem(limitedData(1), objective, options());
  const PathParameterData next = limitedData(2, 0.1);
  const auto fresh = makePathParameterProblem(next, objective, options());
  const Eigen::VectorXd x = point(*fresh);
  Snapshot updated(*problem), expected(*fresh);
  expected.take(*fresh, x);

  const long before = test::allocationCount();
  const bool accepted = problem->update(next);
  updated.take(*problem, x);
  const long after = test::allocationCount();

  ASSERT_TRUE(accepted);
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(updated == expected) << "update must give exactly the numbers of a problem built from the data";
  EXPECT_EQ(problem->data().s_begin, 0.1);
  // The counter works: an Eigen temporary of dynamic size allocates.
  const long probe = test::allocationCount();
  const Eigen::VectorXd copy = 2.0 * x;
  EXPECT_GT(test::allocationCount(), probe);
  EXPECT_TRUE(copy.allFinite());
}

TEST_P(ProblemUpdate, ADifferentStructureIsRefusedAndChangesNothing) {
  const PathParameterData data = limitedData(3);
  auto problem = makePathParameterProblem(data, {PathObjective::kEnergy}, options());
  const Eigen::VectorXd x = point(*problem);
  Snapshot before(*problem), after(*problem);
  before.take(*problem, x);

  PathParameterData other = testing::randomData(3, 13, 4);  // N differs
  other.t_catch = 2.0;
  EXPECT_FALSE(problem->update(other));
  other = limitedData(4);
  other.t_catch.reset();
  EXPECT_FALSE(problem->update(other));
  other = limitedData(4);
  other.b_end.reset();
  EXPECT_FALSE(problem->update(other));
  other = limitedData(4);
  other.acceleration_limit.resize(0);  // a kind that emits no rows now
  EXPECT_FALSE(problem->update(other));
  other = limitedData(4);
  other.velocity_limit.resize(0);
  EXPECT_FALSE(problem->update(other));

  // b_init above the speed limit: no error, the problem knows it is
  // infeasible until an update brings b_init back under the bound.
  other = limitedData(4);
  other.b_init = 100.0;
  EXPECT_FALSE(makePathParameterProblem(other, {PathObjective::kEnergy}, options())->knownInfeasibility().empty());
  auto flipped = makePathParameterProblem(data, {PathObjective::kEnergy}, options());
  ASSERT_TRUE(flipped->update(other));
  EXPECT_FALSE(flipped->knownInfeasibility().empty());
  other.b_init = 0.6;
  ASSERT_TRUE(flipped->update(other));
  EXPECT_TRUE(flipped->knownInfeasibility().empty());
  other.tau_min[0] = other.tau_max[0];  // malformed
  EXPECT_THROW(problem->update(other), InputError);

  after.take(*problem, x);
  EXPECT_TRUE(after == before);
  EXPECT_EQ(problem->data().b_init, data.b_init);
}

INSTANTIATE_TEST_SUITE_P(EveryDeviceAndLayout, ProblemUpdate,
                         ::testing::Combine(::testing::Values(SqrtDevice::kSpeedVariables, SqrtDevice::kFloor),
                                            ::testing::Bool()));

}  // namespace
}  // namespace catchopt
