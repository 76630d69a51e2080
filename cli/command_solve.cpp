// catchopt solve --config FILE [--objective time|energy|time-energy]
//   [--solver NAME] [--N N] [--b-init B] [--t-catch T] [--gamma G]
//   [--torque-limits peak|holding] [--discretization midpoint|safe] [--friction coulomb|coulomb_viscous] [--solver-option key=value ...] [--json] [--out DIR]
//   [--trajectory-out FILE.csv] [--sample-rate HZ] [--json-trajectory]
//
// Solves the scenario's path-parameter problem once and reports the verified
// result. With --trajectory-out, a verified optimum is also resampled in time
// (problems/time_trajectory.hpp) and written as CSV (trajectory_output.hpp);
// --json-trajectory puts the same samples into the JSON object under
// "trajectory" (it implies --json). Any of the two adds "trajectory":
// {"status": "sampled" | "none", "message", ...} to the JSON; a result that is
// not optimal writes no CSV and says so there and on stderr.
// Exit status: 0 when the run completed, whatever the solver's status
// (it is in the output); 2 for bad input (one line on stderr), including a
// sample rate that is not a finite number > 0 or that asks for more than
// 10^6 samples.
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/result_output.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/experiments/trajectory_output.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct SolveArguments {
  std::string config;
  std::optional<std::string> objective, solver, torque_limits, discretization, friction;
  std::optional<int> N;
  std::optional<double> b_init, t_catch, gamma;
  std::vector<std::string> solver_options;
  std::vector<std::string> settings;  ///< --set KEY=VALUE
  bool json = false;
  bool oracle = false;
  std::string out;
  std::string trajectory_out;
  std::optional<double> sample_rate;  ///< default TrajectorySamplingOptions::sample_rate
  bool json_trajectory = false;
};

/// "trajectory" of the JSON output, and the CSV file when one was asked for.
nlohmann::json reportTrajectory(const SolveArguments& args, const experiments::ScenarioSolve& solve) {
  nlohmann::json out;
  if (!solve.trajectory) {
    out["status"] = "none";
    out["message"] = solve.trajectory_message;
    out["file"] = nullptr;
    std::cerr << "catchopt solve: " << solve.trajectory_message
              << (args.trajectory_out.empty() ? "" : "; " + args.trajectory_out + " not written") << "\n";
    return out;
  }
  out = experiments::trajectoryJson(*solve.trajectory, args.json_trajectory);
  out["status"] = "sampled";
  out["message"] = solve.trajectory_message;
  out["file"] = args.trajectory_out.empty() ? nlohmann::json() : nlohmann::json(args.trajectory_out);
  if (!args.trajectory_out.empty()) experiments::writeTrajectoryCsv(args.trajectory_out, *solve.trajectory);
  return out;
}

void run(const SolveArguments& args) {
  experiments::Scenario scenario = experiments::scenarioFromConfig(
      experiments::loadConfigWithOverrides(args.config, experiments::parseKeySettings(args.settings)));
  PathParameterSettings& settings = scenario.settings;
  requireFinite(args.b_init, "--b-init");
  requireFinite(args.t_catch, "--t-catch");
  requireFinite(args.gamma, "--gamma");
  if (args.objective) settings.objective = objectiveOption(*args.objective);
  if (args.N) settings.num_points = *args.N;
  if (args.b_init) settings.b_init = *args.b_init;
  if (args.t_catch) settings.t_catch = *args.t_catch;
  if (args.gamma) settings.gamma = *args.gamma;
  if (args.torque_limits) {
    if (*args.torque_limits == "holding") {
      try {
        settings.tau_max = scenario.robot.holdingTorqueLimits(scenario.q_init.size());
      } catch (const InputError& error) {
        throw InputError(std::string("--torque-limits holding: ") + error.what());
      }
      settings.tau_min = -settings.tau_max;
    } else if (*args.torque_limits == "peak") {
      settings.tau_max.resize(0);
      settings.tau_min.resize(0);
    } else {
      throw InputError("--torque-limits: expected peak or holding, got '" + *args.torque_limits + "'");
    }
    scenario.torque_limit_rule = *args.torque_limits;
  }
  if (args.discretization) {
    settings.discretization = parseEnumOrThrow<Discretization>(*args.discretization, "--discretization");
  }
  if (args.friction) settings.friction = parseEnumOrThrow<Friction>(*args.friction, "--friction");
  if (args.solver) scenario.solver = *args.solver;
  if (std::string error; !settings.IsValid(&error)) throw InputError(error);

  experiments::ScenarioRunOptions options;
  options.with_oracle = args.oracle;
  options.solver_options = args.solver_options;
  const bool with_trajectory = !args.trajectory_out.empty() || args.json_trajectory;
  if (args.sample_rate && !with_trajectory) {
    throw InputError("--sample-rate: needs --trajectory-out or --json-trajectory");
  }
  if (with_trajectory) {
    TrajectorySamplingOptions sampling;
    sampling.sample_rate = args.sample_rate.value_or(sampling.sample_rate);
    if (std::string error; !sampling.IsValid(&error)) throw InputError("--sample-rate: " + error);
    options.trajectory = sampling;
  }
  experiments::ScenarioSolve solve = experiments::solveScenario(scenario, options);
  nlohmann::json& summary = solve.summary;
  summary["config"] = args.config;
  if (with_trajectory) summary["trajectory"] = reportTrajectory(args, solve);
  if (args.json || args.json_trajectory) {
    std::cout << summary.dump() << "\n";
  } else {
    experiments::printSummary(std::cout, *solve.problem, solve.result, solve.verification, solve.times);
    if (solve.trajectory && !args.trajectory_out.empty()) {
      std::cout << "trajectory: " << solve.trajectory->numSamples() << " samples at " << solve.trajectory->sample_rate
                << " Hz over " << solve.trajectory->duration() << " s -> " << args.trajectory_out << "\n";
    }
  }
  if (!args.out.empty()) experiments::writeProfiles(args.out, *solve.problem, solve.result, solve.verification, summary);
}

void setup(CLI::App& app) {
  auto [command, args] = addCommand(app, "solve", "solve a scenario's path-parameter problem once", &run);
  command->add_option("--config", args->config, "scenario YAML file (e.g. experiments/reference.yaml)")->required();
  command->add_option("--objective", args->objective, "time, energy or time-energy");
  command->add_option("--solver", args->solver, "backend: " + backendList() + " (`catchopt solvers` lists their options)");
  command->add_option("--N", args->N, "number of grid points, >= 2");
  command->add_option("--b-init", args->b_init, "b_0 = s'(s_begin)^2 [1/s^2], >= 0");
  command->add_option("--t-catch", args->t_catch, "T <= T_catch [s], > 0");
  command->add_option("--gamma", args->gamma, "weight of E in time-energy, >= 0");
  command->add_option("--torque-limits", args->torque_limits, "peak or holding (overrides the scenario)");
  command->add_option("--discretization", args->discretization,
                      "midpoint (torque limits at interval midpoints, the report's) or safe (on the whole "
                      "interval); overrides the scenario");
  command->add_option("--friction", args->friction,
                      "coulomb (the report's) or coulomb_viscous (the URDF's viscous friction too, sequential "
                      "convex steps); overrides the scenario");
  command->add_option("--solver-option", args->solver_options, "backend option key=value (repeatable)");
  addSetOption(command, args->settings);
  addJsonFlag(command, args->json, "print one JSON object instead of the summary");
  command->add_flag("--oracle", args->oracle, "add the reachability oracle's exact verdict (oracle_* fields)");
  command->add_option("--out", args->out, "directory for result.json, midpoints.csv and grid.csv");
  command->add_option("--trajectory-out", args->trajectory_out,
                      "CSV file for the optimum resampled in time: t,s,sdot,sddot,q1..,qd1..,qdd1..,tau1..");
  command->add_option("--sample-rate", args->sample_rate, "samples per second of the trajectory [Hz], > 0")
      ->default_str("1000");
  command->add_flag("--json-trajectory", args->json_trajectory,
                    "print JSON with the trajectory's samples under \"trajectory\" (implies --json)");
}

const CommandRegistrar registrar(20, setup);

}  // namespace
}  // namespace catchopt::cli
