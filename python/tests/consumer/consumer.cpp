// consumer SCENARIO OBJECTIVE BACKEND...: solves the scenario file for
// OBJECTIVE (time, energy, time-energy) with each backend through the
// installed library and prints "backend T E" per line; the robot is
// found at run time (robots_folder.hpp), relative to this program's prefix.
#include <cstdio>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/problems/path_objective.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: consumer SCENARIO OBJECTIVE BACKEND...\n");
    return 2;
  }
  try {
    catchopt::experiments::Scenario scenario = catchopt::experiments::loadScenario(argv[1]);
    const auto objective = catchopt::pathObjectiveFromString(argv[2]);
    if (!objective) throw catchopt::InputError(std::string("unknown objective '") + argv[2] + "'");
    scenario.settings.objective = *objective;
    for (int k = 3; k < argc; ++k) {
      scenario.solver = argv[k];
      catchopt::experiments::ScenarioRunOptions options;
      options.with_oracle = false;
      const auto solve = catchopt::experiments::solveScenario(scenario, options);
      std::printf("%s %.17g %.17g\n", argv[k], solve.verification.duration, solve.verification.energy);
    }
  } catch (const catchopt::InputError& error) {
    std::fprintf(stderr, "consumer: error: %s\n", error.what());
    return 2;
  }
  return 0;
}
