// IpoptSolver: options, statuses, warm start and silence.
#include <gtest/gtest.h>

#include <string>

#include "catchopt/test_support/synthetic_data.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

PathParameterData energyCase(int N = 30) {
  PathParameterData d = testing::randomData(3, N, 41);
  d.b_init = 0.5;
  d.t_catch = 2.0;
  return d;
}

TEST(IpoptOptions, DefaultsAreValidAndTextMapsOntoFields) {
  IpoptSolver::Options defaults;
  std::string error;
  EXPECT_TRUE(defaults.IsValid(&error)) << error;
  IpoptSolver solver;
  solver.setOption("tol", "1e-9");
  solver.setOption("max_iter", "77");
  solver.setOption("mu_strategy", "monotone");
  solver.setOption("warm_start", "false");
  EXPECT_EQ(solver.getOptions().tolerance, 1e-9);
  EXPECT_EQ(solver.getOptions().max_iterations, 77);
  EXPECT_EQ(solver.getOptions().mu_strategy, "monotone");
  EXPECT_FALSE(solver.getOptions().warm_start);
  EXPECT_EQ(solver.options().at("max_iter"), "77");
  // Every key options() lists is accepted back.
  IpoptSolver other;
  for (const auto& [key, value] : solver.options()) other.setOption(key, value);
  EXPECT_EQ(other.options(), solver.options());
}

TEST(IpoptOptions, UnknownKeysAndBadValuesAreRefusedByName) {
  IpoptSolver solver;
  try {
    solver.setOption("tolerance_typo", "1");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance_typo"), std::string::npos);
  }
  EXPECT_THROW(solver.setOption("tol", "abc"), InputError);
  EXPECT_THROW(solver.setOption("tol", "-1"), InputError);
  EXPECT_THROW(solver.setOption("max_iter", "1.5"), InputError);
  EXPECT_THROW(solver.setOption("mu_strategy", "fast"), InputError);
  EXPECT_THROW(solver.setOption("hessian_approximation", "bfgs"), InputError);
  EXPECT_EQ(solver.getOptions().tolerance, IpoptSolver::Options{}.tolerance) << "a refused value changes nothing";
  IpoptSolver::Options bad;
  bad.print_level = 13;
  EXPECT_THROW(IpoptSolver{bad}, InputError);
}

TEST(IpoptSolver, PrintsNothingByDefault) {
  auto problem = makePathParameterProblem(energyCase(), {PathObjective::kEnergy});
  IpoptSolver solver;
  ::testing::internal::CaptureStdout();
  const SolveResult r = solver.solve(*problem);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(r.status, SolveStatus::kOptimal) << r.message;
  EXPECT_EQ(out, "");
}

TEST(IpoptSolver, ReportsIpoptStatusBesideTheNormalizedOne) {
  auto problem = makePathParameterProblem(energyCase(), {PathObjective::kEnergy});
  IpoptSolver solver;
  SolveResult r = solver.solve(*problem);
  EXPECT_EQ(r.status, SolveStatus::kOptimal);
  EXPECT_EQ(r.solver, "ipopt");
  EXPECT_EQ(r.solver_status, "Solve_Succeeded");
  EXPECT_EQ(r.solver_status_code, 0);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.multipliers.size(), problem->numConstraints());
  EXPECT_EQ(r.lower_bound_multipliers.size(), problem->numVariables());
  verifyAndDowngrade(*problem, r);
  EXPECT_EQ(r.status, SolveStatus::kOptimal) << r.message;

  solver.setOption("max_iter", "2");
  const SolveResult limited = solver.solve(*problem);
  EXPECT_EQ(limited.status, SolveStatus::kIterationLimit);
  EXPECT_EQ(limited.solver_status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(limited.solver_status_code, -1);
}

TEST(IpoptSolver, LimitedMemoryHessianFindsTheSameOptimum) {
  auto problem = makePathParameterProblem(energyCase(), {PathObjective::kEnergy});
  IpoptSolver exact;
  IpoptSolver lbfgs;
  lbfgs.setOption("hessian_approximation", "limited-memory");
  const SolveResult a = exact.solve(*problem), b = lbfgs.solve(*problem);
  ASSERT_EQ(a.status, SolveStatus::kOptimal);
  ASSERT_EQ(b.status, SolveStatus::kOptimal) << b.message;
  EXPECT_NEAR(a.objective_value, b.objective_value, 1e-5 * a.objective_value);
}

TEST(IpoptSolver, WarmStartFromTheOptimumConvergesInFewerIterations) {
  auto problem = makePathParameterProblem(energyCase(), {PathObjective::kEnergy});
  IpoptSolver solver;
  const SolveResult cold = solver.solve(*problem);
  ASSERT_EQ(cold.status, SolveStatus::kOptimal);
  solver.setWarmStart(cold);
  const SolveResult warm = solver.solve(*problem);
  ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
  EXPECT_EQ(warm.diagnostics.at("ipopt.warm_start"), 1.0);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.objective_value, cold.objective_value, 1e-6 * cold.objective_value);
  // A warm start of another size is ignored, not misused.
  auto bigger = makePathParameterProblem(energyCase(40), {PathObjective::kEnergy});
  const SolveResult other = solver.solve(*bigger);
  EXPECT_EQ(other.status, SolveStatus::kOptimal);
  EXPECT_EQ(other.diagnostics.at("ipopt.warm_start"), 0.0);
}

}  // namespace
}  // namespace catchopt
