// catchopt dynamics [--urdf FILE] --q ... [--qd ...] [--qdd ...] [--json]:
// inverse dynamics, mass, gravity, Coriolis and friction terms and the flange
// pose at one state.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "command.hpp"
#include "command_support.hpp"
#include "vector_arguments.hpp"

namespace catchopt::cli {
namespace {

struct DynamicsArguments {
  std::string urdf = defaultRobotPath();
  std::string q, qd, qdd;
  std::string tool_link;  ///< "" = the URDF's last link
  bool json = false;
};

void printVector(const std::string& label, const Eigen::VectorXd& v) {
  std::cout << std::left << std::setw(10) << label << std::right;
  for (Eigen::Index i = 0; i < v.size(); ++i) std::cout << std::setw(12) << v[i];
  std::cout << "\n";
}

void printMatrix(const std::string& label, const Eigen::MatrixXd& m) {
  std::cout << label << "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) printVector("", m.row(i).transpose());
}

void runDynamics(const DynamicsArguments& args) {
  Model model = loadUrdf(args.urdf);
  if (!args.tool_link.empty()) {
    try {
      model.setToolLink(args.tool_link);
    } catch (const InputError& error) {
      throw InputError(std::string("--tool-link: ") + error.what());
    }
  }
  const Eigen::VectorXd q = parseVectorArgument(args.q, "--q", model.nq);
  const Eigen::VectorXd qd =
      args.qd.empty() ? Eigen::VectorXd::Zero(model.nq) : parseVectorArgument(args.qd, "--qd", model.nq);
  const Eigen::VectorXd qdd =
      args.qdd.empty() ? Eigen::VectorXd::Zero(model.nq) : parseVectorArgument(args.qdd, "--qdd", model.nq);
  Data data(model);
  rnea(model, data, q, qd, qdd);
  crba(model, data, q);
  computeGravity(model, data, q);
  computeCoriolisMatrix(model, data, q, qd);
  computeFriction(model, data, qd);
  forwardKinematics(model, data, q);
  const Eigen::Isometry3d& flange = flangePlacement(model, data);
  if (args.json) {
    const nlohmann::json out = {
        {"tau", vectorJson(data.tau)},
        {"M", rowsJson(data.M)},
        {"g", vectorJson(data.g)},
        {"C", rowsJson(data.C)},
        {"friction", vectorJson(data.friction)},
        {"flange", {{"link", model.tool_link},
                    {"position", vectorJson(flange.translation())},
                    {"rotation", rowsJson(flange.linear())}}}};
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << std::fixed << std::setprecision(5);
  std::cout << "tau = M qdd + C qd + g (no friction) [Nm]\n";
  printVector("q", q);
  printVector("qd", qd);
  printVector("qdd", qdd);
  printVector("tau", data.tau);
  printVector("g", data.g);
  printVector("friction", data.friction);
  printMatrix("M [kg m^2]", data.M);
  printMatrix("C [kg m^2/s]", data.C);
  printVector("flange", flange.translation());
  printMatrix("flange rotation", flange.linear());
}

void setupDynamics(CLI::App& app) {
  auto [command, args] = addCommand(app, "dynamics", "Rigid-body dynamics terms and flange pose at one state", &runDynamics);
  addUrdfOption(command, args->urdf);
  command->add_option("--q", args->q, "Joint positions v1,...,vn [rad]")->required();
  command->add_option("--qd", args->qd, "Joint velocities [rad/s] (default 0)");
  command->add_option("--qdd", args->qdd, "Joint accelerations [rad/s^2] (default 0)");
  command->add_option("--tool-link", args->tool_link,
                      "Link whose frame is reported as the flange (default: the URDF's last link)");
  addJsonFlag(command, args->json);
}

const CommandRegistrar registrar(11, &setupDynamics);

}  // namespace
}  // namespace catchopt::cli
