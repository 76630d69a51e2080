// catchopt path --config FILE --kind cubic|quartic|smooth [--samples K] [--out FILE]
// Builds one of the planning paths from a path config (experiments/path.yaml)
// and writes K samples of s, q, q', q'' as CSV.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "catchopt/problems/path_smoothing.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct PathArguments {
  std::string config;
  std::string kind;
  int samples = 101;
  std::string out;
};

Eigen::VectorXd joints(const experiments::YamlReader& node, const std::string& key, int nq) {
  const std::vector<double> values = node.getDoubles(key);
  if (static_cast<int>(values.size()) != nq) {
    node.fail(key, "expected " + std::to_string(nq) + " values, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), nq);
}

CubicPath cubicFrom(const experiments::YamlReader& config, const Eigen::VectorXd& q_init,
                    const Eigen::VectorXd& q_catch) {
  const auto cubic = config.child("cubic");
  cubic.rejectUnknownKeys({"dq_start", "dq_end"});
  const int nq = static_cast<int>(q_init.size());
  return CubicPath(q_init, q_catch, joints(cubic, "dq_start", nq), joints(cubic, "dq_end", nq));
}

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
  const auto config = experiments::YamlReader::fromFile(args.config);
  config.rejectUnknownKeys({"robot", "q_init", "q_catch", "cubic", "quartic", "smooth"});
  const std::string robot = config.optionalString("robot").value_or("");
  const Model model = loadUrdf(robot.empty() ? defaultRobotPath() : robot);
  const Eigen::VectorXd q_init = joints(config, "q_init", model.nq);
  const Eigen::VectorXd q_catch = joints(config, "q_catch", model.nq);

  std::unique_ptr<GeometricPath> path;
  if (args.kind == "cubic") {
    path = std::make_unique<CubicPath>(cubicFrom(config, q_init, q_catch));
  } else if (args.kind == "quartic") {
    const CubicPath old_path = cubicFrom(config, q_init, q_catch);
    const auto quartic = config.child("quartic");
    quartic.rejectUnknownKeys({"s_now", "q_catch_new", "num_samples"});
    path = std::make_unique<QuarticPath>(QuarticPath::regenerate(old_path, quartic.getDouble("s_now"),
                                                                 joints(quartic, "q_catch_new", model.nq),
                                                                 quartic.optionalInt("num_samples").value_or(50)));
  } else if (args.kind == "smooth") {
    const auto smooth = config.child("smooth");
    smooth.rejectUnknownKeys({"num_points", "weight_gravity", "weight_velocity", "weight_acceleration", "solver"});
    PathSmoothingSettings settings;
    settings.num_points = smooth.optionalInt("num_points").value_or(settings.num_points);
    settings.weight_gravity = smooth.optionalDouble("weight_gravity").value_or(settings.weight_gravity);
    settings.weight_velocity = smooth.optionalDouble("weight_velocity").value_or(settings.weight_velocity);
    settings.weight_acceleration = smooth.optionalDouble("weight_acceleration").value_or(settings.weight_acceleration);
    std::string error;
    if (!settings.IsValid(&error)) throw InputError(args.config + ": smooth: " + error);
    const PathSmoothingProblem problem(model, q_init, q_catch, settings);
    auto solver = makeSolver(smooth.optionalString("solver").value_or("ceres"));
    const SolveResult result = solver->solve(problem);
    std::cerr << "path smoothing (" << solver->name() << ", N = " << settings.num_points
              << "): " << toString(result.status) << ", cost " << result.objective_value << ", "
              << result.solve_ms << " ms" << (result.message.empty() ? "" : " (" + result.message + ")") << "\n";
    if (!result.hasSolution()) throw std::runtime_error("path smoothing returned no solution");
    path = std::make_unique<SplinePath>(problem.toPath(result.x));
  } else {
    throw InputError("--kind must be cubic, quartic or smooth, got '" + args.kind + "'");
  }

  if (args.out.empty()) {
    writeSamples(*path, args.samples, std::cout);
  } else {
    std::ofstream file(args.out);
    if (!file) throw InputError(args.out + ": cannot write the file");
    writeSamples(*path, args.samples, file);
  }
}

void setupPath(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "path", "Cubic, quartic (regenerated) or smoothed joint path as CSV samples", &runPath);
  command->add_option("--config", args->config, "Path config (YAML, see experiments/path.yaml)")->required();
  command->add_option("--kind", args->kind, "cubic, quartic or smooth")->required();
  command->add_option("--samples", args->samples, "Number of samples of s in [0, 1]")->capture_default_str();
  command->add_option("--out", args->out, "CSV output file (default: stdout)");
}

const CommandRegistrar registrar(41, &setupPath);

}  // namespace
}  // namespace catchopt::cli
