// catchopt model info [--urdf FILE] [--json]: the robot's joints (limits,
// speed, torque limit, friction), link masses and total moving mass.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct ModelInfoArguments {
  std::string urdf = defaultRobotPath();
  bool json = false;
};

nlohmann::json modelJson(const Model& model) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < model.nq; ++i) {
    joints.push_back({{"name", model.joint_names[static_cast<std::size_t>(i)]},
                      {"lower", model.position_lower[i]},
                      {"upper", model.position_upper[i]},
                      {"velocity", model.velocity_limit[i]},
                      {"effort", model.effort_limit[i]},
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
  return {{"robot", model.name},  {"source", model.source}, {"nq", model.nq},
          {"joints", joints},     {"links", links},         {"total_moving_mass", model.movingMass()},
          {"tool_link", model.tool_link}};
}

void printTable(const Model& model) {
  std::cout << "robot " << model.name << " (" << model.source << "), " << model.nq << " revolute joints\n\n";
  std::cout << std::left << std::setw(10) << "joint" << std::right << std::setw(10) << "lower" << std::setw(10)
            << "upper" << std::setw(10) << "speed" << std::setw(10) << "effort" << std::setw(10) << "Fs"
            << std::setw(10) << "Fv" << "\n";
  std::cout << std::left << std::setw(10) << "" << std::right << std::setw(10) << "[rad]" << std::setw(10)
            << "[rad]" << std::setw(10) << "[rad/s]" << std::setw(10) << "[Nm]" << std::setw(10) << "[Nm]"
            << std::setw(10) << "[Nms/rad]" << "\n";
  std::cout << std::fixed;
  for (int i = 0; i < model.nq; ++i) {
    std::cout << std::left << std::setw(10) << model.joint_names[static_cast<std::size_t>(i)] << std::right
              << std::setprecision(4) << std::setw(10) << model.position_lower[i] << std::setw(10)
              << model.position_upper[i] << std::setw(10) << model.velocity_limit[i] << std::setprecision(2)
              << std::setw(10) << model.effort_limit[i] << std::setw(10) << model.coulomb_friction[i]
              << std::setprecision(3) << std::setw(10) << model.viscous_friction[i] << "\n";
  }
  std::cout << "\n" << std::left << std::setw(12) << "link" << std::right << std::setw(10) << "mass [kg]" << "\n";
  for (std::size_t i = 0; i < model.link_names.size(); ++i) {
    std::cout << std::left << std::setw(12) << model.link_names[i] << std::right << std::setprecision(3)
              << std::setw(10) << model.inertias[i].mass << (i == 0 ? "  (fixed base)" : "") << "\n";
  }
  std::cout << "total moving mass " << std::setprecision(3) << model.movingMass() << " kg\n";
}

void runModelInfo(const ModelInfoArguments& args) {
  const Model model = loadUrdf(args.urdf);
  if (args.json) {
    std::cout << modelJson(model).dump(2) << "\n";
  } else {
    printTable(model);
  }
}

void setupModel(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "Inspect a robot description");
  model->require_subcommand(1);
  auto [info, args] = addCommand(*model, "info", "Joints, limits, friction and link masses of a URDF robot", &runModelInfo);
  addUrdfOption(info, args->urdf);
  addJsonFlag(info, args->json);
}

const CommandRegistrar registrar(10, &setupModel);

}  // namespace
}  // namespace catchopt::cli
