// The small test problems themselves: their derivatives against central
// finite differences and their residual form against their objective, so a
// backend test failure is the backend's, not the test problem's.

#include <gtest/gtest.h>

#include <memory>

#include "catchopt/test_support/finite_differences.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

void checkDerivatives(const NonlinearProgram& problem, const Eigen::VectorXd& x) {
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  const double h = 1e-6;
  Eigen::VectorXd gradient(n);
  problem.objectiveGradient(x, gradient);
  Eigen::VectorXd jacobian_values(problem.jacobianStructure().size());
  problem.jacobianValues(x, jacobian_values);
  const Eigen::MatrixXd jacobian = denseFromTriplets(problem.jacobianStructure(), jacobian_values, m, n);
  Eigen::VectorXd multipliers = Eigen::VectorXd::LinSpaced(m, 0.7, -1.3);
  Eigen::VectorXd hessian_values(problem.hessianStructure().size());
  problem.hessianValues(x, 0.9, multipliers, hessian_values);
  Eigen::MatrixXd hessian = denseFromTriplets(problem.hessianStructure(), hessian_values, n, n);
  hessian = hessian.selfadjointView<Eigen::Lower>();
  auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd grad(n), values(problem.jacobianStructure().size());
    problem.objectiveGradient(at, grad);
    problem.jacobianValues(at, values);
    return Eigen::VectorXd(0.9 * grad + denseFromTriplets(problem.jacobianStructure(), values, m, n).transpose() * multipliers);
  };
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    EXPECT_NEAR(gradient[i], (problem.objective(plus) - problem.objective(minus)) / (2 * h), 1e-6) << "df/dx" << i;
    Eigen::VectorXd g_plus(m), g_minus(m);
    problem.constraints(plus, g_plus);
    problem.constraints(minus, g_minus);
    EXPECT_LT((jacobian.col(i) - (g_plus - g_minus) / (2 * h)).cwiseAbs().maxCoeff(), 1e-6) << "dg/dx" << i;
    const Eigen::VectorXd hessian_column = (lagrangianGradient(plus) - lagrangianGradient(minus)) / (2 * h);
    EXPECT_LT((hessian.col(i) - hessian_column).cwiseAbs().maxCoeff(), 1e-5) << "Hessian column " << i;
  }
  if (problem.objectiveKind() == ObjectiveKind::kLeastSquares) {
    const int k = problem.numResiduals();
    Eigen::VectorXd r(k), values(problem.residualJacobianStructure().size());
    problem.residuals(x, r);
    EXPECT_NEAR(problem.objective(x), problem.residualScale() * 0.5 * r.squaredNorm(), 1e-12);
    problem.residualJacobianValues(x, values);
    const Eigen::MatrixXd residual_jacobian = denseFromTriplets(problem.residualJacobianStructure(), values, k, n);
    const Eigen::MatrixXd finite_differences = centralDifferenceJacobian(
        [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) { problem.residuals(at, out); }, x, k, h);
    EXPECT_LT((residual_jacobian - finite_differences).cwiseAbs().maxCoeff(), 1e-6) << "dr/dx";
  }
}

TEST(SmallProblems, DerivativesMatchFiniteDifferences) {
  const Eigen::Vector4d x4(1.3, 4.1, 3.7, 1.9);
  checkDerivatives(Hs071(), x4);
  checkDerivatives(DiscLeastSquares(), x4);
  checkDerivatives(SimplexProjection(), Eigen::Vector3d(0.2, 0.9, -0.3));
  checkDerivatives(InfeasibleDisc(), Eigen::Vector2d(0.4, -1.1));
}

TEST(SmallProblems, StatedOptimaSatisfyTheirConstraints) {
  // HS071's published optimum.
  const Hs071 hs071;
  const Eigen::Vector4d x(1.0, 4.74299963, 3.82114998, 1.37940829);
  Eigen::Vector2d g;
  hs071.constraints(x, g);
  EXPECT_NEAR(hs071.objective(x), Hs071::kOptimum, 1e-6);
  EXPECT_GE(g[0], 25.0 - 1e-6);
  EXPECT_NEAR(g[1], 40.0, 1e-6);
  const DiscLeastSquares disc;
  EXPECT_NEAR(disc.objective(DiscLeastSquares::solution()), DiscLeastSquares::optimum(), 1e-12);
  const SimplexProjection simplex;
  EXPECT_NEAR(simplex.objective(Eigen::Vector3d(0.75, 0.25, 0.0)), SimplexProjection::kOptimum, 1e-12);
}

}  // namespace
}  // namespace catchopt::testing
