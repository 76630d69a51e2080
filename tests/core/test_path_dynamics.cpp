// Path dynamics coefficients (the fused recursion against the three-pass
// reference, CRBA and the Coriolis matrix) and CubicPath.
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

// The IRB 120 with a rotor inertia on every joint, so that the armature
// terms (armature q' in m, armature q'' in c) are exercised.
Model irb120WithArmature() {
  Model model = test::irb120();
  model.armature = (Eigen::VectorXd(6) << 0.9, 1.1, 0.4, 0.05, 0.06, 0.02).finished();
  return model;
}

// Largest entry of |a - b| relative to max(1, |b|) (torques in Nm).
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).array().abs() / b.array().abs().max(1.0)).maxCoeff();
}

TEST(PathDynamics, FusedRecursionEqualsTheThreePassReferenceOnRandomPaths) {
  for (const bool armature : {false, true}) {
    const Model model = armature ? irb120WithArmature() : test::irb120();
    Data data(model);
    std::mt19937 rng(armature ? 31 : 30);
    for (int trial = 0; trial < 20; ++trial) {
      const CubicPath path = randomPath(model, rng);
      Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(13, 0.0, 1.0);
      s.segment(1, 11) += test::randomVector(11, 0.03, rng);  // off the even grid too
      PathDynamicsCoefficients fused, reference;
      computePathDynamics(model, data, path, s, fused);
      computePathDynamicsThreePass(model, data, path, s, reference);
      EXPECT_EQ(fused.q, reference.q);
      EXPECT_EQ(fused.dq, reference.dq);
      EXPECT_EQ(fused.fv, reference.fv);
      EXPECT_LT(relativeDifference(fused.m, reference.m), 1e-12) << "trial " << trial;
      EXPECT_LT(relativeDifference(fused.c, reference.c), 1e-12) << "trial " << trial;
      EXPECT_LT(relativeDifference(fused.g, reference.g), 1e-12) << "trial " << trial;
      // Independently of RNEA: m = M q' (CRBA), c = M q'' + C(q, q') q'
      // (the Coriolis matrix), g = G + Fs sgn(q').
      for (int k = 0; k < s.size(); ++k) {
        const Eigen::VectorXd q = fused.q.col(k), dq = fused.dq.col(k), ddq = fused.ddq.col(k);
        crba(model, data, q);
        const Eigen::MatrixXd M = data.M;
        computeCoriolisMatrix(model, data, q, dq);
        computeGravity(model, data, q);
        Eigen::VectorXd g = data.g;
        for (int j = 0; j < model.nq; ++j) {
          g[j] += model.coulomb_friction[j] * (dq[j] > 0 ? 1.0 : (dq[j] < 0 ? -1.0 : 0.0));
        }
        EXPECT_LT(relativeDifference(fused.m.col(k), M * dq), 1e-12);
        EXPECT_LT(relativeDifference(fused.c.col(k), M * ddq + data.C * dq), 1e-12);
        EXPECT_LT(relativeDifference(fused.g.col(k), g), 1e-12);
      }
    }
  }
}

TEST(PathDynamics, FusedRecursionKeepsTheArmatureOutOfTheGravityTerm) {
  const Model geared = irb120WithArmature(), bare = test::irb120();
  Data geared_data(geared), bare_data(bare);
  std::mt19937 rng(32);
  const CubicPath path = randomPath(bare, rng);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(9, 0.0, 1.0);
  PathDynamicsCoefficients with, without;
  computePathDynamics(geared, geared_data, path, s, with);
  computePathDynamics(bare, bare_data, path, s, without);
  const Eigen::ArrayXd armature = geared.armature.array();
  EXPECT_LT(relativeDifference(with.m, without.m + (with.dq.array().colwise() * armature).matrix()), 1e-12);
  EXPECT_LT(relativeDifference(with.c, without.c + (with.ddq.array().colwise() * armature).matrix()), 1e-12);
  EXPECT_LT(relativeDifference(with.g, without.g), 1e-12);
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
  EXPECT_THROW(computePathDynamicsThreePass(model, data, path, Eigen::VectorXd::Zero(3), out), std::invalid_argument);
}

}  // namespace
}  // namespace catchopt
