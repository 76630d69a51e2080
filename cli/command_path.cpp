// catchopt path --config FILE [--samples K] [--out FILE]
// Builds the path of a file's `path:` section (any kind, path_config.hpp;
// experiments/path.yaml, a scenario file, experiments/examples/) and writes
// K samples of s, q, q', q'' as CSV.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct PathArguments {
  std::string config;
  int samples = 101;
  std::string out;
};

void writeSamples(const GeometricPath& path, int samples, std::ostream& out) {
  const int n = path.dof();
  out << "s";
  for (const char* prefix : {"q", "dq", "ddq"}) {
    for (int j = 1; j <= n; ++j) out << "," << prefix << j;
  }
  out << "\n" << std::setprecision(12);
  Eigen::VectorXd q(n), dq(n), ddq(n);
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(samples - 1);
    path.evaluate(s, q, dq, ddq);
    out << s;
    for (const Eigen::VectorXd* v : {&q, &dq, &ddq}) {
      for (int j = 0; j < n; ++j) out << "," << (*v)(j);
    }
    out << "\n";
  }
}

// A path file holds robot and path; a scenario file (with a problem
// section) is read whole, so that a ball section can give q_catch.
std::unique_ptr<GeometricPath> pathOf(const std::string& file) {
  const auto root = experiments::YamlReader::fromFile(file);
  if (root.has("problem")) return experiments::makeScenarioPath(experiments::loadScenario(file));
  root.rejectUnknownKeys({"robot", "path"});
  const std::string base_dir = std::filesystem::path(file).parent_path().string();
  RobotDescription robot;
  try {
    robot = experiments::resolveRobot(root.optionalString("robot").value_or("default"), base_dir);
  } catch (const InputError& error) {
    root.fail("robot", error.what());
  }
  const experiments::PathConfig config = experiments::readPathConfig(root.child("path"), base_dir);
  return experiments::makePath(config, loadUrdf(robot.urdf_path));
}

void runPath(const PathArguments& args) {
  if (args.samples < 2) throw InputError("--samples must be >= 2");
  const std::unique_ptr<GeometricPath> path = pathOf(args.config);
  if (args.out.empty()) {
    writeSamples(*path, args.samples, std::cout);
  } else {
    std::ofstream file(args.out);
    if (!file) throw InputError(args.out + ": cannot write the file");
    writeSamples(*path, args.samples, file);
  }
}

void setupPath(CLI::App& app) {
  auto [command, args] = addCommand(app, "path", "The joint path of a file's path section as CSV samples", &runPath);
  command->add_option("--config", args->config, "File with a path section (YAML, see experiments/path.yaml)")
      ->required();
  command->add_option("--samples", args->samples, "Number of samples of s in [0, 1]")->capture_default_str();
  command->add_option("--out", args->out, "CSV output file (default: stdout)");
}

const CommandRegistrar registrar(41, &setupPath);

}  // namespace
}  // namespace catchopt::cli
