// Ipopt on path-parameter problems with known optima (one joint, q = L s,
// constant inertia, no gravity, symmetric torque limit) and cross-checks of
// the sqrt devices and layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "catchopt/test_support/synthetic_data.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

constexpr double kL = 0.8, kInertia = 0.5, kTauMax = 2.0;
// Joint a_max = tau_max / I = 4 rad/s^2; T* = 2 sqrt(L / a_max).
const double kTimeOptimum = 2.0 * std::sqrt(kL * kInertia / kTauMax);

SolveResult solveVerified(const PathParameterData& data, const PathObjectiveSpec& objective,
                          const PathProblemOptions& options = {},
                          PathVerification* verification = nullptr) {
  auto problem = makePathParameterProblem(data, objective, options);
  IpoptSolver solver;
  SolveResult result = solver.solve(*problem);
  const PathVerification v = verifyAndDowngrade(*problem, result);
  if (verification != nullptr) *verification = v;
  return result;
}

TEST(IpoptKnownOptimum, TimeOptimalIsExactWhenTheSwitchIsAGridPoint) {
  // An even number of intervals puts s = 1/2 on the grid; dt = 2 ds /
  // (sqrt(b_i) + sqrt(b_{i+1})) is exact for constant a, so the discrete
  // optimum equals the continuous one.
  for (int N : {11, 31}) {
    PathVerification v;
    const SolveResult r = solveVerified(testing::lineData(N, kL, kInertia, kTauMax), {PathObjective::kTime}, {}, &v);
    ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.message;
    EXPECT_NEAR(r.objective_value, kTimeOptimum, 1e-6 * kTimeOptimum) << "N = " << N;
    EXPECT_NEAR(v.max_torque_violation, 0.0, 1e-6);
  }
}

TEST(IpoptKnownOptimum, TimeOptimalConvergesAtSecondOrderOtherwise) {
  // With an odd number of intervals the switch falls inside one; the optimum
  // is the symmetric motion that coasts through it,
  //   T = 2 sqrt((1 - ds) / a_path) + ds / sqrt(a_path (1 - ds))
  //     = T* + ds^2 / (4 sqrt(a_path)) + O(ds^3)   (docs/formulation.md).
  std::vector<double> errors, steps;
  for (int N : {8, 16, 32, 64}) {
    const SolveResult r = solveVerified(testing::lineData(N, kL, kInertia, kTauMax), {PathObjective::kTime});
    ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.message;
    const double ds = 1.0 / (N - 1);
    const double a_path = kTauMax / (kInertia * kL);
    errors.push_back(r.objective_value - kTimeOptimum);
    steps.push_back(ds);
    EXPECT_GT(errors.back(), -1e-7) << "a discrete motion cannot beat the continuous optimum";
    const double coasting = 2.0 * std::sqrt((1.0 - ds) / a_path) + ds / std::sqrt(a_path * (1.0 - ds));
    EXPECT_NEAR(r.objective_value, coasting, 1e-7) << "N = " << N;
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log(errors[k - 1] / errors[k]) / std::log(steps[k - 1] / steps[k]);
    EXPECT_NEAR(order, 2.0, 0.25) << "between N with ds = " << steps[k - 1] << " and " << steps[k];
  }
}

TEST(IpoptKnownOptimum, EnergyOptimalApproachesMinimumEffortRestToRest) {
  // min int (tau / tau_max)^2 dt for a double integrator over L in time T,
  // at rest at both ends: tau(t) = 6 I L / T^2 (1 - 2 t / T), so
  // E = 12 (I L)^2 / (tau_max^2 T^3). E falls with T, so T = T_catch.
  const double t_catch = 1.5;
  const double exact = 12.0 * std::pow(kInertia * kL, 2) / (kTauMax * kTauMax * std::pow(t_catch, 3));
  double previous_error = 1e9;
  for (int N : {25, 50, 100}) {
    PathParameterData d = testing::lineData(N, kL, kInertia, kTauMax);
    d.t_catch = t_catch;
    PathVerification v;
    const SolveResult r = solveVerified(d, {PathObjective::kEnergy}, {}, &v);
    ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.message;
    EXPECT_NEAR(v.duration, t_catch, 1e-6) << "T_catch must be active";
    const double error = std::abs(r.objective_value - exact) / exact;
    EXPECT_LT(error, previous_error) << "N = " << N;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.01);
}

TEST(IpoptKnownOptimum, TorqueLimitBelowGravityIsInfeasible) {
  PathParameterData d = testing::lineData(20, kL, kInertia, kTauMax);
  d.g_mid.setConstant(1.5 * kTauMax);  // the motor cannot even hold the arm
  d.g_grid.setConstant(1.5 * kTauMax);
  const SolveResult r = solveVerified(d, {PathObjective::kTime});
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.message;
}

TEST(IpoptDevices, FloorConvergesToSpeedVariablesAsEpsilonShrinks) {
  // The floor makes every dt_i a little short (sqrt(b + eps) > sqrt(b)),
  // most near b_end = 0, where sqrt(eps) is compared with sqrt(b_{N-2}). So
  // the verified objective approaches the speed-variable optimum as eps
  // shrinks, and an active T_catch is overrun by a vanishing amount.
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    PathParameterData d = testing::randomData(3, 30, 21);
    d.b_init = 0.5;
    d.b_end = 0.0;
    if (objective == PathObjective::kEnergy) d.t_catch = 2.5;
    const SolveResult reference = solveVerified(d, {objective});
    ASSERT_EQ(reference.status, SolveStatus::kOptimal) << reference.message;
    double previous_gap = 1e9, previous_overrun = 1e9;
    for (double eps : {1e-2, 1e-4, 1e-6, 1e-8}) {
      PathProblemOptions options;
      options.device = SqrtDevice::kFloor;
      options.floor_epsilon = eps;
      PathVerification v;
      const SolveResult r = solveVerified(d, {objective}, options, &v);
      ASSERT_TRUE(r.status == SolveStatus::kOptimal ||
                  (r.status == SolveStatus::kVerificationFailed && v.t_catch_violation > 0.0))
          << r.message << " eps = " << eps;
      const double gap = std::abs(r.objective_value - reference.objective_value) / reference.objective_value;
      if (objective == PathObjective::kTime) {
        // The time-optimal b is the largest profile the torque limits allow,
        // which does not depend on how dt is written: every eps finds it.
        EXPECT_LT(gap, 1e-6) << "eps = " << eps;
      } else {
        EXPECT_LT(gap, previous_gap) << "eps = " << eps;  // measured: about 4 sqrt(eps)
      }
      EXPECT_LE(v.t_catch_violation, previous_overrun) << "eps = " << eps;
      previous_gap = gap;
      previous_overrun = v.t_catch_violation;
    }
    EXPECT_LT(previous_gap, 1e-3) << toString(objective);
    if (objective == PathObjective::kEnergy) {
      EXPECT_LT(previous_overrun, 1e-3 * *d.t_catch);
    }
  }
}

TEST(IpoptDevices, EveryDeviceAndLayoutFindsTheSameOptimum) {
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    PathParameterData d = testing::randomData(2, 25, 31);
    d.b_init = 0.3;
    d.t_catch = 3.0;
    testing::setVelocityLimits(d, Eigen::Vector2d(1.5, 1.5));
    d.acceleration_limit = Eigen::Vector2d(6.0, 6.0);
    const SolveResult reference = solveVerified(d, {objective, 0.5});
    ASSERT_EQ(reference.status, SolveStatus::kOptimal) << reference.message;
    for (SqrtDevice device : {SqrtDevice::kSpeedVariables, SqrtDevice::kFloor}) {
      for (bool eliminate : {false, true}) {
        PathProblemOptions options;
        options.device = device;
        options.floor_epsilon = 1e-9;
        options.eliminate_acceleration = eliminate;
        const SolveResult r = solveVerified(d, {objective, 0.5}, options);
        ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.message;
        EXPECT_NEAR(r.objective_value, reference.objective_value, 1e-5 * reference.objective_value)
            << toString(objective) << " " << toString(device) << (eliminate ? " eliminated" : "");
      }
    }
  }
}

}  // namespace
}  // namespace catchopt
