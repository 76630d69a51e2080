// The verifier on solutions built by hand: the exact discrete bang-bang
// motion of the one-joint line (known T), and broken copies of it.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/test_support/synthetic_data.hpp"

namespace catchopt {
namespace {

// L = 0.8 rad, I = 0.5 kg m^2, tau_max = 2 Nm: joint a_max = 4 rad/s^2, path
// a_max = 5 1/s^2, T* = 2 sqrt(L / a_max) = 0.8944 s.
constexpr double kL = 0.8, kInertia = 0.5, kTauMax = 2.0;

// Full acceleration to s = 1/2, full braking after: with an even number of
// intervals the switch is a grid point and the discrete motion is exact.
void bangBang(const PathParameterData& d, Eigen::VectorXd& a, Eigen::VectorXd& b) {
  const int K = d.numIntervals();
  const double a_path = kTauMax / (kInertia * kL);
  a.resize(K);
  b.resize(K + 1);
  b[0] = 0.0;
  for (int i = 0; i < K; ++i) {
    a[i] = (i < K / 2) ? a_path : -a_path;
    b[i + 1] = b[i] + 2.0 * a[i] * d.ds;
  }
  b[K] = 0.0;  // exact, not -1e-17
}

TEST(PathVerifier, ExactBangBangPassesWithTheKnownDuration) {
  const PathParameterData d = testing::lineData(21, kL, kInertia, kTauMax);
  Eigen::VectorXd a, b;
  bangBang(d, a, b);
  const PathVerification v = verifyPathSolution(d, {PathObjective::kTime}, a, b);
  EXPECT_TRUE(v.passed) << v.failure;
  EXPECT_NEAR(v.duration, 2.0 * std::sqrt(kL * kInertia / kTauMax), 1e-12);
  // E = sum (tau/tau_max)^2 dt = T for a bang-bang motion at the limit.
  EXPECT_NEAR(v.energy, v.duration, 1e-12);
  EXPECT_NEAR(v.max_torque_violation, 0.0, 1e-12);
  EXPECT_EQ(v.min_b, 0.0);
  EXPECT_LE(v.max_dynamics_residual, 1e-14);
}

TEST(PathVerifier, FlagsAHandBrokenSolution) {
  PathParameterData d = testing::lineData(21, kL, kInertia, kTauMax);
  Eigen::VectorXd a, b;
  bangBang(d, a, b);
  // 10 % more acceleration than the motor gives, with b left as it was.
  Eigen::VectorXd a_broken = 1.1 * a;
  PathVerification v = verifyPathSolution(d, {PathObjective::kTime}, a_broken, b);
  EXPECT_FALSE(v.passed);
  EXPECT_NEAR(v.max_torque_violation, 0.2, 1e-12);
  EXPECT_NEAR(v.max_relative_torque_violation, 0.1, 1e-12);
  EXPECT_GT(v.max_dynamics_residual, 1e-3);
  // A negative b.
  Eigen::VectorXd b_negative = b;
  b_negative[5] = -0.01;
  EXPECT_FALSE(verifyPathSolution(d, {PathObjective::kTime}, a, b_negative).passed);
  // A missed T_catch.
  d.t_catch = 0.5;
  v = verifyPathSolution(d, {PathObjective::kTime}, a, b);
  EXPECT_FALSE(v.passed);
  EXPECT_NEAR(v.t_catch_violation, v.duration - 0.5, 1e-12);
}

TEST(PathVerifier, GridTorqueIsADiagnosticOnly) {
  // With a Coriolis-like term the torque at the grid points differs from the
  // midpoint torque; a limit met at the midpoints must pass regardless.
  PathParameterData d = testing::lineData(21, kL, kInertia, kTauMax);
  d.c_grid.setConstant(0.3);
  d.c_mid.setConstant(0.0);
  Eigen::VectorXd a, b;
  bangBang(d, a, b);
  const PathVerification v = verifyPathSolution(d, {PathObjective::kTime}, a, b);
  EXPECT_TRUE(v.passed) << v.failure;
  EXPECT_GT(v.max_grid_torque_violation, 0.0);
}

TEST(PathVerifier, DowngradesAClaimedOptimumThatFails) {
  const PathParameterData d = testing::lineData(21, kL, kInertia, kTauMax);
  auto problem = makePathParameterProblem(d, {PathObjective::kTime});
  Eigen::VectorXd a, b;
  bangBang(d, a, b);
  SolveResult good;
  good.status = SolveStatus::kOptimal;
  good.x = problem->pack(a, b);
  verifyAndDowngrade(*problem, good);
  EXPECT_EQ(good.status, SolveStatus::kOptimal);
  EXPECT_NEAR(good.objective_value, 2.0 * std::sqrt(kL * kInertia / kTauMax), 1e-12);
  EXPECT_EQ(good.diagnostics.at("verify.passed"), 1.0);

  SolveResult bad = good;
  bad.x = problem->pack(1.1 * a, b);
  verifyAndDowngrade(*problem, bad);
  EXPECT_EQ(bad.status, SolveStatus::kVerificationFailed);
  EXPECT_NE(bad.message.find("torque"), std::string::npos);

  SolveResult none;
  none.status = SolveStatus::kInfeasible;
  verifyAndDowngrade(*problem, none);
  EXPECT_EQ(none.status, SolveStatus::kInfeasible);
  EXPECT_TRUE(none.diagnostics.empty());
}

}  // namespace
}  // namespace catchopt
