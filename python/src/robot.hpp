#pragma once
// catchopt.Robot: a robot description and its Model (rigid-body dynamics of
// core/dynamics.hpp). Each call makes its own Data workspace, so one Robot
// may be used from several threads.
#include <filesystem>
#include <memory>
#include <string>

#include "catchopt/core/model.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/experiments/robot_description.hpp"

namespace catchopt::python {

struct Robot {
  RobotDescription description;
  std::shared_ptr<const Model> model;

  /// A name in the robots folder ("irb120"), a robot YAML or a URDF (relative
  /// to the working directory), as `robot:` in a configuration.
  static Robot resolve(const std::string& name_or_path) {
    Robot robot;
    robot.description = experiments::resolveRobot(name_or_path, std::filesystem::current_path().string());
    robot.model = std::make_shared<const Model>(robot.description.loadModel());
    return robot;
  }
};

}  // namespace catchopt::python
