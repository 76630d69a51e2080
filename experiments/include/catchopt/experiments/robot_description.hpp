#pragma once
// Robot description files, robots/<name>/<name>.yaml: what the robot's URDF
// cannot say (robots/irb120/irb120.yaml shows the layout):
//
//   name: irb120
//   urdf: irb120.urdf                  # relative to this file, or absolute
//   holding_torque_limits: [6 numbers] # [N m], optional
//   workspace_sphere:                  # optional
//     centre: [x, y, z]                # [m], base frame
//     radius: 0.58                     # [m]
//   armature: [6 numbers]              # [kg m^2] at the joint side, optional (0)
//   tool_link: link_6                  # optional; default: the URDF's last link
//
// Read strictly (an unknown key, a wrong type or a bad value is an
// InputError naming the file and key) into core's plain RobotDescription;
// the URDF is loaded once to check the per-joint lists' lengths and the tool
// link (RobotDescription::loadModel).

#include <string>
#include <vector>

#include "catchopt/core/robot_description.hpp"

namespace catchopt::experiments {

/// Reads a robot description file.
RobotDescription loadRobotDescription(const std::string& yaml_path);

/// The robot a configuration names:
///  - a name, e.g. "irb120": the description robots/irb120/irb120.yaml in
///    the robots folder (robotsFolder()); an unknown name is refused with
///    the list of known robots;
///  - a robot description file (*.yaml);
///  - a URDF (*.urdf), with the robot description of the same stem beside
///    it when there is one (it must name this URDF), else bare: no holding
///    set, no workspace sphere.
/// A relative file path is taken from base_dir (the folder of the file that
/// names it). Throws InputError.
RobotDescription resolveRobot(const std::string& robot, const std::string& base_dir);

/// The folder of the shipped robots (the parent of defaultRobotDescriptionPath()'s folder).
std::string robotsFolder();
/// The robot names of robotsFolder(): every NAME with NAME/NAME.yaml, sorted.
std::vector<std::string> knownRobots();

}  // namespace catchopt::experiments
