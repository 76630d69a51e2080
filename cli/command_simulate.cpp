// catchopt simulate --config FILE [--out DIR] [--json] [--N N] [--ts TS] [--solver NAME]
//   [--objective time|energy|time-energy] [--b-init B]
// Runs the online shrinking-horizon closed loop against the simulated plant
// (control/catch_simulation.hpp), writes the time series to DIR/closed_loop.csv
// and the summary to DIR/summary.json, and prints the summary.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct SimulateArguments {
  std::string config;
  std::string out;
  bool json = false;
  std::optional<int> num_points;
  std::optional<double> sample_time;
  std::string solver;
  std::string objective;
  std::optional<double> first_b_init;
  std::vector<std::string> settings;  ///< --set KEY=VALUE
};

void runSimulate(const SimulateArguments& args) {
  const experiments::ConfigDocument document =
      experiments::loadConfigWithOverrides(args.config, experiments::parseKeySettings(args.settings));
  CatchSimulationConfig config = catchSimulationFromConfig(document);
  // Every given flag overrides the file and is checked by IsValid below
  // (--ts 0 or --N 0 are refused, not taken for "not given").
  if (args.num_points) config.loop.num_points = *args.num_points;
  if (args.sample_time) config.loop.sample_time = *args.sample_time;
  if (!args.solver.empty()) {
    config.solver = args.solver;
    config.solver_options = experiments::solverOptionsFromConfig(document, args.solver);
  }
  if (!args.objective.empty()) config.loop.objective = objectiveOption(args.objective);
  if (args.first_b_init) config.loop.first_b_init = *args.first_b_init;
  std::string error;
  if (!config.loop.IsValid(&error)) throw InputError("simulate: " + error);

  const ClosedLoopResult result = simulateCatch(config);
  if (!args.out.empty()) {
    makeOutputFolder(args.out);
    CheckedOutputFile csv(args.out + "/closed_loop.csv");
    writeClosedLoopCsv(result, csv.stream());
    csv.commit();
    CheckedOutputFile summary(args.out + "/summary.json");
    summary.stream() << closedLoopSummaryJson(result.summary) << "\n";
    summary.commit();
  }
  if (args.json) {
    std::cout << closedLoopSummaryJson(result.summary, -1) << "\n";
  } else {
    std::cout << closedLoopSummaryJson(result.summary) << "\n";
  }
}

void setupSimulate(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "simulate", "Online shrinking-horizon closed loop against a simulated arm", &runSimulate);
  command->add_option("--config", args->config, "Configuration with path, problem, ball and loop sections (e.g. experiments/closed_loop.yaml)")
      ->required();
  command->add_option("--out", args->out, "Directory for closed_loop.csv and summary.json");
  addSetOption(command, args->settings);
  addJsonFlag(command, args->json, "Print the summary as one JSON line");
  command->add_option("--N", args->num_points, "Points of the shrinking grid (overrides the file)");
  command->add_option("--ts", args->sample_time, "Controller sample time [s] (overrides the file)");
  command->add_option("--solver", args->solver, "Backend: " + backendList() + " (overrides the file)");
  command->add_option("--objective", args->objective, "time, energy or time-energy (overrides the file)");
  command->add_option("--b-init", args->first_b_init, "b_init of the first solve [1/s^2] (overrides the file)");
}

const CommandRegistrar registrar(60, &setupSimulate);

}  // namespace
}  // namespace catchopt::cli
