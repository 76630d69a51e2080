#pragma once
// The shipped IRB 120's description (robots/irb120/irb120.yaml) read once per
// test program, and the catch-point options with its workspace sphere.

#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/robot_description.hpp"

namespace catchopt::testing {

inline const RobotDescription& irb120Description() {
  static const RobotDescription robot = experiments::loadRobotDescription(defaultRobotDescriptionPath());
  return robot;
}

inline CatchPointOptions irb120CatchPointOptions() { return irb120Description().catchPointOptions(); }

}  // namespace catchopt::testing
