// catchopt feasibility --config FILE [--N n] [--b-init b] [--json]: the exact
// verdict of the reachability analysis (docs/reachability.md) for a
// scenario's grid and b_init -- feasible or not, the interval of feasible
// b_init, and where infeasible the first empty stage and the limiting joint
// -- with the least time T_min against the scenario's T_catch. With viscous
// friction in the problem the verdict comes from re-linearized analyses
// (computeRelinearizedTimeOptimalProfile): "feasible" is proven, an
// infeasible verdict and the interval's ends are conservative.
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "command_support.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"

namespace catchopt::cli {
namespace {

struct FeasibilityArguments {
  std::string config;
  std::optional<int> N;
  std::optional<double> b_init;
  std::vector<std::string> settings;  ///< --set KEY=VALUE
  bool json = false;
};

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// JSON has no infinity: an unbounded end is null.
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

/// The scenario's reachability: section sets the analysis tolerances; the
/// backend validates them (setOption) and reports them back as text.
ReachabilityOptions analysisOptions(const experiments::Scenario& scenario) {
  const std::unique_ptr<Solver> backend = makeSolver("reachability");
  experiments::applySolverOptions(scenario, *backend);
  const std::map<std::string, std::string> backend_options = backend->options();
  ReachabilityOptions options;
  options.interval_tolerance = std::stod(backend_options.at("interval_tolerance"));
  options.zero_coefficient_tolerance = std::stod(backend_options.at("zero_coefficient_tolerance"));
  return options;
}

/// Feasible: the limits admit b_init and, with T_catch, the least time
/// meets it. A T_min above T_catch without the optimality certificate
/// leaves the verdict open (null).
nlohmann::json verdict(const PathParameterData& problem_data, const TimeOptimalProfile& profile) {
  const ReachabilityReport& report = profile.report;
  nlohmann::json feasible = report.feasible;
  if (report.feasible && problem_data.t_catch.has_value()) {
    if (!std::isfinite(profile.duration)) {
      feasible = false;
    } else if (profile.exceeds_t_catch) {
      feasible = profile.optimality_certified ? nlohmann::json(false) : nlohmann::json();
    }
  }
  return feasible;
}

nlohmann::json feasibilityJson(const Model& model, const PathParameterData& problem_data,
                               const TimeOptimalProfile& profile) {
  const ReachabilityReport& report = profile.report;
  const bool has_interval = !report.b_init_interval.empty();
  const int joint = report.limiting_joint;
  return {
      {"feasible", verdict(problem_data, profile)},
      {"b_init", problem_data.b_init},
      {"b_init_interval", has_interval ? nlohmann::json::array({report.b_init_interval.lower,
                                                                finiteOrNull(report.b_init_interval.upper)})
                                       : nlohmann::json()},
      {"first_empty_stage", report.first_empty_stage >= 0 ? nlohmann::json(report.first_empty_stage) : nlohmann::json()},
      {"limiting_joint", joint >= 0 && joint < static_cast<int>(model.joint_names.size())
                             ? nlohmann::json(model.joint_names[static_cast<std::size_t>(joint)])
                             : nlohmann::json()},
      {"limiting_joint_index", joint >= 0 ? nlohmann::json(joint) : nlohmann::json()},
      {"t_min", report.feasible ? finiteOrNull(profile.duration) : nlohmann::json()},
      {"t_min_certified", report.feasible ? nlohmann::json(profile.optimality_certified) : nlohmann::json()},
      {"t_catch", problem_data.t_catch ? nlohmann::json(*problem_data.t_catch) : nlohmann::json()},
      {"N", problem_data.num_points},
      {"s_begin", problem_data.s_begin},
      {"friction", toString(problem_data.friction)},
      {"viscous_linearizations", profile.viscous_linearizations},
      {"message", report.feasible ? profile.message : report.message}};
}

void printFeasibility(const nlohmann::json& out, const ReachabilityReport& report) {
  const nlohmann::json& feasible = out["feasible"];
  const bool has_interval = !report.b_init_interval.empty();
  std::cout << "feasible:          " << (feasible.is_null() ? "open" : (feasible.get<bool>() ? "yes" : "no")) << "\n"
            << "b_init:            " << out["b_init"].get<double>() << " [1/s^2] (N = " << out["N"].get<int>()
            << ", s_begin = " << out["s_begin"].get<double>() << ")\n"
            << "b_init interval:   "
            << (has_interval ? "[" + std::to_string(report.b_init_interval.lower) + ", " +
                                   (std::isfinite(report.b_init_interval.upper)
                                        ? std::to_string(report.b_init_interval.upper)
                                        : std::string("inf")) +
                                   "]"
                             : std::string("empty")) << "\n";
  if (report.first_empty_stage >= 0) {
    std::cout << "first empty stage: " << report.first_empty_stage << "\n"
              << "limiting joint:    " << (out["limiting_joint"].is_null() ? "none" : out["limiting_joint"].get<std::string>())
              << "\n";
  }
  std::cout << out["message"].get<std::string>() << "\n"
            << "time: coefficients " << out["timing_ms"]["coefficients"].get<double>() << " ms, analysis "
            << out["timing_ms"]["analysis"].get<double>() << " ms\n";
}

void run(const FeasibilityArguments& args) {
  experiments::Scenario scenario = experiments::scenarioFromConfig(
      experiments::loadConfigWithOverrides(args.config, experiments::parseKeySettings(args.settings)));
  PathParameterSettings& settings = scenario.settings;
  if (args.N) settings.num_points = *args.N;
  requireFinite(args.b_init, "--b-init");
  if (args.b_init) settings.b_init = *args.b_init;
  if (std::string error; !settings.IsValid(&error)) throw InputError(error);
  const ReachabilityOptions options = analysisOptions(scenario);

  const Model model = scenario.robot.loadModel();
  Data data(model);
  const auto path = experiments::makeScenarioPath(scenario);
  auto start = std::chrono::steady_clock::now();
  const PathParameterData problem_data = buildPathParameterData(model, data, *path, settings);
  const double coefficients_ms = msSince(start);
  start = std::chrono::steady_clock::now();
  const TimeOptimalProfile profile = computeRelinearizedTimeOptimalProfile(problem_data, options);
  const double analysis_ms = msSince(start);

  nlohmann::json out = feasibilityJson(model, problem_data, profile);
  out["timing_ms"] = {{"coefficients", coefficients_ms}, {"analysis", analysis_ms}};
  out["config"] = args.config;
  if (args.json) {
    std::cout << out.dump() << "\n";
  } else {
    printFeasibility(out, profile.report);
  }
}

void setup(CLI::App& app) {
  auto [command, args] = addCommand(
      app, "feasibility", "exact feasibility of a scenario's grid and b_init by reachability analysis", &run);
  command->add_option("--config", args->config, "scenario YAML file (e.g. experiments/reference.yaml)")->required();
  addSetOption(command, args->settings);
  command->add_option("--N", args->N, "number of grid points, >= 2 (overrides the scenario)");
  command->add_option("--b-init", args->b_init, "b_0 = s'(s_begin)^2 [1/s^2], >= 0 (overrides the scenario)");
  addJsonFlag(command, args->json, "print one JSON object");
}

const CommandRegistrar registrar(21, setup);

}  // namespace
}  // namespace catchopt::cli
