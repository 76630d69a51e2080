// The report's catch-point heuristic and the catch plan (with IK).
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/irb120_robot.hpp"

namespace catchopt {
namespace {

// The IRB 120 workspace sphere, from robots/irb120/irb120.yaml.
CatchPointOptions irb120() { return testing::irb120CatchPointOptions(); }

BallTrajectory flight(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& gravity) {
  BallState start;
  start.position = p;
  start.velocity = v;
  BallParameters parameters;
  parameters.gravity = gravity;
  return BallTrajectory(start, parameters);
}

Eigen::Isometry3d flangeAt(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  return pose;
}

// Straight flight (no gravity) along -x at the shoulder height: entry at
// x = 0.58 after 1.42 s; the flange at (0.374, 0, 0.63) gives
// t_N = (-1)(0.374 - 0.58) / 1 = 0.206 s and the catch point (0.374, 0, 0.29).
TEST(CatchPoint, HandComputedStraightFlight) {
  const auto ball = flight({2.0, 0.0, 0.29}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  const CatchPoint point = computeCatchPoint(ball, 0.0, flangeAt({0.374, 0.0, 0.63}), irb120());
  ASSERT_TRUE(point.catchable) << point.reason;
  EXPECT_NEAR(point.t_entry, 1.42, 1e-9);
  EXPECT_LT((point.entry_point - Eigen::Vector3d(0.58, 0.0, 0.29)).norm(), 1e-9);
  EXPECT_NEAR(point.t_nearest, 0.206, 1e-9);
  EXPECT_FALSE(point.clamped);
  EXPECT_NEAR(point.t_catch, 1.626, 1e-9);
  EXPECT_LT((point.catch_point - Eigen::Vector3d(0.374, 0.0, 0.29)).norm(), 1e-9);
  // tool0 z faces the ball: opposite its velocity.
  EXPECT_LT((point.tool_pose.linear().col(2) - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_LT((toolFromFlange(point.flange_pose).matrix() - point.tool_pose.matrix()).norm(), 1e-12);
}

TEST(CatchPoint, NearestPointBehindTheEntryIsClampedToTheEntry) {
  const auto ball = flight({2.0, 0.0, 0.29}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  const CatchPoint point = computeCatchPoint(ball, 0.0, flangeAt({1.5, 0.0, 0.29}), irb120());
  ASSERT_TRUE(point.catchable);
  EXPECT_LT(point.t_nearest, 0.0);
  EXPECT_TRUE(point.clamped);
  EXPECT_NEAR(point.t_catch, point.t_entry, 1e-12);
  // Beyond the exit: clamped to the exit point, still inside the sphere.
  const CatchPoint far = computeCatchPoint(ball, 0.0, flangeAt({-1.5, 0.0, 0.29}), irb120());
  ASSERT_TRUE(far.catchable);
  EXPECT_TRUE(far.clamped);
  EXPECT_NEAR(far.t_catch, 2.0 + 0.58, 1e-9);
  EXPECT_LE((far.catch_point - Eigen::Vector3d(0, 0, 0.29)).norm(), 0.58);
}

TEST(CatchPoint, ToolOffsetMovesTheFlangeBackAlongTheApproach) {
  const auto ball = flight({2.0, 0.0, 0.29}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  CatchPointOptions options = irb120();
  options.tool_offset = 0.1;
  const CatchPoint point = computeCatchPoint(ball, 0.0, flangeAt({0.274, 0.0, 0.63}), options);
  ASSERT_TRUE(point.catchable);
  EXPECT_LT((point.flange_pose.translation() - (point.catch_point - 0.1 * Eigen::Vector3d::UnitX())).norm(), 1e-12);
}

TEST(CatchPoint, ReportBallWithGravity) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const auto ball = flight({2.0, 0.0, 0.0}, {-3.15, 0.0, 2.86}, g);
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  const Irb120InverseKinematics ik(model);
  const CatchPlan plan = planCatch(model, data, ik, ball, 0.0, Eigen::VectorXd::Zero(6), irb120());
  ASSERT_TRUE(plan.catchable) << plan.reason;
  const CatchPoint& point = plan.point;
  // Entry on the sphere, and the defining properties of the heuristic.
  EXPECT_NEAR((point.entry_point - Eigen::Vector3d(0, 0, 0.29)).norm(), 0.58, 1e-9);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(6));
  const Eigen::Vector3d x_ee = flangePlacement(model, data).translation();
  const Eigen::Vector3d v = point.entry_velocity;
  EXPECT_NEAR(point.t_nearest, v.dot(x_ee - point.entry_point) / v.squaredNorm(), 1e-12);
  EXPECT_LT((point.catch_point - ball.position(point.t_catch)).norm(), 1e-12);
  // A sensible catch: about 0.45-0.47 s after the throw, before the ball lands
  // (z = 0 at t = 2 * 2.86 / 9.81 = 0.583 s).
  EXPECT_GT(point.t_catch, 0.4);
  EXPECT_LT(point.t_catch, 0.55);
  EXPECT_NEAR(point.time_remaining, point.t_catch, 1e-15);
  EXPECT_GT(point.catch_point.z(), 0.0);
  // The IK solution reaches the catch pose.
  forwardKinematics(model, data, plan.q_catch);
  EXPECT_LT((flangePlacement(model, data).translation() - point.flange_pose.translation()).norm(), 1e-9);
  EXPECT_GT(plan.ik.solutions.size(), 1u);
}

TEST(CatchPoint, NotCatchable) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  // Thrown away from the robot.
  const auto away = flight({2.0, 0.0, 0.5}, {3.0, 0.0, 2.0}, g);
  const CatchPoint a = computeCatchPoint(away, 0.0, flangeAt({0.374, 0, 0.63}), irb120());
  EXPECT_FALSE(a.catchable);
  EXPECT_NE(a.reason.find("ground"), std::string::npos) << a.reason;
  // Lands short of the workspace: reaches the ground first.
  const auto short_throw = flight({3.0, 0.0, 0.5}, {-2.0, 0.0, 1.0}, g);
  const CatchPoint b = computeCatchPoint(short_throw, 0.0, flangeAt({0.374, 0, 0.63}), irb120());
  EXPECT_FALSE(b.catchable);
  EXPECT_NE(b.reason.find("before it enters"), std::string::npos) << b.reason;
  // Without gravity, passing by: never enters.
  const auto miss = flight({2.0, 2.0, 0.29}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  const CatchPoint c = computeCatchPoint(miss, 0.0, flangeAt({0.374, 0, 0.63}), irb120());
  EXPECT_FALSE(c.catchable);
  EXPECT_NE(c.reason.find("does not enter"), std::string::npos) << c.reason;
}

TEST(CatchPoint, UnreachableCatchPoseIsNotCatchable) {
  // A straight flight at z = 0.95 m inside a sphere larger than the arm's
  // reach: the catch point (0.374, 0, 0.95) puts the wrist centre at
  // (0.302, 0, 0.95), 0.726 m from the shoulder (reach 0.580 m).
  const auto ball = flight({2.0, 0.0, 0.95}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  const Irb120InverseKinematics ik(model);
  CatchPointOptions options = irb120();
  options.workspace_radius = 0.8;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const CatchPlan plan = planCatch(model, data, ik, ball, 0.0, q, options);
  EXPECT_FALSE(plan.catchable);
  EXPECT_NE(plan.reason.find("no joint configuration"), std::string::npos) << plan.reason;
}

TEST(CatchPoint, BadInput) {
  const auto ball = flight({2.0, 0.0, 0.29}, {-1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  EXPECT_THROW(computeCatchPoint(ball, std::nan(""), flangeAt({0, 0, 0.5}), irb120()), InputError);
  CatchPointOptions options = irb120();
  options.workspace_radius = -1.0;
  EXPECT_THROW(computeCatchPoint(ball, 0.0, flangeAt({0, 0, 0.5}), options), InputError);
  const auto still = flight({0.3, 0.0, 0.3}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_THROW(computeCatchPoint(still, 0.0, flangeAt({0, 0, 0.5}), irb120()), InputError);
}

}  // namespace
}  // namespace catchopt
