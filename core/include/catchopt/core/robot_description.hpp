#pragma once
// What a robot's URDF cannot say: the figures the toolkit needs beyond the
// kinematic and inertial model (Model, urdf.hpp). Each shipped robot has a
// folder robots/<name>/ with <name>.urdf and <name>.yaml; experiments reads
// the YAML file (loadRobotDescription, experiments/robot_description.hpp) and
// core sees only this plain struct, so core needs no YAML library.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

/// A sphere in the base frame: the catch-point heuristic's workspace.
struct WorkspaceSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m]
  double radius = 0.0;                               ///< [m], > 0
};

struct RobotDescription {
  std::string name;       ///< e.g. "irb120"; used in messages
  std::string urdf_path;  ///< the robot's URDF (loadUrdf)
  /// The tight "holding" torque set [N m], one per joint, symmetric
  /// (`torque_limits: holding`); nullopt when the robot defines none.
  std::optional<Eigen::VectorXd> holding_torque_limits;
  /// The catch-point workspace; nullopt when the robot defines none.
  std::optional<WorkspaceSphere> workspace_sphere;
  /// Reflected rotor inertia per joint [kg m^2] at the joint side
  /// (J_rotor * gear_ratio^2), added to diag(M); nullopt = zero.
  std::optional<Eigen::VectorXd> armature;
  /// Link whose frame is the tool frame; "" = the URDF's last link.
  std::string tool_link;

  /// The holding set; throws InputError "robot '<name>' defines no holding
  /// torque set" when it has none.
  const Eigen::VectorXd& holdingTorqueLimits() const;
  /// The holding set for a problem of nq joints; also throws when its size
  /// differs from nq (both messages name the robot).
  const Eigen::VectorXd& holdingTorqueLimits(Eigen::Index nq) const;
  /// The workspace sphere; throws InputError naming the robot when it has none.
  const WorkspaceSphere& workspaceSphere() const;
  /// CatchPointOptions with this robot's workspace sphere and the defaults otherwise.
  CatchPointOptions catchPointOptions() const;

  /// The robot's Model: its URDF (loadUrdf) with the armature and tool link
  /// applied. Throws ModelError for a bad URDF and InputError naming the
  /// robot and key when a figure does not fit the URDF (a per-joint list of
  /// the wrong length, an unknown tool link).
  Model loadModel() const;
};

}  // namespace catchopt
