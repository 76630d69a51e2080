#include <gtest/gtest.h>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"

namespace catchopt::experiments {
namespace {

const std::string kBase = R"(robot: irb120
path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]
  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]
problem:
  N: 50
  b_init: 2.5
  objective: energy
solver: ipopt
ipopt:
  tol: 1e-8
)";

Scenario parsed(const std::vector<std::pair<std::string, ParameterValue>>& overrides) {
  return parseScenario(overrideScenarioText(kBase, overrides), "base.yaml", CATCHOPT_SOURCE_DIR "/experiments");
}

TEST(ScenarioOverrides, ShortNamesSetProblemKeys) {
  EXPECT_EQ(scenarioKeyPath("N"), "problem.N");
  EXPECT_EQ(scenarioKeyPath("solver"), "solver");
  EXPECT_EQ(scenarioKeyPath("ipopt.tol"), "ipopt.tol");
  const Scenario scenario = parsed({{"N", 15.0}, {"b_init", 1e-6}, {"objective", std::string("time")},
                                    {"solver", std::string("nlopt")}, {"t_catch", 0.75}});
  EXPECT_EQ(scenario.settings.num_points, 15);
  EXPECT_DOUBLE_EQ(scenario.settings.b_init, 1e-6);
  EXPECT_EQ(scenario.settings.objective, PathObjective::kTime);
  EXPECT_EQ(scenario.solver, "nlopt");
  ASSERT_TRUE(scenario.settings.t_catch.has_value());
  EXPECT_DOUBLE_EQ(*scenario.settings.t_catch, 0.75);
}

TEST(ScenarioOverrides, DottedNamesReachBackendSectionsAndCreateThem) {
  const Scenario scenario = parsed({{"ipopt.tol", 1e-10}, {"nlopt.algorithm", std::string("mma")}});
  EXPECT_EQ(scenario.solver_options.at("ipopt").at("tol"), "1e-10");
  EXPECT_EQ(scenario.solver_options.at("nlopt").at("algorithm"), "mma");
}

TEST(ScenarioOverrides, BadValuesAndNamesAreRefusedByTheScenarioParser) {
  EXPECT_THROW(parsed({{"N", std::string("many")}}), InputError);
  EXPECT_THROW(parsed({{"objective", std::string("speed")}}), InputError);
  EXPECT_THROW(parsed({{"Nn", 10.0}}), InputError);               // unknown top-level key
  EXPECT_THROW(parsed({{"problem.NN", 10.0}}), InputError);       // unknown problem key
  EXPECT_THROW(parsed({{"solver.x", 1.0}}), InputError);          // solver is not a section
}

}  // namespace
}  // namespace catchopt::experiments
