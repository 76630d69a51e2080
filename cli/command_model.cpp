// catchopt model info [--robot NAME|FILE | --urdf FILE] [--json]: the
// robot's joints (limits, speed, torque limits, friction, rotor inertia),
// link masses, total moving mass, and what its description adds to the URDF
// (holding torque set, workspace sphere, tool link): the model the problems
// are built on, not the bare URDF.
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "catchopt/core/model.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct ModelInfoArguments {
  std::string robot = "irb120";
  std::string urdf;
  bool json = false;
};

nlohmann::json optionalVectorJson(const std::optional<Eigen::VectorXd>& v) {
  return v ? vectorJson(*v) : nlohmann::json();
}

nlohmann::json modelJson(const RobotDescription& robot, const Model& model) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < model.nq; ++i) {
    joints.push_back({{"name", model.joint_names[static_cast<std::size_t>(i)]},
                      {"lower", model.position_lower[i]},
                      {"upper", model.position_upper[i]},
                      {"velocity", model.velocity_limit[i]},
                      {"effort", model.effort_limit[i]},
                      {"holding_effort", robot.holding_torque_limits
                                             ? nlohmann::json((*robot.holding_torque_limits)[i])
                                             : nlohmann::json()},
                      {"coulomb_friction", model.coulomb_friction[i]},
                      {"viscous_friction", model.viscous_friction[i]},
                      {"armature", model.armature[i]}});
  }
  nlohmann::json links = nlohmann::json::array();
  for (std::size_t i = 0; i < model.link_names.size(); ++i) {
    links.push_back({{"name", model.link_names[i]},
                     {"mass", model.inertias[i].mass},
                     {"moving", i > 0},
                     {"merged", model.merged_links[i]}});
  }
  nlohmann::json sphere = nullptr;
  if (robot.workspace_sphere) {
    const WorkspaceSphere& w = *robot.workspace_sphere;
    sphere = {{"centre", {w.centre.x(), w.centre.y(), w.centre.z()}}, {"radius", w.radius}};
  }
  return {{"robot", model.name},
          {"description", robot.name},
          {"source", model.source},
          {"nq", model.nq},
          {"joints", joints},
          {"links", links},
          {"total_moving_mass", model.movingMass()},
          {"tool_link", model.tool_link},
          {"holding_torque_limits", optionalVectorJson(robot.holding_torque_limits)},
          {"workspace_sphere", sphere}};
}

void printJoints(const RobotDescription& robot, const Model& model) {
  const char* heads[] = {"lower", "upper", "speed", "effort", "holding", "Fs", "Fv", "armature"};
  const char* units[] = {"[rad]", "[rad]", "[rad/s]", "[Nm]", "[Nm]", "[Nm]", "[Nms/rad]", "[kg m^2]"};
  std::cout << std::left << std::setw(10) << "joint" << std::right;
  for (const char* head : heads) std::cout << std::setw(10) << head;
  std::cout << "\n" << std::left << std::setw(10) << "" << std::right;
  for (const char* unit : units) std::cout << std::setw(10) << unit;
  std::cout << "\n" << std::fixed;
  for (int i = 0; i < model.nq; ++i) {
    std::cout << std::left << std::setw(10) << model.joint_names[static_cast<std::size_t>(i)] << std::right
              << std::setprecision(4) << std::setw(10) << model.position_lower[i] << std::setw(10)
              << model.position_upper[i] << std::setw(10) << model.velocity_limit[i] << std::setprecision(2)
              << std::setw(10) << model.effort_limit[i];
    if (robot.holding_torque_limits) {
      std::cout << std::setw(10) << (*robot.holding_torque_limits)[i];
    } else {
      std::cout << std::setw(10) << "-";
    }
    std::cout << std::setw(10) << model.coulomb_friction[i] << std::setprecision(3) << std::setw(10)
              << model.viscous_friction[i] << std::setprecision(4) << std::setw(10) << model.armature[i] << "\n";
  }
}

void printTable(const RobotDescription& robot, const Model& model) {
  std::cout << "robot " << model.name << " (" << model.source << "), " << model.nq << " revolute joints\n";
  const bool bare = !robot.holding_torque_limits && !robot.workspace_sphere && !robot.armature && robot.tool_link.empty();
  std::cout << "description " << robot.name << (bare ? " (the bare URDF: no robot YAML beside it)" : "") << "\n\n";
  printJoints(robot, model);
  std::cout << "\n" << std::left << std::setw(12) << "link" << std::right << std::setw(10) << "mass [kg]" << "\n";
  for (std::size_t i = 0; i < model.link_names.size(); ++i) {
    std::cout << std::left << std::setw(12) << model.link_names[i] << std::right << std::setprecision(3)
              << std::setw(10) << model.inertias[i].mass << (i == 0 ? "  (fixed base)" : "") << "\n";
  }
  std::cout << "total moving mass " << std::setprecision(3) << model.movingMass() << " kg\n";
  std::cout << "tool link " << model.tool_link << "\n";
  if (robot.workspace_sphere) {
    const WorkspaceSphere& w = *robot.workspace_sphere;
    std::cout << "workspace sphere: centre (" << w.centre.x() << ", " << w.centre.y() << ", " << w.centre.z()
              << ") m, radius " << w.radius << " m\n";
  } else {
    std::cout << "workspace sphere: none\n";
  }
}

void runModelInfo(const ModelInfoArguments& args) {
  // --urdf names a URDF (with its description beside it, if any); --robot
  // a shipped robot, a description file or a URDF alike.
  const RobotDescription robot = experiments::resolveRobot(args.urdf.empty() ? args.robot : args.urdf, "");
  const Model model = robot.loadModel();
  if (args.json) {
    std::cout << modelJson(robot, model).dump(2) << "\n";
  } else {
    printTable(robot, model);
  }
}

void setupModel(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "Inspect a robot description");
  model->require_subcommand(1);
  auto [info, args] = addCommand(*model, "info",
                                 "Joints, limits, friction, rotor inertia and link masses of a robot, as the problems see it",
                                 &runModelInfo);
  CLI::Option* robot = info->add_option("--robot", args->robot, "Robot name (robots/NAME/NAME.yaml), robot YAML or URDF")
                           ->capture_default_str();
  info->add_option("--urdf", args->urdf, "A URDF (with the robot YAML of its stem beside it, if any)")->excludes(robot);
  addJsonFlag(info, args->json);
}

const CommandRegistrar registrar(10, &setupModel);

}  // namespace
}  // namespace catchopt::cli
