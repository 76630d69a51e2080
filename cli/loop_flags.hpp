#pragma once
// What `simulate` and `catch-study` share: a closed-loop file read with its
// --set overrides, and the loop flags (--N, --ts, --solver, --objective)
// applied over it. Header only, for the command_*.cpp files.

#include <optional>
#include <string>
#include <vector>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "command_support.hpp"

namespace catchopt::cli {

struct LoopFlags {
  std::string config;
  std::vector<std::string> settings;  ///< --set KEY=VALUE
  std::optional<int> num_points;
  std::optional<double> sample_time;
  std::string solver;
  std::string objective;
};

/// The file's closed loop with every given flag over it. Not validated here:
/// the caller adds its own flags and then checks ClosedLoopOptions::IsValid
/// (--ts 0 or --N 0 are refused there, not taken for "not given").
inline CatchSimulationConfig loopConfigFromFlags(const LoopFlags& flags) {
  const experiments::ConfigDocument document =
      experiments::loadConfigWithOverrides(flags.config, experiments::parseKeySettings(flags.settings));
  CatchSimulationConfig config = catchSimulationFromConfig(document);
  if (flags.num_points) config.loop.num_points = *flags.num_points;
  if (flags.sample_time) config.loop.sample_time = *flags.sample_time;
  if (!flags.solver.empty()) {
    config.solver = flags.solver;
    config.solver_options = experiments::solverOptionsFromConfig(document, flags.solver);
  }
  if (!flags.objective.empty()) config.loop.objective = objectiveOption(flags.objective);
  return config;
}

}  // namespace catchopt::cli
