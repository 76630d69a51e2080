// CeresSolver on least-squares problems with known optima (bounds, fixed
// variables, equality and nonlinear inequality constraints through the
// augmented Lagrangian), on an infeasible problem and on refusals.

#include <gtest/gtest.h>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/ceres_solver.hpp"
#include "catchopt/test_support/small_problem_checks.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

/// Rosenbrock as least squares, r = (10 (x1 - x0^2), 1 - x0), with the bound
/// x0 <= 0.5 active at the optimum (0.5, 0.25), f* = 1/2 (1 - 0.5)^2 = 0.125:
/// the case where Ceres' projected steps stall without the active set.
class BoundedRosenbrock : public SmallProblem {
 public:
  BoundedRosenbrock() : SmallProblem("test/bounded_rosenbrock", 2, 0) {
    residual_jacobian_.rows = {0, 0, 1};
    residual_jacobian_.cols = {0, 1, 0};
    hessian_.rows = {0, 1, 1};
    hessian_.cols = {0, 0, 1};
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << -kInfinity, -kInfinity;
    upper << 0.5, kInfinity;
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {}
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << -1.2, 1.0; }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    Eigen::Vector2d r;
    residuals(x, r);
    return 0.5 * r.squaredNorm();
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    Eigen::Vector2d r;
    residuals(x, r);
    g << r[0] * -20 * x[0] - r[1], r[0] * 10;
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double s, const Eigen::Ref<const Eigen::VectorXd>&,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    v << s * (1200 * x[0] * x[0] - 400 * x[1] + 2), s * -400 * x[0], s * 200;
  }
  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }
  int numResiduals() const override { return 2; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override {
    r << 10 * (x[1] - x[0] * x[0]), 1 - x[0];
  }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << -20 * x[0], 10, -1;
  }
};

TEST(CeresOptions, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(CeresSolver::Options().IsValid(&error)) << error;
  const auto text = CeresSolver().options();
  EXPECT_EQ(text.at("linear_solver"), "sparse_normal_cholesky");
  EXPECT_EQ(text.size(), 13u);
}

TEST(CeresOptions, IsValidAndSetOptionRefuseBadValues) {
  std::string error;
  CeresSolver::Options options;
  options.penalty_growth = 1.0;
  EXPECT_FALSE(options.IsValid(&error));
  options = {};
  options.max_penalty = 1.0;  // below initial_penalty
  EXPECT_FALSE(options.IsValid(&error));
  options = {};
  options.required_decrease = 1.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THROW(CeresSolver{options}, InputError);

  CeresSolver solver;
  expectOptionsRefused(solver, {{"penalty", "10"},
                                {"linear_solver", "iterative_schur"},
                                {"initial_penalty", "nan"},
                                {"max_outer_iterations", "0"},
                                {"num_threads", "two"}});
  EXPECT_EQ(solver.getOptions().max_outer_iterations, 40);
  solver.setOption("initial_penalty", "100");
  solver.setOption("linear_solver", "dense_qr");
  EXPECT_DOUBLE_EQ(solver.getOptions().initial_penalty, 100.0);
  EXPECT_EQ(solver.options().at("linear_solver"), "dense_qr");
}

TEST(CeresSolver, RefusesAGeneralObjective) {
  CeresSolver solver;
  EXPECT_FALSE(solver.capabilities().general_objective);
  const SolveResult result = solver.solve(Hs071());
  EXPECT_EQ(result.status, SolveStatus::kUnsupported);
  EXPECT_NE(result.message.find("least-squares"), std::string::npos) << result.message;
}

TEST(CeresSolver, BoundedRosenbrockWithoutConstraints) {
  CeresSolver solver;
  const SolveResult result = solver.solve(BoundedRosenbrock());
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.x[0], 0.5, 1e-8);
  EXPECT_NEAR(result.x[1], 0.25, 1e-6);
  EXPECT_NEAR(result.objective_value, 0.125, 1e-10);
}

TEST(CeresSolver, DiscProblemThroughAugmentedLagrangian) {
  for (const std::string linear_solver : {"sparse_normal_cholesky", "dense_qr"}) {
    CeresSolver solver;
    solver.setOption("linear_solver", linear_solver);
    const SolveResult result = solver.solve(DiscLeastSquares());
    ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
    EXPECT_NEAR(result.objective_value, DiscLeastSquares::optimum(), 1e-6);
    EXPECT_LT((result.x - DiscLeastSquares::solution()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(result.x[2], 0.5) << "a fixed variable is a constant parameter block";
    EXPECT_EQ(result.x[3], 2.5) << "the active bound is a Ceres parameter bound";
    // The KKT multiplier of x0^2 + x1^2 <= 1: grad f = -lambda grad g gives
    // lambda = (sqrt 5 - 1) / 2 for c = g - s.
    ASSERT_EQ(result.multipliers.size(), 2);
    EXPECT_NEAR(result.multipliers[0], (std::sqrt(5.0) - 1.0) / 2.0, 1e-4);
    EXPECT_NEAR(result.multipliers[1], 0.0, 1e-6);
  }
}

TEST(CeresSolver, SimplexProjectionWithScaledResiduals) {
  CeresSolver solver;
  const SolveResult result = solver.solve(SimplexProjection());
  expectSimplexProjectionOptimum(result, 1e-9);
  EXPECT_GT(result.iterations, 0);
}

TEST(CeresSolver, InfeasibleProblemIsReportedLocallyInfeasible) {
  CeresSolver solver;
  const SolveResult result = solver.solve(InfeasibleDisc());
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << toString(result.status) << ": " << result.message;
  ASSERT_TRUE(result.hasSolution());
  // The penalty drives x to the least-violation point (1, 1)/sqrt 2 of the
  // two constraints (the disc's point nearest the half plane).
  EXPECT_NEAR(result.x[0], result.x[1], 1e-3);
}

TEST(CeresSolver, OuterIterationLimit) {
  CeresSolver solver;
  solver.setOption("max_outer_iterations", "1");
  const SolveResult result = solver.solve(DiscLeastSquares());
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
}

}  // namespace
}  // namespace catchopt::testing
