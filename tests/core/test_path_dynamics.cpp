// Path dynamics coefficients and CubicPath.
#include <gtest/gtest.h>

#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

CubicPath randomPath(const Model& model, std::mt19937& rng) {
  return CubicPath(test::randomConfiguration(model, rng), test::randomConfiguration(model, rng),
                   test::randomVector(model.nq, 1.0, rng), test::randomVector(model.nq, 1.0, rng));
}

TEST(CubicPath, MeetsItsFourConditionsAndItsDerivatives) {
  std::mt19937 rng(20);
  const Eigen::VectorXd q0 = test::randomVector(6, 1.0, rng), q1 = test::randomVector(6, 1.0, rng);
  const Eigen::VectorXd d0 = test::randomVector(6, 1.0, rng), d1 = test::randomVector(6, 1.0, rng);
  const CubicPath path(q0, q1, d0, d1);
  Eigen::VectorXd q(6), dq(6), ddq(6);
  path.evaluate(0.0, q, dq, ddq);
  EXPECT_LT((q - q0).norm(), 1e-15);
  EXPECT_LT((dq - d0).norm(), 1e-15);
  path.evaluate(1.0, q, dq, ddq);
  EXPECT_LT((q - q1).norm(), 1e-14);
  EXPECT_LT((dq - d1).norm(), 1e-14);
  const double h = 1e-6;
  for (double s : {0.1, 0.37, 0.8}) {
    Eigen::VectorXd qp(6), dqp(6), qm(6), dqm(6), unused(6);
    path.evaluate(s + h, qp, dqp, unused);
    path.evaluate(s - h, qm, dqm, unused);
    path.evaluate(s, q, dq, ddq);
    EXPECT_LT(((qp - qm) / (2 * h) - dq).norm(), 1e-8);
    EXPECT_LT(((dqp - dqm) / (2 * h) - ddq).norm(), 1e-8);
  }
}

TEST(CubicPath, RefusesBadSizesAndNonFiniteValues) {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(CubicPath(v, Eigen::VectorXd::Zero(2), v, v), InputError);
  EXPECT_THROW(CubicPath(Eigen::VectorXd(), Eigen::VectorXd(), Eigen::VectorXd(), Eigen::VectorXd()), InputError);
  Eigen::VectorXd nan = v;
  nan[1] = std::nan("");
  EXPECT_THROW(CubicPath(v, v, nan, v), InputError);
  Eigen::VectorXd inf = v;
  inf[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(CubicPath(v, inf, v, v), InputError);
  const CubicPath path(v, v, v, v);
  Eigen::VectorXd q(3), dq(3), ddq(3), small(2);
  EXPECT_THROW(path.evaluate(1.5, q, dq, ddq), std::invalid_argument);
  EXPECT_THROW(path.evaluate(0.5, small, dq, ddq), std::invalid_argument);
}

TEST(PathDynamics, CoefficientsEqualExplicitProducts) {
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(21);
  const CubicPath path = randomPath(model, rng);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  PathDynamicsCoefficients out;
  computePathDynamics(model, data, path, s, out);
  ASSERT_EQ(out.m.cols(), 11);
  for (int k = 0; k < s.size(); ++k) {
    const Eigen::VectorXd q = out.q.col(k), dq = out.dq.col(k), ddq = out.ddq.col(k);
    crba(model, data, q);
    const Eigen::MatrixXd M = data.M;
    computeCoriolisMatrix(model, data, q, dq);
    computeGravity(model, data, q);
    EXPECT_LT((out.m.col(k) - M * dq).norm(), 1e-10);
    EXPECT_LT((out.c.col(k) - (M * ddq + data.C * dq)).norm(), 1e-10);
    Eigen::VectorXd g = data.g;
    for (int j = 0; j < model.nq; ++j) g[j] += model.coulomb_friction[j] * (dq[j] > 0 ? 1.0 : (dq[j] < 0 ? -1.0 : 0.0));
    EXPECT_LT((out.g.col(k) - g).norm(), 1e-10);
    EXPECT_LT((out.fv.col(k) - model.viscous_friction.cwiseProduct(dq)).norm(), 1e-14);
  }
}

TEST(PathDynamics, AffineFormEqualsRneaAlongATimedPath) {
  // s(t) = 3 t^2 - 2 t^3 on t in [0, 1]: tau = m s'' + c s'^2 + g (+ fv s')
  // must equal RNEA plus friction at qd = q' s', qdd = q' s'' + q'' s'^2.
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(22);
  const CubicPath path = randomPath(model, rng);
  PathDynamicsCoefficients out;
  for (double t : {0.05, 0.3, 0.5, 0.71, 0.95}) {
    const double s = 3 * t * t - 2 * t * t * t, sd = 6 * t - 6 * t * t, sdd = 6 - 12 * t;
    computePathDynamics(model, data, path, Eigen::VectorXd::Constant(1, s), out);
    const Eigen::VectorXd tau_path = out.m.col(0) * sdd + out.c.col(0) * sd * sd + out.g.col(0) + out.fv.col(0) * sd;
    const Eigen::VectorXd qd = out.dq.col(0) * sd, qdd = out.dq.col(0) * sdd + out.ddq.col(0) * sd * sd;
    rnea(model, data, out.q.col(0), qd, qdd);
    const Eigen::VectorXd tau = data.tau;
    computeFriction(model, data, qd);
    EXPECT_LT((tau_path - tau - data.friction).norm(), 1e-10 * (1.0 + tau.norm()));
  }
}

TEST(PathDynamics, StationaryJointCarriesNoCoulombTorque) {
  const Model& model = test::irb120();
  Data data(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), q1 = q0;
  q1[1] = 0.5;  // only joint 2 moves
  const CubicPath path(q0, q1, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  PathDynamicsCoefficients out;
  computePathDynamics(model, data, path, Eigen::VectorXd::Constant(1, 0.5), out);
  computeGravity(model, data, out.q.col(0));
  EXPECT_NEAR(out.g(0, 0), data.g[0], 1e-14);
  EXPECT_NEAR(out.g(1, 0), data.g[1] + model.coulomb_friction[1], 1e-12);
}

TEST(PathDynamics, RefusesAPathOfTheWrongDimension) {
  const Model& model = test::irb120();
  Data data(model);
  const CubicPath path(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Ones(5), Eigen::VectorXd::Zero(5),
                       Eigen::VectorXd::Zero(5));
  PathDynamicsCoefficients out;
  EXPECT_THROW(computePathDynamics(model, data, path, Eigen::VectorXd::Zero(3), out), std::invalid_argument);
}

}  // namespace
}  // namespace catchopt
