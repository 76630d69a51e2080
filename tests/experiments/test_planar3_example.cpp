// The 3-joint planar example arm (robots/planar3) in its example scenario
// (experiments/examples/planar3_cubic.yaml): solved time- and energy-
// optimally, verified, and cross-checked between backends; robot-specific
// figures it lacks are refused with its name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt::experiments {
namespace {

const std::string kExample = std::string(CATCHOPT_SOURCE_DIR) + "/experiments/examples/planar3_cubic.yaml";

// The structure-exploiting backends' verified optima agree with Ipopt's.
// NLopt's SLSQP and Ceres take tens of seconds per solve here under the
// sequential convex programme of the viscous friction; their agreement with
// the others is checked on the registry's reference problems
// (tests/solvers/test_cross_backend.cpp, test_small_problems.cpp).
void solveAndCrossCheck(PathObjective objective) {
  Scenario scenario = loadScenario(kExample);
  ASSERT_EQ(scenario.robot.name, "planar3");
  scenario.settings.objective = objective;
  ScenarioRunOptions options;
  options.with_oracle = false;
  const ScenarioSolve reference = solveScenario(scenario, options);
  ASSERT_TRUE(reference.result.isOptimal()) << reference.result.message;
  ASSERT_TRUE(reference.verification.passed) << reference.verification.failure;
  const double optimum = reference.verification.objective;
  ASSERT_TRUE(std::isfinite(optimum) && optimum > 0.0);
  int agreeing = 0;
  for (const std::string& backend : backendsAccepting(*reference.problem)) {
    if (backend != "ipm" && backend != "reachability") continue;
    Scenario other = scenario;
    other.solver = backend;
    const ScenarioSolve solve = solveScenario(other, options);
    if (!solve.result.isOptimal()) continue;
    EXPECT_TRUE(solve.verification.passed) << backend << ": " << solve.verification.failure;
    EXPECT_NEAR(solve.verification.objective, optimum, 1e-5 * optimum) << backend;
    ++agreeing;
  }
  EXPECT_GE(agreeing, 1) << "no second backend solved the example";
}

TEST(Planar3Example, TimeOptimalIsVerifiedAndBackendsAgree) { solveAndCrossCheck(PathObjective::kTime); }

TEST(Planar3Example, EnergyOptimalIsVerifiedAndBackendsAgree) { solveAndCrossCheck(PathObjective::kEnergy); }

TEST(Planar3Example, SpeedLimitsOfTheUrdfHold) {
  Scenario scenario = loadScenario(kExample);
  ASSERT_TRUE(scenario.settings.velocity_limits);
  ScenarioRunOptions options;
  options.with_oracle = false;
  const ScenarioSolve solve = solveScenario(scenario, options);
  ASSERT_TRUE(solve.result.isOptimal()) << solve.result.message;
  EXPECT_LE(solve.verification.max_relative_velocity_violation, 1e-6);
}

// The text of the InputError parsing the example with some text replaced.
std::string errorWith(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text;
  {
    std::FILE* file = std::fopen(kExample.c_str(), "r");
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
    std::fclose(file);
  }
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) return "<<'" + from + "' not in the example>>";
    text.replace(at, from.size(), to);
  }
  try {
    (void)parseScenario(text, kExample, std::string(CATCHOPT_SOURCE_DIR) + "/experiments/examples");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(Planar3Example, HoldingTorqueLimitsAreRefusedNamingTheRobot) {
  const std::string message = errorWith({{"torque_limits: peak", "torque_limits: holding"}});
  EXPECT_NE(message.find("problem.torque_limits: robot 'planar3' defines no holding torque set"), std::string::npos)
      << message;
  EXPECT_EQ(message.find("must have dim"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(Planar3Example, BallSectionIsRefusedForWantOfAWorkspaceSphere) {
  const std::string with_ball =
      errorWith({{"  q_catch: [-0.6, 0.8, 0.9]    # rad\n", ""},
                 {"solver: ipopt", "ball:\n  position: [2, 0, 0]\n  velocity: [-3, 0, 3]\nsolver: ipopt"}});
  EXPECT_NE(with_ball.find("robot 'planar3' defines no workspace sphere"), std::string::npos) << with_ball;
  EXPECT_EQ(with_ball.find('\n'), std::string::npos) << with_ball;
}

}  // namespace
}  // namespace catchopt::experiments
