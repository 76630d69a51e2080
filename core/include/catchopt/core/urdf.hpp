#pragma once
// Reading a robot Model from URDF (parsed by urdfdom).
//
// Supported: one serial chain of revolute joints from the root link; fixed
// joints are merged into the body they hang from (inertias combined with the
// parallel-axis theorem). Torque limits come from <limit effort>, Coulomb
// friction from <dynamics friction>, viscous friction from <dynamics damping>.
// Anything else (a branch, a prismatic, continuous, floating or planar joint,
// a moving link without <inertial>, a non-physical inertia, inconsistent
// limits, a non-finite number, text that is not URDF) is refused with a
// ModelError whose one-line message names the file and the element.

#include <string>

#include "catchopt/core/model.hpp"

namespace catchopt {

/// Reads and validates the URDF file at path. Throws ModelError.
Model loadUrdf(const std::string& path);

/// Parses URDF text; source_name is used in error messages and Model::source.
/// Throws ModelError.
Model parseUrdf(const std::string& xml, const std::string& source_name);

/// Path of the shipped ABB IRB 120 URDF, irb120/irb120.urdf in the robots
/// folder found at run time (robotsFolderPath(), robots_folder.hpp).
std::string defaultRobotPath();
/// Path of its robot description file, robots/irb120/irb120.yaml (what the
/// URDF cannot say; read by experiments' loadRobotDescription).
std::string defaultRobotDescriptionPath();

}  // namespace catchopt
