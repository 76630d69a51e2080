// The cause of a failed solve (solvers/failure_cause.hpp) on IRB 120
// problems made infeasible by hand: each cause from the limit that breaks it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "catchopt/solvers/failure_cause.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace catchopt {
namespace {

class FailureCauseTest : public ::testing::Test {
 protected:
  // The reference path with the joint speed limits, the loop's grid size.
  PathParameterData build(double b_init, std::optional<double> t_catch, bool velocity_limits = true) {
    PathParameterSettings settings;
    settings.num_points = 15;
    settings.b_init = b_init;
    settings.t_catch = t_catch;
    settings.objective = PathObjective::kTime;
    settings.velocity_limits = velocity_limits;
    settings.friction = Friction::kCoulomb;
    return buildPathParameterData(robot.model, robot.data, robot.path(), settings);
  }
  FailureCause cause(const PathParameterData& data) {
    return diagnoseFailedSolve(defaultPathConstraints(), data, scratch).cause;
  }
  // The largest b_init the speed bounds of point 0 allow.
  static double speedBoundAtStart(const PathParameterData& data) {
    double bound = std::numeric_limits<double>::infinity();
    for (int j = 0; j < data.numJoints(); ++j)
      bound = std::min(bound, data.velocity_limit[j] * data.velocity_limit[j] / data.dq_squared_max(j, 0));
    return bound;
  }

  testing::Irb120Reference robot;
  PathParameterData scratch;
};

TEST_F(FailureCauseTest, TooShortTimeIsTimeAndEnoughTimeIsTheSolvers) {
  const double t_min = computeTimeOptimalProfile(build(0.0, std::nullopt)).duration;
  ASSERT_TRUE(std::isfinite(t_min));
  EXPECT_EQ(cause(build(0.0, 0.8 * t_min)), FailureCause::kTime);
  // Feasible as posed: a failure there is the backend's, not the problem's.
  EXPECT_EQ(cause(build(0.0, 1.2 * t_min)), FailureCause::kSolver);
}

TEST_F(FailureCauseTest, StartAboveTheSpeedBoundIsSpeedAndBeyondTheBrakesIsTorque) {
  const PathParameterData at_rest = build(0.0, std::nullopt);
  const double speed_bound = speedBoundAtStart(at_rest);
  // Every b_init the torque limits alone can bring to rest at s = 1.
  const double torque_bound = analyzeReachability(build(0.0, std::nullopt, false)).b_init_interval.upper;
  ASSERT_GT(torque_bound, 1.2 * speed_bound) << "the case needs room between the two bounds";
  const double between = std::sqrt(speed_bound * torque_bound);  // geometric midpoint
  EXPECT_EQ(cause(build(between, std::nullopt)), FailureCause::kSpeed);
  EXPECT_EQ(cause(build(between, 10.0)), FailureCause::kSpeed);  // T_catch plays no part
  EXPECT_EQ(cause(build(1.5 * torque_bound, std::nullopt)), FailureCause::kTorque);
  EXPECT_EQ(cause(build(1.5 * torque_bound, std::nullopt, false)), FailureCause::kTorque);
  // The excess is measured against K_0 of the problem as posed.
  const FailureDiagnosis above =
      diagnoseFailedSolve(defaultPathConstraints(), build(1.5 * torque_bound, std::nullopt, false), scratch);
  EXPECT_NEAR(above.b_init_excess, 0.5, 1e-6);
  const FailureDiagnosis feasible = diagnoseFailedSolve(defaultPathConstraints(), build(0.0, std::nullopt), scratch);
  EXPECT_TRUE(std::isnan(feasible.b_init_excess));
  // Just below the speed bound the problem is feasible again.
  EXPECT_EQ(cause(build(0.9 * speed_bound, std::nullopt)), FailureCause::kSolver);
}

}  // namespace
}  // namespace catchopt
