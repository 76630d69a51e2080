#include "catchopt/core/robot_description.hpp"

#include "catchopt/core/error.hpp"

namespace catchopt {

const Eigen::VectorXd& RobotDescription::holdingTorqueLimits() const {
  if (!holding_torque_limits) throw InputError("robot '" + name + "' defines no holding torque set");
  return *holding_torque_limits;
}

const WorkspaceSphere& RobotDescription::workspaceSphere() const {
  if (!workspace_sphere) throw InputError("robot '" + name + "' defines no workspace sphere");
  return *workspace_sphere;
}

CatchPointOptions RobotDescription::catchPointOptions() const {
  CatchPointOptions options;
  options.workspace_centre = workspaceSphere().centre;
  options.workspace_radius = workspaceSphere().radius;
  return options;
}

}  // namespace catchopt
