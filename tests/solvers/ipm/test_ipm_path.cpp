// The ipm backend on the path-parameter problems: the double integrator's
// known optimum, the IRB 120 reference problems against Ipopt, an
// infeasible torque limit, and a warm-started re-solve.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/test_support/synthetic_data.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

SolveResult solveVerified(Solver& solver, const PathParameterData& data, const PathObjectiveSpec& objective) {
  auto problem = makePathParameterProblem(data, objective);
  SolveResult result = solver.solve(*problem);
  verifyAndDowngrade(*problem, result);
  return result;
}

TEST(IpmPath, DoubleIntegratorTimeOptimumIsTheBangBangTime) {
  constexpr double kL = 0.8, kInertia = 0.5, kTauMax = 2.0;
  const double optimum = 2.0 * std::sqrt(kL * kInertia / kTauMax);  // 2 sqrt(L / a_max)
  InteriorPointSolver solver;
  const SolveResult result = solveVerified(solver, testing::doubleIntegratorData(21, kL, kInertia, kTauMax), {PathObjective::kTime});
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, optimum, 1e-6);
}

TEST(IpmPath, ReferenceProblemsAgreeWithIpopt) {
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    for (int num_points : {10, 30, 50}) {
      const PathParameterData data = testing::referenceData(objective, num_points);
      InteriorPointSolver ipm;
      IpoptSolver ipopt;
      // Ipopt at its default tol = 1e-8 stops up to ~1.3e-6 (relative) above
      // the time-optimal value at N = 30 (the objective is steep near b = 0);
      // at 1e-10 it agrees with its own tighter solves to ~1e-8.
      ipopt.setOption("tol", "1e-10");
      const SolveResult ours = solveVerified(ipm, data, {objective});
      const SolveResult reference = solveVerified(ipopt, data, {objective});
      SCOPED_TRACE(std::string(objective == PathObjective::kTime ? "time" : "energy") + " N = " +
                   std::to_string(num_points));
      ASSERT_EQ(reference.status, SolveStatus::kOptimal) << reference.message;
      ASSERT_EQ(ours.status, SolveStatus::kOptimal) << ours.message;
      EXPECT_NEAR(ours.objective_value, reference.objective_value, 1e-6 * std::abs(reference.objective_value));
    }
  }
}

TEST(IpmPath, TorqueLimitBelowGravityIsInfeasible) {
  PathParameterData d = testing::lineData(20, 0.8, 0.5, 2.0);
  d.g_mid.setConstant(3.0);  // 1.5 tau_max: the motor cannot even hold the arm
  d.g_grid.setConstant(3.0);
  InteriorPointSolver solver;
  const SolveResult result = solveVerified(solver, d, {PathObjective::kTime});
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
}

TEST(IpmPath, WarmStartedResolveTakesFewerIterations) {
  const PathParameterData data = testing::referenceData(PathObjective::kEnergy, 30);
  PathParameterData shifted = data;
  // The next stage's problem differs a little: 1 % lower torque limits.
  shifted.tau_max *= 0.99;
  shifted.tau_min *= 0.99;
  InteriorPointSolver solver;
  const SolveResult cold = solveVerified(solver, data, {PathObjective::kEnergy});
  ASSERT_EQ(cold.status, SolveStatus::kOptimal) << cold.message;
  const SolveResult cold_shifted = solveVerified(solver, shifted, {PathObjective::kEnergy});
  ASSERT_EQ(cold_shifted.status, SolveStatus::kOptimal) << cold_shifted.message;
  solver.setWarmStart(cold);
  const SolveResult warm = solveVerified(solver, shifted, {PathObjective::kEnergy});
  ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
  EXPECT_LT(warm.iterations, cold_shifted.iterations);
  EXPECT_NEAR(warm.objective_value, cold_shifted.objective_value, 1e-6 * std::abs(cold_shifted.objective_value));
}

}  // namespace
}  // namespace catchopt
