// Robot description files (robot_description.hpp).
#include "catchopt/experiments/robot_description.hpp"

#include "catchopt/core/robots_folder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/robots_folder.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {

std::string pathFrom(const std::filesystem::path& base_dir, const std::string& file) {
  const std::filesystem::path path(file);
  return path.is_absolute() ? file : (base_dir / path).string();
}

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

RobotDescription loadRobotDescription(const std::string& yaml_path) {
  const YamlReader root = YamlReader::fromFile(yaml_path);
  root.rejectUnknownKeys({"name", "urdf", "holding_torque_limits", "workspace_sphere", "armature", "tool_link"});
  RobotDescription robot;
  robot.name = root.getString("name");
  robot.urdf_path = pathFrom(std::filesystem::path(yaml_path).parent_path(), root.getString("urdf"));
  if (auto holding = root.optionalDoubles("holding_torque_limits")) {
    if (holding->empty()) root.fail("holding_torque_limits", "expected one number per joint");
    for (double limit : *holding)
      if (!(std::isfinite(limit) && limit > 0.0)) root.fail("holding_torque_limits", "every limit must be > 0");
    robot.holding_torque_limits =
        Eigen::Map<const Eigen::VectorXd>(holding->data(), static_cast<Eigen::Index>(holding->size()));
  }
  if (auto sphere = root.optionalChild("workspace_sphere")) {
    sphere->rejectUnknownKeys({"centre", "radius"});
    const std::vector<double> centre = sphere->getDoubles("centre");
    if (centre.size() != 3 || !allFinite(centre)) sphere->fail("centre", "expected 3 finite numbers [m]");
    WorkspaceSphere workspace;
    workspace.centre = Eigen::Vector3d(centre[0], centre[1], centre[2]);
    workspace.radius = sphere->getDouble("radius");
    if (!(std::isfinite(workspace.radius) && workspace.radius > 0.0)) sphere->fail("radius", "must be > 0 [m]");
    robot.workspace_sphere = workspace;
  }
  if (auto armature = root.optionalDoubles("armature")) {
    for (double inertia : *armature)
      if (!(std::isfinite(inertia) && inertia >= 0.0)) root.fail("armature", "every entry must be finite and >= 0 [kg m^2]");
    robot.armature = Eigen::Map<const Eigen::VectorXd>(armature->data(), static_cast<Eigen::Index>(armature->size()));
  }
  if (root.has("tool_link")) {
    robot.tool_link = root.getString("tool_link");
    if (robot.tool_link.empty()) root.fail("tool_link", "expected a link name of the URDF");
  }
  // Per-joint lists and the tool link are checked against the URDF here, so
  // that a figure that does not fit is refused with the file that holds it.
  try {
    (void)robot.loadModel();
  } catch (const InputError& error) {
    throw InputError(yaml_path + ": " + error.what());
  }
  return robot;
}

std::string robotsFolder() { return robotsFolderPath(); }

std::vector<std::string> knownRobots() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(robotsFolder(), error)) {
    const std::string name = entry.path().filename().string();
    if (std::filesystem::is_regular_file(entry.path() / (name + ".yaml"))) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// A URDF, with the robot description of the same stem beside it when there is one.
RobotDescription urdfRobot(const std::string& urdf_path) {
  const std::filesystem::path urdf(urdf_path);
  if (!std::filesystem::is_regular_file(urdf)) throw InputError(urdf_path + ": cannot read");
  const std::filesystem::path yaml = std::filesystem::path(urdf).replace_extension(".yaml");
  if (std::filesystem::is_regular_file(yaml)) {
    RobotDescription robot = loadRobotDescription(yaml.string());
    std::error_code error;
    if (!std::filesystem::equivalent(robot.urdf_path, urdf, error)) {
      throw InputError(yaml.string() + ": urdf: names " + robot.urdf_path + ", not " + urdf_path);
    }
    robot.urdf_path = urdf_path;
    return robot;
  }
  RobotDescription bare;
  bare.name = urdf.stem().string();
  bare.urdf_path = urdf_path;
  return bare;
}

}  // namespace

RobotDescription resolveRobot(const std::string& robot, const std::string& base_dir) {
  const std::filesystem::path given(robot);
  const std::string extension = given.extension().string();
  const bool is_file = robot.find('/') != std::string::npos || extension == ".yaml" || extension == ".urdf";
  if (!is_file) {
    const std::vector<std::string> known = knownRobots();
    if (std::find(known.begin(), known.end(), robot) == known.end()) {
      std::string list;
      for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
      throw InputError("unknown robot " + quotedText(robot) + " (known robots in " + robotsFolder() + ": " + list +
                       "; or give a robot YAML or a URDF file)");
    }
    return loadRobotDescription((std::filesystem::path(robotsFolder()) / robot / (robot + ".yaml")).string());
  }
  const std::string path = pathFrom(base_dir, robot);
  if (extension == ".urdf") return urdfRobot(path);
  if (extension != ".yaml") throw InputError(quotedText(robot) + ": expected a robot name, a robot YAML (.yaml) or a URDF (.urdf)");
  return loadRobotDescription(path);
}

}  // namespace catchopt::experiments
