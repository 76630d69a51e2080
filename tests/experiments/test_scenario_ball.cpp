#include <gtest/gtest.h>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario.hpp"

namespace catchopt::experiments {
namespace {

Scenario parse(const std::string& ball, const std::string& problem_extra = "", const std::string& path_extra = "") {
  const std::string text = "robot: irb120\nball:\n" + ball +
                           "path:\n  kind: cubic\n  q_init: [0, 0, 0, 0, 0, 0]\n" + path_extra +
                           "problem:\n  N: 20\n  b_init: 1\n  objective: energy\n" + problem_extra;
  return parseScenario(text, "ball.yaml", CATCHOPT_SOURCE_DIR "/experiments");
}

TEST(ScenarioBall, ReportBallGivesAReachableCatchAndItsTime) {
  const Scenario scenario = parse("  position: [2, 0, 0]\n  velocity: [-3.15, 0, 2.86]\n");
  ASSERT_TRUE(scenario.ball.has_value());
  ASSERT_TRUE(scenario.settings.t_catch.has_value());
  EXPECT_DOUBLE_EQ(*scenario.settings.t_catch, scenario.ball->t_catch);
  EXPECT_GT(scenario.ball->t_catch, 0.3);
  EXPECT_LT(scenario.ball->t_catch, 0.6);
  // The ball is at the catch point at t_catch (no drag: the parabola).
  const Eigen::Vector3d g(0, 0, -9.81);
  const double t = scenario.ball->t_catch;
  const Eigen::Vector3d ball = scenario.ball->position + scenario.ball->velocity * t + 0.5 * g * t * t;
  EXPECT_LT((ball - scenario.ball->catch_point).norm(), 1e-9);
  // And the flange is there at q_catch (tool offset 0).
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  forwardKinematics(model, data, scenario.q_catch);
  EXPECT_LT((flangePlacement(model, data).translation() - scenario.ball->catch_point).norm(), 1e-9);
  // The path's tangents follow the catch configuration.
  EXPECT_LT((scenario.dq_start - 0.5 * scenario.q_catch).norm(), 1e-12);
}

TEST(ScenarioBall, RandomThrowsAreReproducibleAndDifferBySeed) {
  const Scenario a = parse("  random_seed: 7\n");
  const Scenario b = parse("  random_seed: 7\n");
  const Scenario c = parse("  random_seed: 8\n");
  EXPECT_EQ(a.q_catch, b.q_catch);
  EXPECT_EQ(a.ball->velocity, b.ball->velocity);
  EXPECT_GT((a.ball->catch_point - c.ball->catch_point).norm(), 1e-6);
  EXPECT_EQ(a.ball->random_seed, 7);
}

TEST(ScenarioBall, RefusesUncatchableThrowsAndContradictions) {
  EXPECT_THROW(parse("  position: [2, 0, 0]\n  velocity: [3, 0, 2]\n"), InputError);  // thrown away
  EXPECT_THROW(parse("  position: [2, 0, 0]\n  velocity: [-3.15, 0, 2.86]\n  random_seed: 1\n"), InputError);
  EXPECT_THROW(parse("  position: [2, 0]\n  velocity: [-3.15, 0, 2.86]\n"), InputError);
  EXPECT_THROW(parse("  position: [2, 0, 0]\n  velocity: [-3.15, 0, 2.86]\n", "", "  q_catch: [0, 0, 0, 0, 0, 0]\n"),
               InputError);
  EXPECT_THROW(parse("  position: [2, 0, .nan]\n  velocity: [-3.15, 0, 2.86]\n"), InputError);
  try {
    parse("  position: [2, 0, 0]\n  velocity: [3, 0, 2]\n");
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not catchable"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace catchopt::experiments
