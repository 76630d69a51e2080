#pragma once
// Sweep cells as edits of a scenario file.
//
// A cell's parameters are applied to the base scenario's YAML text by key
// path, and the result is read by the ordinary scenario parser, so a swept
// value is checked exactly like one written in the file (and "torque_limits:
// holding" means the same in both). Short names stand for their key under
// problem: (every key of problemConfigKeys(): N, b_init, t_catch, objective,
// torque_limits, ...); "solver" is the top-level key; any dotted name is a
// full path ("ipopt.tol", "path.tangent_factors", "ball.random_seed").

#include <string>
#include <utility>
#include <vector>

#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

/// The YAML key path a sweep parameter sets, e.g. "N" -> "problem.N".
std::string scenarioKeyPath(const std::string& parameter_name);

/// yaml_text with every (name, value) set (maps created where missing).
/// Numbers that are whole are written as integers. Throws InputError if a
/// path runs through a non-map value.
std::string overrideScenarioText(const std::string& yaml_text,
                                 const std::vector<std::pair<std::string, ParameterValue>>& overrides);

/// The scenario of one sweep cell: the base scenario's text (spec.scenario_path)
/// with the cell's values set, read as if it were that file (relative robot
/// paths resolve against its folder). Throws InputError like parseScenario.
Scenario cellScenario(const std::string& base_text, const SweepSpec& spec,
                      const std::vector<std::pair<std::string, ParameterValue>>& values);

/// The report's problem as key settings: torque limits at interval midpoints
/// only, no joint speed limits, no viscous friction in the optimizer and no
/// rotor inertia (velocity_limits: false, discretization: midpoint, friction:
/// coulomb, armature: none). The defaults are the physically faithful problem.
const std::vector<std::pair<std::string, ParameterValue>>& reportProblemOverrides();

/// "KEY=VALUE" command-line settings (`--set`) as overrides; KEY as a sweep
/// parameter name (scenarioKeyPath), VALUE read as YAML. Throws InputError.
std::vector<std::pair<std::string, ParameterValue>> parseKeySettings(const std::vector<std::string>& settings);

/// The configuration file at path with the overrides set, read as that file
/// (relative paths from its folder). Throws InputError like loadConfig.
ConfigDocument loadConfigWithOverrides(const std::string& path,
                                       const std::vector<std::pair<std::string, ParameterValue>>& overrides);

}  // namespace catchopt::experiments
