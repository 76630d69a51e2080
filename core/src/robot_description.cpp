#include "catchopt/core/robot_description.hpp"

#include <cmath>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {

const Eigen::VectorXd& RobotDescription::holdingTorqueLimits() const {
  if (!holding_torque_limits) {
    throw InputError("robot " + quotedText(name) + " defines no holding torque set (no holding_torque_limits in its robot YAML)");
  }
  return *holding_torque_limits;
}

const Eigen::VectorXd& RobotDescription::holdingTorqueLimits(Eigen::Index nq) const {
  const Eigen::VectorXd& limits = holdingTorqueLimits();
  if (limits.size() != nq) {
    throw InputError("the holding torque set of robot " + quotedText(name) + " has " + std::to_string(limits.size()) +
                     " entries, the problem " + std::to_string(nq) + " joints");
  }
  return limits;
}

const WorkspaceSphere& RobotDescription::workspaceSphere() const {
  if (!workspace_sphere) {
    throw InputError("robot '" + name +
                     "' defines no workspace sphere (no workspace_sphere in its robot YAML), which the catch point needs");
  }
  return *workspace_sphere;
}

CatchPointOptions RobotDescription::catchPointOptions() const {
  CatchPointOptions options;
  options.workspace_centre = workspaceSphere().centre;
  options.workspace_radius = workspaceSphere().radius;
  return options;
}

Model RobotDescription::loadModel() const {
  Model model = loadUrdf(urdf_path);
  const auto per_joint = [&](const char* key, const Eigen::VectorXd& values) {
    if (values.size() != model.nq) {
      throw InputError("robot " + quotedText(name) + ": " + key + " has " + std::to_string(values.size()) + " entries, its URDF " +
                       std::to_string(model.nq) + " joints");
    }
  };
  if (holding_torque_limits) per_joint("holding_torque_limits", *holding_torque_limits);
  if (armature) {
    per_joint("armature", *armature);
    for (Eigen::Index j = 0; j < armature->size(); ++j) {
      if (!(std::isfinite((*armature)[j]) && (*armature)[j] >= 0.0)) {
        throw InputError("robot " + quotedText(name) + ": armature must be finite and >= 0 [kg m^2]");
      }
    }
    model.armature = *armature;
  }
  if (!tool_link.empty()) {
    try {
      model.setToolLink(tool_link);
    } catch (const InputError& error) {
      throw InputError(std::string("tool_link: ") + error.what());
    }
  }
  return model;
}

}  // namespace catchopt
