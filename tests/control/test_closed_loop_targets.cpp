// The loop's handling of its target in time: the arrival margin brings the
// arm to rest before the ball, and the retimed target follows the estimated
// flight's passage of the committed catch point.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/closed_loop.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/test_support/irb120_robot.hpp"

namespace catchopt {
namespace {

// The report's ball and a perfect plant (closed_loop.yaml without mismatch),
// a coarse grid to keep the test short.
const char* kPerfectConfig = R"(
path: {q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0], tangent_factors: [1, 1]}
problem: {N: 10, objective: energy, friction: coulomb}
ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}
loop: {time_after_catch: 0.05, plant: {viscous_friction_scale: 0.0}}
solver: conic
)";

// The time of the first sample whose mode is "hold" (-1: none).
double holdStart(const ClosedLoopResult& result) {
  for (const ClosedLoopSample& sample : result.samples)
    if (sample.mode == "hold") return sample.t;
  return -1.0;
}

// The energy optimum takes all the time it is given: with a margin the arm
// settles about the margin earlier than without, at a higher energy (less
// time for the same motion), and still catches, no faster than before.
TEST(ClosedLoopTargets, ArrivalMarginSettlesTheArmBeforeTheBall) {
  CatchSimulationConfig config = parseCatchSimulationConfig(kPerfectConfig, "perfect");
  const ClosedLoopResult plain = simulateCatch(config);
  config.loop.arrival_margin = 0.05;
  const ClosedLoopResult early = simulateCatch(config);
  const double t_catch = plain.summary.t_catch, ts = config.loop.sample_time;
  ASSERT_TRUE(plain.summary.caught);
  ASSERT_TRUE(early.summary.caught);
  // Both settle through the termination operation; the margin's run about
  // 0.036 s earlier (0.376 against 0.412 s, T_catch 0.467 s).
  EXPECT_GT(holdStart(early), 0.0);
  EXPECT_LT(holdStart(early), holdStart(plain) - 0.025);
  EXPECT_LT(holdStart(early), t_catch - 0.05 + 3.0 * ts);
  EXPECT_GT(early.summary.energy, plain.summary.energy * 1.05);
  EXPECT_LT(early.summary.catch_velocity_error, plain.summary.catch_velocity_error + 1e-3);
}

TEST(ClosedLoopTargets, BadMarginAndWindowAreRefused) {
  ClosedLoopOptions options;
  std::string error;
  options.arrival_margin = -0.01;
  EXPECT_FALSE(options.IsValid(&error));
  options.arrival_margin = 0.02;
  options.retime_window = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  options.retime_window = 0.05;
  EXPECT_TRUE(options.IsValid(&error)) << error;
}

// The keys of a closed-loop file reach the options; bad values are refused.
TEST(ClosedLoopTargets, ConfigKeysReachTheOptions) {
  const std::string moving = R"(
path: {q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0], tangent_factors: [1, 1]}
problem: {N: 10, objective: energy}
ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}
solver: conic
loop:
  arrival_margin: MARGIN
  moving_catch_point: {retime_target: false, retime_window: 0.03, regeneration_reference: REFERENCE}
)";
  // Each key set against its default (chord, retime_target true), so that
  // a key that did not reach the options fails.
  const auto withMargin = [&](const std::string& margin, const std::string& reference = "old_path") {
    std::string text = moving;
    text.replace(text.find("MARGIN"), 6, margin);
    text.replace(text.find("REFERENCE"), 9, reference);
    return text;
  };
  const CatchSimulationConfig config = parseCatchSimulationConfig(withMargin("0.02"), "moving");
  EXPECT_EQ(config.loop.regeneration_reference, RegenerationReference::kOldPath);
  EXPECT_EQ(ClosedLoopOptions{}.regeneration_reference, RegenerationReference::kChord);
  EXPECT_THROW(parseCatchSimulationConfig(withMargin("0.02", "straight"), "moving"), InputError);
  EXPECT_DOUBLE_EQ(config.loop.arrival_margin, 0.02);
  EXPECT_FALSE(config.loop.retime_target);
  EXPECT_DOUBLE_EQ(config.loop.retime_window, 0.03);
  EXPECT_TRUE(ClosedLoopOptions{}.retime_target);
  EXPECT_EQ(ClosedLoopOptions{}.arrival_margin, 0.0);
  EXPECT_THROW(parseCatchSimulationConfig(withMargin("-1"), "moving"), InputError);
}

// The report's catch from q_init on the true flight, as a target whose time
// is off by `late` seconds, with the true flight as its estimate.
struct ShiftedTarget {
  Model model = loadUrdf(defaultRobotPath());
  Eigen::VectorXd q_init = (Eigen::VectorXd(6) << 0.0, 0.0, 0.0, 0.0, 0.5, 0.0).finished();
  BallTrajectory flight;
  CatchTarget target;
  double t_true = 0.0;

  explicit ShiftedTarget(double late) {
    Data data(model);
    const auto ik = makeInverseKinematics(model);
    BallState ball;
    ball.position = Eigen::Vector3d(2.0, 0.0, 0.0);
    ball.velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);
    flight = BallTrajectory(ball, BallParameters{});
    const CatchPlan plan =
        planCatch(model, data, *ik, flight, 0.0, q_init, catchopt::testing::irb120CatchPointOptions());
    t_true = plan.point.t_catch;
    target.q_catch = plan.q_catch;
    target.t_catch = t_true + late;
    target.position = plan.point.catch_point;
    target.flight = flight;
  }
};

// Options of the scene's loop: N = 10, a short hold after the catch.
ClosedLoopOptions sceneOptions() {
  ClosedLoopOptions options;
  options.num_points = 10;
  options.time_after_catch = 0.02;
  return options;
}

// The loop on scene's model and start with the given provider (conic), the
// true flight given to the loop or not.
ClosedLoopResult runScene(const ShiftedTarget& scene, const TargetProvider& provider, const ClosedLoopOptions& options,
                          bool with_ball) {
  PlantSimulator plant(scene.model, PlantOptions{});
  const auto solver = makeSolver("conic");
  ClosedLoopSetup setup;
  setup.controller_model = &scene.model;
  setup.plant = &plant;
  setup.q_init = scene.q_init;
  if (with_ball) setup.ball = scene.flight;
  setup.provider = provider;
  return runClosedLoop(setup, *solver, options);
}

// The loop on scene's constant target, with or without retiming.
ClosedLoopResult runShiftedTarget(const ShiftedTarget& scene, bool retime, bool with_ball) {
  ClosedLoopOptions options = sceneOptions();
  options.retime_target = retime;
  return runScene(
      scene, [&](double, const Eigen::VectorXd&) -> std::optional<CatchTarget> { return scene.target; }, options,
      with_ball);
}

// A provider that repeats one target (never moved: no regeneration). With
// retime_target the loop's T_catch becomes the time the flight passes the
// catch point (the catch point lies on the flight: the heuristic's own
// t_catch); without it the target keeps its wrong time.
TEST(ClosedLoopTargets, RetimedTargetFollowsTheFlightsPassage) {
  for (const bool retime : {false, true}) {
    const ShiftedTarget scene(0.008);
    const ClosedLoopResult result = runShiftedTarget(scene, retime, /*with_ball=*/true);
    EXPECT_EQ(result.summary.regenerations, 0);
    const double expected = retime ? scene.t_true : scene.t_true + 0.008;
    EXPECT_NEAR(result.final_target.t_catch, expected, 1e-6) << "retime " << retime;
    EXPECT_NEAR(result.summary.t_catch, expected, 1e-6) << "retime " << retime;
  }
}

// A first estimate far off (q_catch 0.6 rad away in every joint), then the
// true one from t = 0.05 s. The report's regeneration keeps the new path
// near the old one towards the far configuration: most solves under T_catch
// fail and the arm ends 0.19 m from the ball. Regenerated towards the chord,
// the path is short enough: fewer failed solves, less energy, a catch.
TEST(ClosedLoopTargets, ChordRegenerationRecoversFromAFarFirstEstimate) {
  const ShiftedTarget scene(0.0);
  CatchTarget far = scene.target;
  far.q_catch += Eigen::VectorXd::Constant(6, 0.6);
  far.position += Eigen::Vector3d(0.0, 0.2, 0.0);
  ClosedLoopSummary runs[2];
  for (const RegenerationReference reference : {RegenerationReference::kOldPath, RegenerationReference::kChord}) {
    ClosedLoopOptions options = sceneOptions();
    options.regeneration_reference = reference;
    const auto far_first = [&](double t, const Eigen::VectorXd&) -> std::optional<CatchTarget> {
      return t < 0.05 ? far : scene.target;
    };
    const ClosedLoopResult result = runScene(scene, far_first, options, /*with_ball=*/true);
    EXPECT_EQ(result.summary.regenerations, 1);
    runs[reference == RegenerationReference::kChord ? 1 : 0] = result.summary;
  }
  const ClosedLoopSummary &report = runs[0], &chord = runs[1];
  EXPECT_TRUE(chord.caught) << chord.catch_position_error_m << " m, " << chord.catch_velocity_error << " m/s";
  EXPECT_LT(chord.catch_position_error_m, report.catch_position_error_m);
  EXPECT_LT(chord.failed_solves, report.failed_solves);
  EXPECT_LT(chord.energy, report.energy);
}

// A target without its flight cannot be retimed: its time is kept.
TEST(ClosedLoopTargets, TargetWithoutAFlightKeepsItsTime) {
  ShiftedTarget scene(0.008);
  scene.target.flight.reset();
  const ClosedLoopResult result = runShiftedTarget(scene, /*retime=*/true, /*with_ball=*/false);
  EXPECT_NEAR(result.final_target.t_catch, scene.t_true + 0.008, 1e-12);
}

}  // namespace
}  // namespace catchopt
