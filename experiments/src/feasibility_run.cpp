#include "catchopt/experiments/feasibility_run.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::experiments {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// JSON has no infinity: an unbounded end is null.
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

/// The scenario's reachability: section sets the analysis tolerances; the
/// backend validates them (setOption) and reports them back as text.
ReachabilityOptions analysisOptions(const Scenario& scenario) {
  const std::unique_ptr<Solver> backend = makeSolver("reachability");
  applySolverOptions(scenario, *backend);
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

}  // namespace

nlohmann::json scenarioFeasibility(const Scenario& scenario) {
  if (std::string error; !scenario.settings.IsValid(&error)) throw InputError(error);
  const ReachabilityOptions options = analysisOptions(scenario);
  const Model model = scenario.robot.loadModel();
  Data data(model);
  const auto path = makeScenarioPath(scenario, model);
  auto start = std::chrono::steady_clock::now();
  const PathParameterData problem_data = buildPathParameterData(model, data, *path, scenario.settings);
  const double coefficients_ms = msSince(start);
  start = std::chrono::steady_clock::now();
  const TimeOptimalProfile profile = computeRelinearizedTimeOptimalProfile(problem_data, options);
  const double analysis_ms = msSince(start);
  nlohmann::json out = feasibilityJson(model, problem_data, profile);
  out["timing_ms"] = {{"coefficients", coefficients_ms}, {"analysis", analysis_ms}};
  return out;
}

}  // namespace catchopt::experiments
