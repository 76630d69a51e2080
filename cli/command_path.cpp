// catchopt path --config FILE [--samples K] [--out FILE]
// Builds the path of a file's `path:` section (any kind, path_config.hpp;
// experiments/path.yaml, a scenario file, experiments/examples/) and writes
// K samples of s, q, q', q'' as CSV.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/document_path.hpp"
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

void runPath(const PathArguments& args) {
  if (args.samples < 2) throw InputError("--samples must be >= 2");
  if (args.samples > caps::kMaxPathSamples) {
    throw InputError("--samples must be <= " + std::to_string(caps::kMaxPathSamples) + " (the cap on path samples)");
  }
  const std::unique_ptr<GeometricPath> path = experiments::documentPath(experiments::loadConfig(args.config));
  if (args.out.empty()) {
    writeSamples(*path, args.samples, std::cout);
  } else {
    CheckedOutputFile file(args.out);
    writeSamples(*path, args.samples, file.stream());
    file.commit();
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
