// The joint speed bound between grid points (constraint/joint_velocity.hpp,
// JointSpeedBound): Q_ij bounds q'_j(s)^2 on the interval, and the interval
// bound holds the speed on a case where grid-point bounds do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace catchopt {
namespace {

PathParameterSettings speedLimited(int N) {
  PathParameterSettings settings;
  settings.num_points = N;
  settings.velocity_limits = true;
  return settings;
}

// max over [s_i, s_{i+1}] of q'_j(s)^2 from `samples` equally spaced points.
Eigen::MatrixXd denseMaxOfSquares(const GeometricPath& path, const PathParameterData& data, int samples) {
  const int nq = path.dof();
  Eigen::MatrixXd worst = Eigen::MatrixXd::Zero(nq, data.numIntervals());
  Eigen::VectorXd q(nq), dq(nq), ddq(nq);
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int k = 0; k <= samples; ++k) {
      const double s = std::min(data.gridPoint(i) + data.ds * k / samples, 1.0);
      path.evaluate(s, q, dq, ddq);
      worst.col(i) = worst.col(i).cwiseMax(dq.cwiseAbs2());
    }
  }
  return worst;
}

void expectUpperBound(const GeometricPath& path, const PathParameterData& data, const std::string& label) {
  const Eigen::MatrixXd dense = denseMaxOfSquares(path, data, 4000);
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int j = 0; j < path.dof(); ++j) {
      const double q = data.dq_squared_max(j, i);
      EXPECT_GE(q, dense(j, i) * (1.0 - 1e-13)) << label << " interval " << i << " joint " << j;
      // and not loose: the h L / 2 margin is a few per cent even on one interval
      EXPECT_LE(q, dense(j, i) * 1.10 + 1e-6) << label << " interval " << i << " joint " << j;
    }
  }
}

TEST(JointSpeedBound, BoundsTheSquaredPathDerivativeOfRandomCubicPaths) {
  testing::Irb120Reference robot;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd q0(6), q1(6), t0(6), t1(6);
    for (int j = 0; j < 6; ++j) {
      q0[j] = u(rng), q1[j] = u(rng), t0[j] = 2.0 * u(rng), t1[j] = 2.0 * u(rng);
    }
    const CubicPath path(q0, q1, t0, t1);
    for (int N : {3, 10, 40}) {
      const PathParameterData data = buildPathParameterData(robot.model, robot.data, path, speedLimited(N));
      expectUpperBound(path, data, "cubic " + std::to_string(trial) + " N " + std::to_string(N));
    }
  }
}

TEST(JointSpeedBound, BoundsTheSquaredPathDerivativeOfRandomQuarticPaths) {
  // q' cubic, q'' quadratic: the bound's |q''| is no longer exact at the samples.
  testing::Irb120Reference robot;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::MatrixXd coefficients(6, 5);
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 5; ++k) coefficients(j, k) = u(rng);
    const QuarticPath path(coefficients);
    for (int N : {2, 7, 25}) {
      const PathParameterData data = buildPathParameterData(robot.model, robot.data, path, speedLimited(N));
      expectUpperBound(path, data, "quartic " + std::to_string(trial) + " N " + std::to_string(N));
    }
  }
}

// Joint 1 alone, q'(0) = q'(1) = 0: q'_1(s) = 6 d s (1 - s) peaks at s = 1/2,
// inside the middle interval of N = 4 (grid 0, 1/3, 2/3, 1), where it is
// 9/8 of its grid values.
TEST(JointSpeedBound, GridPointBoundsLetTheSpeedExceedTheLimitBetweenThemTheIntervalBoundDoesNot) {
  testing::Irb120Reference robot;
  Eigen::VectorXd q_end = Eigen::VectorXd::Zero(6);
  q_end[0] = 1.0;
  const CubicPath path(Eigen::VectorXd::Zero(6), q_end, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  const PathParameterData data = buildPathParameterData(robot.model, robot.data, path, speedLimited(4));
  const double v = data.velocity_limit[0];
  // The largest b the grid-point bounds allow at the middle points, kept
  // constant over the middle interval (b_1 = b_2).
  const double grid_bound = std::pow(v / data.dq_grid(0, 1), 2);
  ASSERT_NEAR(data.dq_grid(0, 1), data.dq_grid(0, 2), 1e-12);
  Eigen::VectorXd b(4), a(3);
  b << 0.0, grid_bound, grid_bound, 0.0;
  for (int i = 0; i < 3; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
  const PathVerification grid_only = verifyPathSolution(data, {PathObjective::kTime}, a, b);
  EXPECT_NEAR(grid_only.max_velocity_violation_dense, 9.0 / 8.0 - 1.0, 1e-3);
  EXPECT_FALSE(grid_only.passed);
  EXPECT_GT(grid_only.max_relative_velocity_violation, 0.1);  // the interval bound catches it too

  // The interval bound: b_k <= v^2 / Q on the intervals next to k.
  const PointBound bound = pointBound(defaultPathConstraints(), data, 1);
  EXPECT_EQ(bound.upper_source.kind, LimitKind::kVelocity);
  EXPECT_EQ(bound.upper_source.joint, 0);
  EXPECT_LT(bound.upper, grid_bound / 1.25);
  b << 0.0, bound.upper, bound.upper, 0.0;
  for (int i = 0; i < 3; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
  const PathVerification interval = verifyPathSolution(data, {PathObjective::kTime}, a, b);
  EXPECT_LE(interval.max_velocity_violation_dense, 1e-12);
  EXPECT_LE(interval.max_relative_velocity_violation, 1e-12);
  // ... and not by much: the peak speed is within 0.5 % of the limit.
  const Eigen::MatrixXd dense = denseMaxOfSquares(path, data, 4000);
  EXPECT_GT(std::sqrt(dense(0, 1) * bound.upper), 0.995 * v);
}

TEST(JointSpeedBound, TheLoopsSlackLowersAMeasuredBInitJustAboveTheBoundOnly) {
  testing::Irb120Reference robot;
  const CubicPath path = robot.path(0.5);
  PathParameterSettings settings = speedLimited(12);
  const double bound = pointBound(defaultPathConstraints(),
                                  buildPathParameterData(robot.model, robot.data, path, settings), 0).upper;
  settings.b_init_speed_slack = 0.05;
  settings.b_init = 1.03 * bound;
  EXPECT_DOUBLE_EQ(buildPathParameterData(robot.model, robot.data, path, settings).b_init, bound);
  settings.b_init = 1.10 * bound;  // beyond the slack: left as it is (an infeasible problem)
  EXPECT_DOUBLE_EQ(buildPathParameterData(robot.model, robot.data, path, settings).b_init, 1.10 * bound);
  settings.b_init = 0.5 * bound;
  EXPECT_DOUBLE_EQ(buildPathParameterData(robot.model, robot.data, path, settings).b_init, 0.5 * bound);
  settings.b_init_speed_slack = 0.0;  // offline: never lowered
  settings.b_init = 1.03 * bound;
  EXPECT_DOUBLE_EQ(buildPathParameterData(robot.model, robot.data, path, settings).b_init, 1.03 * bound);
  settings.b_init_speed_slack = -1.0;
  EXPECT_FALSE(settings.IsValid(nullptr));
}

TEST(JointSpeedBound, OffByChoiceLeavesNoSpeedData) {
  testing::Irb120Reference robot;
  const PathParameterData data = robot.build(10);  // the report's torque-only problem
  EXPECT_EQ(data.velocity_limit.size(), 0);
  EXPECT_EQ(data.dq_squared_max.size(), 0);
  EXPECT_TRUE(PathParameterSettings{}.velocity_limits);  // on by default
}

}  // namespace
}  // namespace catchopt
