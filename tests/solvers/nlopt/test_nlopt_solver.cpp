// NloptSolver on problems with known optima, on an infeasible problem, on a
// failing objective, and on requests it must refuse.

#include <gtest/gtest.h>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/nlopt_solver.hpp"
#include "catchopt/test_support/small_problem_checks.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

NloptSolver withAlgorithm(const std::string& algorithm, const std::string& local = "lbfgs") {
  NloptSolver solver;
  solver.setOption("algorithm", algorithm);
  solver.setOption("local_algorithm", local);
  if (algorithm.rfind("auglag", 0) == 0) {
    // The outer AUGLAG loop needs the looser tolerances of its L-BFGS
    // subproblems (documented at Options::xtol_rel).
    solver.setOption("xtol_rel", "1e-8");
    solver.setOption("ftol_rel", "1e-10");
  }
  return solver;
}

TEST(NloptOptions, DefaultsAreValidAndDocumented) {
  NloptSolver::Options options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  EXPECT_EQ(options.algorithm, "slsqp");
  const auto text = NloptSolver().options();
  EXPECT_EQ(text.at("algorithm"), "slsqp");
  EXPECT_EQ(text.at("local_algorithm"), "lbfgs");
  EXPECT_EQ(text.size(), 9u);
}

TEST(NloptOptions, IsValidRejectsBadFields) {
  std::string error;
  NloptSolver::Options options;
  options.algorithm = "cobyla";
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("cobyla"), std::string::npos);
  options = {};
  options.constraint_tolerance = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  options = {};
  options.xtol_rel = 0.0;
  options.ftol_rel = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  options = {};
  options.max_evaluations = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THROW(NloptSolver{options}, InputError);
}

TEST(NloptOptions, SetOptionRefusesUnknownKeysAndBadValues) {
  NloptSolver solver;
  expectOptionsRefused(solver, {{"tolerance", "1e-6"},
                                {"xtol_rel", "small"},
                                {"xtol_rel", "1e-6x"},
                                {"xtol_rel", "-1"},
                                {"max_evaluations", "2.5"},
                                {"algorithm", "nelder-mead"}});
  // A refused value leaves the options as they were.
  EXPECT_EQ(solver.getOptions().algorithm, "slsqp");
  solver.setOption("max_evaluations", "123");
  solver.setOption("ftol_rel", "1e-9");
  EXPECT_EQ(solver.getOptions().max_evaluations, 123);
  EXPECT_DOUBLE_EQ(solver.getOptions().ftol_rel, 1e-9);
  EXPECT_EQ(solver.options().at("max_evaluations"), "123");
}

TEST(NloptSolver, SlsqpSolvesHs071) {
  NloptSolver solver;
  const SolveResult result = solver.solve(Hs071());
  expectHs071Optimum(result, 1e-6, 1e-4);
  EXPECT_EQ(result.solver, "nlopt");
  EXPECT_GE(result.solver_status_code, 1);
}

TEST(NloptSolver, AuglagWithLbfgsSolvesHs071) {
  NloptSolver solver = withAlgorithm("auglag");
  const SolveResult result = solver.solve(Hs071());
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, Hs071::kOptimum, 1e-4);
}

TEST(NloptSolver, InequalityOnlyAlgorithmsSolveTheDiscProblem) {
  // Fixed variable, two-sided row and a nonlinear inequality.
  for (const std::string algorithm : {"slsqp", "mma", "ccsaq", "auglag"}) {
    NloptSolver solver = withAlgorithm(algorithm);
    const SolveResult result = solver.solve(DiscLeastSquares());
    ASSERT_EQ(result.status, SolveStatus::kOptimal) << algorithm << ": " << result.message;
    EXPECT_NEAR(result.objective_value, DiscLeastSquares::optimum(), 1e-5) << algorithm;
    EXPECT_LT((result.x - DiscLeastSquares::solution()).cwiseAbs().maxCoeff(), 1e-3) << algorithm;
    EXPECT_EQ(result.x[2], 0.5) << algorithm << ": the fixed variable must stay at its bound exactly";
  }
}

TEST(NloptSolver, EqualityConstrainedProjection) {
  for (const std::string algorithm : {"slsqp", "auglag", "auglag_eq"}) {
    NloptSolver solver = withAlgorithm(algorithm);
    const SolveResult result = solver.solve(SimplexProjection());
    ASSERT_EQ(result.status, SolveStatus::kOptimal) << algorithm << ": " << result.message;
    EXPECT_NEAR(result.objective_value, SimplexProjection::kOptimum, 1e-5) << algorithm;
    EXPECT_NEAR(result.x[0], 0.75, 1e-3) << algorithm;
    EXPECT_NEAR(result.x[2], 0.0, 1e-6) << algorithm;
  }
}

TEST(NloptSolver, RefusesEqualitiesForMmaAndCcsaq) {
  for (const std::string algorithm : {"mma", "ccsaq"}) {
    NloptSolver solver = withAlgorithm(algorithm);
    EXPECT_FALSE(solver.capabilities().equality_constraints);
    const SolveResult result = solver.solve(Hs071());
    EXPECT_EQ(result.status, SolveStatus::kUnsupported) << algorithm;
    EXPECT_NE(result.message.find("equality"), std::string::npos) << result.message;
    EXPECT_FALSE(result.hasSolution());
  }
}

TEST(NloptSolver, RefusesInequalitiesForAuglagEqWithLbfgs) {
  NloptSolver solver = withAlgorithm("auglag_eq", "lbfgs");
  const SolveResult result = solver.solve(DiscLeastSquares());
  EXPECT_EQ(result.status, SolveStatus::kUnsupported);
  EXPECT_NE(result.message.find("inequality"), std::string::npos) << result.message;
  // With a local algorithm that takes inequalities it solves it.
  NloptSolver with_mma = withAlgorithm("auglag_eq", "mma");
  const SolveResult solved = with_mma.solve(DiscLeastSquares());
  ASSERT_EQ(solved.status, SolveStatus::kOptimal) << solved.message;
  EXPECT_NEAR(solved.objective_value, DiscLeastSquares::optimum(), 1e-5);
}

TEST(NloptSolver, InfeasibleProblemIsNotReportedOptimal) {
  for (const std::string algorithm : {"slsqp", "mma", "auglag"}) {
    NloptSolver solver = withAlgorithm(algorithm);
    solver.setOption("max_evaluations", "2000");
    const SolveResult result = solver.solve(InfeasibleDisc());
    EXPECT_NE(result.status, SolveStatus::kOptimal) << algorithm << ": " << result.message;
    EXPECT_TRUE(result.status == SolveStatus::kSolverError || result.status == SolveStatus::kIterationLimit)
        << algorithm << ": " << toString(result.status) << " " << result.message;
    EXPECT_FALSE(result.message.empty());
  }
}

TEST(NloptSolver, NonFiniteObjectiveStopsWithSolverError) {
  NloptSolver solver;
  const SolveResult result = solver.solve(NanObjective());
  EXPECT_EQ(result.status, SolveStatus::kSolverError) << result.message;
  EXPECT_EQ(result.solver_status, "NLOPT_FORCED_STOP");
  EXPECT_NE(result.message.find("not finite"), std::string::npos) << result.message;
}

TEST(NloptSolver, EvaluationLimitGivesIterationLimit) {
  NloptSolver solver;
  solver.setOption("max_evaluations", "3");
  const SolveResult result = solver.solve(Hs071());
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_LE(result.iterations, 3);
  ASSERT_TRUE(result.hasSolution());
  EXPECT_DOUBLE_EQ(result.objective_value, Hs071().objective(result.x));
}

TEST(NloptSolver, WrongStartSizeIsInvalidProblem) {
  NloptSolver solver;
  const SolveResult result = solver.solve(Hs071(), Eigen::VectorXd::Ones(3));
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
}

}  // namespace
}  // namespace catchopt::testing
