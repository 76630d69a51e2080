#pragma once
// The closed-loop configuration file of `catchopt simulate` (layout in
// experiments/closed_loop.yaml), read strictly (an unknown key, a wrong type
// or a bad value is an InputError naming the key) into control's plain
// CatchSimulationConfig. `robot:` names a robot description or a URDF
// (resolveRobot, robot_description.hpp, relative to the working directory);
// the catch point's workspace sphere comes from the robot's description.
// A configuration of its own, separate from the single-solve scenarios.

#include <string>

#include "catchopt/control/catch_simulation.hpp"

namespace catchopt {

/// Throws InputError with the file and key for any bad entry.
CatchSimulationConfig loadCatchSimulationConfig(const std::string& path);
CatchSimulationConfig parseCatchSimulationConfig(const std::string& yaml_text, const std::string& source);

}  // namespace catchopt
