// The closed loop on a first path of every kind: a spline through IRB 120
// waypoints and a sampled table are caught where they end when the ball
// passes there, reported not caught (a result, not an error) when it does
// not; a quartic and a smoothed path run to the ball's catch point; with a
// moving catch point a waypoint path is left for the report's quartics; the
// plant starts at rest at q(0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {
namespace {

const std::string kExamples = CATCHOPT_SOURCE_DIR "/experiments/examples";

// A perfect plant (the controller's model, no noise, no viscous friction
// and none in the optimizer), a coarse grid.
const char* kLoopAndProblem = R"(
problem: {N: 15, objective: energy, friction: coulomb}
loop: {time_after_catch: 0.05, termination_tolerance: 0.25, plant: {viscous_friction_scale: 0.0}}
solver: ipm
)";

std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + "]";
}

// The throw from ball_start that passes through the tool point at q_end
// (shifted by miss) after flight_time (no drag: x(T) = x0 + v0 T + g T^2 / 2,
// solved for v0), as a ball section.
std::string throwThrough(const Eigen::VectorXd& q_end, const Eigen::Vector3d& ball_start, double flight_time,
                         const Eigen::Vector3d& miss = Eigen::Vector3d::Zero()) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  Eigen::Vector3d tool, tool_velocity;
  toolState(model, data, q_end, Eigen::VectorXd::Zero(model.nq), 0.0, tool, tool_velocity);
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const Eigen::Vector3d velocity = (tool + miss - ball_start - 0.5 * gravity * flight_time * flight_time) / flight_time;
  return "ball: {position: " + vectorText(ball_start) + ", velocity: " + vectorText(velocity) + "}\n";
}

const Eigen::VectorXd kLastWaypoint = (Eigen::VectorXd(6) << 1.0, 1.0, -0.4, 0.3, -1.0, 0.4).finished();
const std::string kWaypointPath = "path: {kind: waypoints, file: irb120_waypoints.csv}\n";

CatchSimulationConfig waypointConfig(const std::string& ball) {
  return parseCatchSimulationConfig(kWaypointPath + ball + kLoopAndProblem, "waypoints.yaml", kExamples);
}

// The ball passes the last of the 5 waypoints 0.7 s after the throw: the
// arm is there, at rest, and catches it.
TEST(ClosedLoopPaths, WaypointPathIsCaughtWhereItEnds) {
  const CatchSimulationConfig config = waypointConfig(throwThrough(kLastWaypoint, {2.0, 0.5, 0.0}, 0.7));
  EXPECT_TRUE(config.path_fixes_end);
  ASSERT_TRUE(config.first_path);
  EXPECT_TRUE(config.q_init.isZero());  // the CSV's first row
  const ClosedLoopResult result = simulateCatch(config);
  const ClosedLoopSummary& summary = result.summary;
  EXPECT_EQ(summary.failed_solves, 0);
  EXPECT_TRUE(summary.terminated);
  EXPECT_TRUE(summary.caught) << summary.catch_position_error_m << " m, " << summary.catch_velocity_error << " m/s";
  EXPECT_LT(summary.catch_position_error_m, 1e-2);
  EXPECT_TRUE(summary.message.empty()) << summary.message;
  EXPECT_NEAR(summary.t_catch, 0.7, 1e-6);  // the nearest approach is the pass itself
  EXPECT_LT((result.final_target.q_catch - kLastWaypoint).norm(), 1e-9);
  // Start at rest at q(0): the first solve plans from b_init = 0.
  ASSERT_FALSE(result.samples.empty());
  EXPECT_TRUE(result.samples.front().q.isZero());
  EXPECT_TRUE(result.samples.front().qd.isZero());
  const auto first_solve = std::find_if(result.samples.begin(), result.samples.end(),
                                        [](const ClosedLoopSample& s) { return s.grid_points > 0; });
  ASSERT_NE(first_solve, result.samples.end());
  EXPECT_EQ(first_solve->b_init, 0.0);
  EXPECT_EQ(first_solve->t, 0.0);
}

// A given b_init of the first solve replaces the measured one.
TEST(ClosedLoopPaths, FirstBInitIsTheGivenOne) {
  CatchSimulationConfig config = waypointConfig(throwThrough(kLastWaypoint, {2.0, 0.5, 0.0}, 0.7));
  config.loop.first_b_init = 0.5;
  config.loop.time_after_catch = 0.0;
  const ClosedLoopResult result = simulateCatch(config);
  const auto first_solve = std::find_if(result.samples.begin(), result.samples.end(),
                                        [](const ClosedLoopSample& s) { return s.grid_points > 0; });
  ASSERT_NE(first_solve, result.samples.end());
  EXPECT_EQ(first_solve->b_init, 0.5);
}

// A ball that never comes near the path's end (it passes 2 m aside): the
// run happens, reports not caught and says why.
TEST(ClosedLoopPaths, WaypointPathTheBallMissesIsReportedNotCaught) {
  const CatchSimulationConfig config =
      waypointConfig(throwThrough(kLastWaypoint, {2.0, 2.5, 0.0}, 0.7, Eigen::Vector3d(0.0, 2.0, 0.0)));
  const ClosedLoopResult result = simulateCatch(config);
  EXPECT_FALSE(result.summary.caught);
  EXPECT_GT(result.summary.solves, 0);
  EXPECT_NE(result.summary.message.find("not catchable on this path"), std::string::npos) << result.summary.message;
  EXPECT_NE(result.summary.message.find("passes 2 m"), std::string::npos) << result.summary.message;
  EXPECT_NEAR(result.summary.catch_position_error_m, 2.0, 1e-2);
}

// The nearest approach of a flight to a point it passes: at the pass, at 0 m.
TEST(ClosedLoopPaths, NearestApproachFindsThePass) {
  BallState state;
  state.position = Eigen::Vector3d(2.0, 0.0, 0.0);
  state.velocity = Eigen::Vector3d(-3.0, 0.5, 4.0);
  const BallTrajectory flight(state, BallParameters{});
  CatchPointOptions options;
  options.workspace_radius = 0.58;
  const NearestApproach pass = nearestApproach(flight, flight.position(0.43), options);
  EXPECT_NEAR(pass.t, 0.43, 1e-6);
  EXPECT_LT(pass.distance, 1e-6);
  // A point beside the flight: the perpendicular foot, 0.3 m off.
  const Eigen::Vector3d normal = flight.velocity(0.43).cross(Eigen::Vector3d::UnitZ()).normalized();
  const NearestApproach beside = nearestApproach(flight, flight.position(0.43) + 0.3 * normal, options);
  EXPECT_NEAR(beside.t, 0.43, 1e-6);
  EXPECT_NEAR(beside.distance, 0.3, 1e-9);
}

// The sampled table's end, passed by the ball 0.7 s after the throw.
TEST(ClosedLoopPaths, SamplesPathIsAcceptedAndCaught) {
  const std::string path = "path: {kind: samples, file: irb120_samples.csv}\n";
  CatchSimulationConfig config = parseCatchSimulationConfig(path + "ball: {position: [2, 0, 0], velocity: [-3, 0, 3]}\n" +
                                                                kLoopAndProblem, "samples.yaml", kExamples);
  ASSERT_TRUE(config.first_path);
  Eigen::VectorXd q_end(6), dq(6), ddq(6);
  config.first_path->evaluate(1.0, q_end, dq, ddq);
  config = parseCatchSimulationConfig(path + throwThrough(q_end, {2.0, 0.0, 0.0}, 0.7) + kLoopAndProblem,
                                      "samples.yaml", kExamples);
  const ClosedLoopResult result = simulateCatch(config);
  EXPECT_EQ(result.summary.failed_solves, 0);
  EXPECT_TRUE(result.summary.caught) << result.summary.catch_position_error_m;
  EXPECT_TRUE(result.samples.front().q.isZero());  // the table's first row
}

// quartic and smooth run from q_init to the ball's catch configuration (the
// report's torque-only problem: the smoothed path rides the joint speed
// bound, whose measured excess fails solves on the way).
TEST(ClosedLoopPaths, QuarticAndSmoothRunToTheBallsCatchPoint) {
  const std::string ball = "ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}\n";
  for (const std::string kind : {"quartic", "smooth"}) {
    const std::string path = "path: {kind: " + kind + ", q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]}\n";
    CatchSimulationConfig config = parseCatchSimulationConfig(path + ball + kLoopAndProblem, kind + ".yaml");
    config.loop.velocity_limits = false;
    EXPECT_FALSE(config.path_fixes_end);
    const ClosedLoopResult result = simulateCatch(config);
    EXPECT_EQ(result.summary.failed_solves, 0) << kind;
    EXPECT_TRUE(result.summary.caught) << kind << ": " << result.summary.catch_position_error_m;
    EXPECT_NEAR(result.summary.t_catch, 0.4672388547861113, 1e-9) << kind;  // the report's catch
  }
}

// A moving catch point on a waypoint path: the first estimate and its
// successors regenerate the report's quartic from the spline's current
// point, tracking stays within a few centimetres of joint angle, and the
// ball is caught.
TEST(ClosedLoopPaths, MovingCatchPointLeavesAWaypointPathForQuartics) {
  const std::string yaml = R"(
path:
  kind: waypoints
  waypoints:
    - [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]
    - [0.0, 0.35, -0.02, 0.0, 0.0, 0.0]
    - [0.0, 0.7, -0.05, 0.0, -0.7, 0.0]
    - [0.05, 1.0, -0.1, 0.0, -1.4, 0.0]
problem: {N: 15, objective: energy, velocity_limits: false, discretization: midpoint, friction: coulomb}
ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}
loop:
  time_after_catch: 0.05
  termination_tolerance: 0.25
  moving_catch_point: {seed: 7}
  plant: {viscous_friction_scale: 0.0}
solver: ipm
)";
  const CatchSimulationConfig config = parseCatchSimulationConfig(yaml, "moving.yaml");
  ASSERT_TRUE(config.moving);
  const ClosedLoopResult result = simulateCatch(config);
  const ClosedLoopSummary& summary = result.summary;
  EXPECT_GT(summary.regenerations, 0);
  EXPECT_EQ(summary.failed_solves, 0);
  double tracking = 0.0;
  for (const ClosedLoopSample& sample : result.samples)
    if (sample.mode == "track") tracking = std::max(tracking, (sample.q - sample.q_ref).lpNorm<Eigen::Infinity>());
  EXPECT_GT(tracking, 0.0);
  EXPECT_LT(tracking, 0.05);  // rad
  EXPECT_TRUE(summary.caught) << summary.catch_position_error_m;
  // The target is the estimator's, not the spline's end.
  EXPECT_GT((result.final_target.q_catch - (Eigen::VectorXd(6) << 0.05, 1.0, -0.1, 0.0, -1.4, 0.0).finished()).norm(),
            1e-3);
}

// A first path away from the plant's start, or from the target, is bad setup.
TEST(ClosedLoopPaths, FirstPathMustStartAtQInitAndEndAtTheTarget) {
  const Model model = loadUrdf(defaultRobotPath());
  PlantSimulator plant(model, PlantOptions{});
  const auto solver = makeSolver("ipm");
  ClosedLoopSetup setup;
  setup.controller_model = &model;
  setup.plant = &plant;
  setup.q_init = Eigen::VectorXd::Zero(6);
  CatchTarget target;
  target.q_catch = Eigen::VectorXd::Constant(6, 0.3);
  target.t_catch = 0.5;
  setup.target = target;
  const Eigen::VectorXd chord = Eigen::VectorXd::Constant(6, 0.3);
  setup.first_path = std::make_shared<CubicPath>(Eigen::VectorXd::Constant(6, 0.1), target.q_catch, chord, chord);
  EXPECT_THROW(runClosedLoop(setup, *solver, ClosedLoopOptions{}), InputError);
  setup.first_path = std::make_shared<CubicPath>(setup.q_init, Eigen::VectorXd::Constant(6, 0.2), chord, chord);
  EXPECT_THROW(runClosedLoop(setup, *solver, ClosedLoopOptions{}), InputError);
}

}  // namespace
}  // namespace catchopt
