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
#include "loop_flags.hpp"

namespace catchopt::cli {
namespace {

struct SimulateArguments {
  LoopFlags loop;
  std::string out;
  bool json = false;
  std::optional<double> first_b_init;
};

void runSimulate(const SimulateArguments& args) {
  CatchSimulationConfig config = loopConfigFromFlags(args.loop);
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
  command->add_option("--config", args->loop.config, "Configuration with path, problem, ball and loop sections (e.g. experiments/closed_loop.yaml)")
      ->required();
  command->add_option("--out", args->out, "Directory for closed_loop.csv and summary.json");
  addSetOption(command, args->loop.settings);
  addJsonFlag(command, args->json, "Print the summary as one JSON line");
  command->add_option("--N", args->loop.num_points, "Points of the shrinking grid (overrides the file)");
  command->add_option("--ts", args->loop.sample_time, "Controller sample time [s] (overrides the file)");
  command->add_option("--solver", args->loop.solver, "Backend: " + backendList() + " (overrides the file)");
  command->add_option("--objective", args->loop.objective, "time, energy or time-energy (overrides the file)");
  command->add_option("--b-init", args->first_b_init, "b_init of the first solve [1/s^2] (overrides the file)");
}

const CommandRegistrar registrar(60, &setupSimulate);

}  // namespace
}  // namespace catchopt::cli
