// The ipm backend on small problems with known optima, an infeasible one,
// and its options.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/test_support/small_problem_checks.hpp"
#include "catchopt/test_support/small_problems.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/solvers/ipm_solver.hpp"

namespace catchopt {
namespace {

/// min -x0 - 2 x1  s.t.  x0 + x1 <= 4,  x0 + 3 x1 <= 6,  x >= 0:
/// the optimal vertex is (3, 1), f* = -5 (the others give -4).
class SmallLp : public testing::SmallProblem {
 public:
  SmallLp() : testing::SmallProblem("test/lp", 2, 2) {
    jacobian_.rows = {0, 0, 1, 1};
    jacobian_.cols = {0, 1, 0, 1};
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setZero();
    upper.setConstant(kInfinity);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setConstant(-kInfinity);
    upper << 4.0, 6.0;
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0.setZero(); }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override { return -x[0] - 2.0 * x[1]; }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> g) const override {
    g << -1.0, -2.0;
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x[0] + x[1], x[0] + 3.0 * x[1];
  }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << 1.0, 1.0, 1.0, 3.0;
  }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>&, double, const Eigen::Ref<const Eigen::VectorXd>&,
                     Eigen::Ref<Eigen::VectorXd>) const override {}
  std::vector<bool> linearConstraints() const override { return {true, true}; }
};

TEST(IpmSmall, Hs071ReachesKnownOptimum) {
  InteriorPointSolver solver;
  const testing::Hs071 problem;
  testing::expectHs071Optimum(solver.solve(problem), 1e-6, 1e-3);
}

TEST(IpmSmall, LinearProgramEndsAtTheOptimalVertex) {
  InteriorPointSolver solver;
  const SmallLp problem;
  const SolveResult result = solver.solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, -5.0, 1e-7);
  EXPECT_NEAR(result.x[0], 3.0, 1e-6);
  EXPECT_NEAR(result.x[1], 1.0, 1e-6);
  // Dual of the LP: grad f + J^T y = 0 gives y = (1/2, 1/2) (L = f + y^T g).
  EXPECT_NEAR(result.multipliers[0], 0.5, 1e-6);
  EXPECT_NEAR(result.multipliers[1], 0.5, 1e-6);
}

TEST(IpmSmall, SimplexProjectionQpWithActiveBound) {
  InteriorPointSolver solver;
  const testing::SimplexProjection problem;
  testing::expectSimplexProjectionOptimum(solver.solve(problem), 1e-6);
}

TEST(IpmSmall, InfeasibleDiscIsReportedInfeasible) {
  InteriorPointSolver solver;
  const testing::InfeasibleDisc problem;
  const SolveResult result = solver.solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
}

TEST(IpmSmall, NanObjectiveIsAFailureNotAnOptimum) {
  InteriorPointSolver solver;
  const testing::NanObjective problem;
  const SolveResult result = solver.solve(problem);
  EXPECT_NE(result.status, SolveStatus::kOptimal) << result.message;
}

TEST(IpmSmall, WarmStartFromTheOptimumTakesFewerIterations) {
  InteriorPointSolver solver;
  const testing::Hs071 problem;
  const SolveResult cold = solver.solve(problem);
  ASSERT_EQ(cold.status, SolveStatus::kOptimal) << cold.message;
  solver.setWarmStart(cold);
  const SolveResult warm = solver.solve(problem);
  ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
  EXPECT_EQ(warm.diagnostics.at("ipm.warm_start"), 1.0);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.objective_value, testing::Hs071::kOptimum, 1e-6);
  solver.clearWarmStart();
  EXPECT_EQ(solver.solve(problem).iterations, cold.iterations);
}

TEST(IpmOptions, BadValuesAndUnknownKeysAreRefused) {
  InteriorPointSolver solver;
  testing::expectOptionsRefused(
      solver, {{"tol", "-1"}, {"tol", "abc"}, {"max_iter", "-3"}, {"bound_push", "0.7"}, {"warm_start", "maybe"}});
  try {
    solver.setOption("no_such_option", "1");
    FAIL() << "unknown key accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_option"), std::string::npos);
  }
  // A refused value leaves the options unchanged.
  EXPECT_EQ(solver.options().at("tol"), "1e-08");
  solver.setOption("max_iter", "3");
  EXPECT_EQ(solver.getOptions().max_iterations, 3);
  const SolveResult limited = solver.solve(testing::Hs071{});
  EXPECT_EQ(limited.status, SolveStatus::kIterationLimit);
  InteriorPointSolver::Options options;
  options.mu_init = 0.0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THROW(InteriorPointSolver{options}, InputError);
}

}  // namespace
}  // namespace catchopt
