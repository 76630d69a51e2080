// catchopt path --config FILE --kind cubic|quartic|smooth [--samples K] [--out FILE]
// Builds one of the planning paths from the path section of any configuration
// file (experiments/path.yaml, experiments/reference.yaml ...) and writes K samples of s, q, q', q'' as CSV.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/path_section.hpp"
#include "catchopt/experiments/scenario.hpp"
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

// q_catch from the path section, or from the ball section's catch point.
Eigen::VectorXd catchConfiguration(const experiments::ConfigDocument& document, const RobotDescription& robot,
                                   const experiments::PathSection& path) {
  if (path.q_catch) return *path.q_catch;
  const auto ball = document.optionalSection("ball");
  if (!ball) document.section("path").fail("q_catch", "missing required list of numbers (or give a ball section)");
  return experiments::readBallSection(*ball, robot, path.q_init).plan.q_catch;
}

std::unique_ptr<GeometricPath> smoothPath(const Model& model, const Eigen::VectorXd& q_init,
                                          const Eigen::VectorXd& q_catch, const experiments::SmoothSection& smooth) {
  const PathSmoothingProblem problem(model, q_init, q_catch, smooth.settings);
  auto solver = makeSolver(smooth.solver);
  const SolveResult result = solver->solve(problem);
  std::cerr << "path smoothing (" << solver->name() << ", N = " << smooth.settings.num_points
            << "): " << toString(result.status) << ", cost " << result.objective_value << ", " << result.solve_ms
            << " ms" << (result.message.empty() ? "" : " (" + result.message + ")") << "\n";
  if (!result.hasSolution()) throw std::runtime_error("path smoothing returned no solution");
  return std::make_unique<SplinePath>(problem.toPath(result.x));
}

void runPath(const PathArguments& args) {
  if (args.samples < 2) throw InputError("--samples must be >= 2");
  if (args.kind != "cubic" && args.kind != "quartic" && args.kind != "smooth") {
    throw InputError("--kind must be cubic, quartic or smooth, got '" + args.kind + "'");
  }
  const experiments::ConfigDocument document = experiments::loadConfig(args.config);
  document.require({"path"}, "path");
  const RobotDescription robot = experiments::robotFromConfig(document);
  const Model model = robot.loadModel();
  const experiments::YamlReader node = document.section("path");
  const experiments::PathSection section = experiments::readPathSection(node, document.baseDir());
  if (section.q_init.size() != model.nq) {
    node.fail("q_init", "expected " + std::to_string(model.nq) + " values, got " + std::to_string(section.q_init.size()));
  }
  const Eigen::VectorXd q_catch = catchConfiguration(document, robot, section);
  const auto [dq_start, dq_end] = section.tangents(q_catch);
  const CubicPath cubic(section.q_init, q_catch, dq_start, dq_end);

  std::unique_ptr<GeometricPath> path;
  if (args.kind == "cubic") {
    path = std::make_unique<CubicPath>(cubic);
  } else if (args.kind == "quartic") {
    if (!section.quartic) node.fail("quartic", "missing section (needed by path --kind quartic)");
    path = std::make_unique<QuarticPath>(QuarticPath::regenerate(cubic, section.quartic->s_now,
                                                                 section.quartic->q_catch_new,
                                                                 section.quartic->num_samples));
  } else {
    if (!section.smooth) node.fail("smooth", "missing section (needed by path --kind smooth)");
    path = smoothPath(model, section.q_init, q_catch, *section.smooth);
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
  command->add_option("--config", args->config, "Configuration file with a path section (e.g. experiments/path.yaml)")->required();
  command->add_option("--kind", args->kind, "cubic, quartic or smooth")->required();
  command->add_option("--samples", args->samples, "Number of samples of s in [0, 1]")->capture_default_str();
  command->add_option("--out", args->out, "CSV output file (default: stdout)");
}

const CommandRegistrar registrar(41, &setupPath);

}  // namespace
}  // namespace catchopt::cli
