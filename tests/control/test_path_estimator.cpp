// Path-parameter estimators: exact on the path, bounded off it, the NLP form
// against the dedicated method, derivatives against finite differences.
#include <gtest/gtest.h>

#include "catchopt/control/path_estimator.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

CubicPath curvedPath() {
  return test::sixJointCubic({0.0, 0.0, 0.0, 0.0, 0.5, 0.0}, {0.8, 0.6, -0.3, 0.4, -0.4, 0.9},
                             {0.2, 1.0, -0.5, 0.0, 0.3, 1.5}, {1.5, -0.2, 0.4, 0.8, -1.2, 0.3});
}

struct PathPoint {
  Eigen::VectorXd q, dq, ddq;
};
PathPoint at(const GeometricPath& path, double s) {
  PathPoint p{Eigen::VectorXd(6), Eigen::VectorXd(6), Eigen::VectorXd(6)};
  path.evaluate(s, p.q, p.dq, p.ddq);
  return p;
}

TEST(PathEstimator, ContinuousRecoversSExactlyOnThePath) {
  const CubicPath path = curvedPath();
  for (double s_true : {0.0, 0.013, 0.31, 0.5, 0.77, 0.999, 1.0}) {
    const PathPoint p = at(path, s_true);
    for (double offset : {-0.04, 0.0, 0.03}) {
      const double s_old = std::clamp(s_true + offset, 0.0, 1.0);
      const PathEstimate e = estimatePathParameter(path, p.q, p.dq, s_old);
      EXPECT_NEAR(e.s, s_true, 1e-9) << "s_true " << s_true << " s_old " << s_old;
    }
  }
}

TEST(PathEstimator, ContinuousStaysInTheBracketAndNearOffThePath) {
  const CubicPath path = curvedPath();
  PathEstimatorOptions options;
  const double s_true = 0.4;
  const PathPoint p = at(path, s_true);
  const Eigen::VectorXd normal = Eigen::VectorXd::Constant(6, 1e-3);
  const PathEstimate e = estimatePathParameter(path, p.q + normal, p.dq, 0.42, options);
  // First order: |ds| <= |dq_perp| / |q'|.
  EXPECT_LT(std::abs(e.s - s_true), 2.0 * normal.norm() / p.dq.norm());
  // A state far ahead is clamped to the bracket.
  const PathPoint far = at(path, 0.9);
  const PathEstimate clamped = estimatePathParameter(path, far.q, far.dq, 0.4, options);
  EXPECT_NEAR(clamped.s, 0.4 + options.search_half_width, 1e-12);
}

TEST(PathEstimator, DiscreteIsExactOnAStraightPathAndBoundedOnACurvedOne) {
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), q1(6);
  q1 << 0.8, 0.6, -0.3, 0.4, -0.4, 0.9;
  const Eigen::VectorXd chord = q1 - q0;
  const CubicPath line(q0, q1, chord, chord);
  const DiscretePath samples = samplePath(line, 50);
  for (double s_true : {0.0, 0.1234, 0.5, 0.987, 1.0}) {
    const PathPoint p = at(line, s_true);
    EXPECT_NEAR(estimatePathParameterDiscrete(samples, p.q).s, s_true, 1e-12);
  }
  const CubicPath curved = curvedPath();
  const DiscretePath curved_samples = samplePath(curved, 200);
  double worst = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double s_true = k / 100.0;
    worst = std::max(worst, std::abs(estimatePathParameterDiscrete(curved_samples, at(curved, s_true).q).s - s_true));
  }
  EXPECT_LT(worst, 2e-3);  // chord error O(h) of the linearised trajectory, h = 1/199
  EXPECT_GT(worst, 0.0);
}

TEST(PathEstimator, ProblemDerivativesMatchFiniteDifferences) {
  const CubicPath path = curvedPath();
  const PathPoint p = at(path, 0.35);
  PathEstimatorOptions options;
  options.gamma = 0.5;
  const PathEstimationProblem problem(path, p.q + Eigen::VectorXd::Constant(6, 0.02), 1.1 * p.dq, 0.33, options);
  Eigen::VectorXd x(1), g(1), h(1), gp(1), gm(1), r(12), J(12), rp(12), rm(12);
  x << 0.36;
  const double step = 1e-6;
  problem.objectiveGradient(x, g);
  Eigen::VectorXd xp = x, xm = x;
  xp[0] += step;
  xm[0] -= step;
  EXPECT_NEAR(g[0], (problem.objective(xp) - problem.objective(xm)) / (2 * step), 1e-6);
  problem.hessianValues(x, 1.0, Eigen::VectorXd(), h);
  problem.objectiveGradient(xp, gp);
  problem.objectiveGradient(xm, gm);
  EXPECT_NEAR(h[0], (gp[0] - gm[0]) / (2 * step), 1e-4);
  problem.residuals(x, r);
  EXPECT_NEAR(problem.residualScale() * 0.5 * r.squaredNorm(), problem.objective(x), 1e-12);
  problem.residualJacobianValues(x, J);
  problem.residuals(xp, rp);
  problem.residuals(xm, rm);
  EXPECT_LT((J - (rp - rm) / (2 * step)).norm(), 1e-6);
}

TEST(PathEstimator, BackendsOnTheProblemAgreeWithTheDedicatedMethod) {
  const CubicPath path = curvedPath();
  const PathPoint p = at(path, 0.6);
  const Eigen::VectorXd q_off = p.q + Eigen::VectorXd::Constant(6, 5e-3);
  const PathEstimate dedicated = estimatePathParameter(path, q_off, p.dq, 0.58);
  const PathEstimationProblem problem(path, q_off, p.dq, 0.58);
  for (const std::string name : {"ceres", "nlopt"}) {
    const SolveResult result = makeSolver(name)->solve(problem);
    ASSERT_TRUE(result.isOptimal()) << name << ": " << result.message;
    EXPECT_NEAR(result.x[0], dedicated.s, 1e-6) << name;
  }
}

TEST(PathEstimator, RefusesBadInput) {
  const CubicPath path = curvedPath();
  EXPECT_THROW(estimatePathParameter(path, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(6), 0.5), InputError);
  EXPECT_THROW(estimatePathParameter(path, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), 1.5), InputError);
  PathEstimatorOptions options;
  options.search_half_width = 0.0;
  EXPECT_THROW(estimatePathParameter(path, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), 0.5, options),
               InputError);
  EXPECT_THROW(parseEnumOrThrow<PathEstimatorKind>("magic", "estimator"), InputError);
  EXPECT_EQ(parseEnum<PathEstimatorKind>(toString(PathEstimatorKind::kDiscrete)), PathEstimatorKind::kDiscrete);
}

}  // namespace
}  // namespace catchopt
