#pragma once
// The closed loop of `catchopt simulate` from a configuration document
// (config.hpp; experiments/closed_loop.yaml shows every key): the robot, the
// first path of any kind (made by makePath, path_config.hpp: cubic, quartic
// and smooth to the ball's catch configuration, the cubic left to the loop
// with its slopes; waypoints and samples as they are, their end the catch
// configuration, docs/closed_loop.md), the problem each solve poses (problem.N,
// objective, gamma, t_catch: ball | none, b_init of the first solve,
// sqrt_device ...), the ball and its catch point, the loop itself (sample
// time, termination, path estimator, catch check, the mismatched plant,
// a moving catch point) and the backend, into control's plain
// CatchSimulationConfig. Problem settings the loop cannot honour (a torque
// set other than peak, speed or acceleration limits, s_begin or b_end other
// than 0, a numeric t_catch) are refused, not ignored.

#include <string>
#include <vector>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/experiments/config.hpp"

namespace catchopt {

/// Needs path, problem, ball and loop. Throws InputError with the file and
/// key for any bad or missing entry.
CatchSimulationConfig catchSimulationFromConfig(const experiments::ConfigDocument& document);
CatchSimulationConfig loadCatchSimulationConfig(const std::string& path);
/// From text; relative paths from base_dir ("" : the working directory).
CatchSimulationConfig parseCatchSimulationConfig(const std::string& yaml_text, const std::string& source,
                                                 const std::string& base_dir = "");

namespace experiments {
/// The options section of backend name in document, key -> value text (empty if none).
std::map<std::string, std::string> solverOptionsFromConfig(const ConfigDocument& document, const std::string& name);
/// The ConfigKey rows of `loop:`.
const std::vector<ConfigKey>& loopConfigKeys();
}  // namespace experiments

}  // namespace catchopt
