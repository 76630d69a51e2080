// catchopt catch-study --config FILE [--throws N] [--seed S] [--mismatch M] [--out DIR] [--json]
//   [--N N] [--ts TS] [--solver NAME] [--objective time|energy|time-energy] [--set KEY=VALUE]
// Seeded throws through the whole online chain of a closed-loop file
// (experiments/catch_study.hpp): each throw classified, every catchable one
// run; writes DIR/throws.csv (a row per throw) and DIR/summary.json (the
// catch rate with its Wilson interval, miss causes, fallbacks, CPU per step).
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/catch_study.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "command.hpp"
#include "command_support.hpp"
#include "loop_flags.hpp"

namespace catchopt::cli {
namespace {

struct CatchStudyArguments {
  LoopFlags loop;
  std::string out;
  bool json = false;
  int throws = 100;
  long long seed = 1;
  double mismatch = 0.10;
};

void runCatchStudyCommand(const CatchStudyArguments& args) {
  const CatchSimulationConfig base = loopConfigFromFlags(args.loop);
  std::string error;
  if (!base.loop.IsValid(&error)) throw InputError("catch-study: " + error);
  if (args.seed < 0) throw InputError("catch-study: --seed must be >= 0");
  experiments::CatchStudySettings settings;
  settings.throws = args.throws;
  settings.seed = static_cast<std::uint64_t>(args.seed);
  settings.mismatch = args.mismatch;
  if (!settings.IsValid(&error)) throw InputError(error);
  if (!args.out.empty()) makeOutputFolder(args.out);
  const auto progress = [&](const experiments::CatchStudyRecord& r) {
    if (!args.json)
      std::cerr << "throw " << r.index << ": " << toString(r.catchability.stage)
                << (r.ran ? (r.summary.caught ? ", caught" : ", missed (" + r.miss_cause + ")") : "") << "\n";
  };
  const experiments::CatchStudyResult result = experiments::runCatchStudy(base, settings, progress);
  const std::string summary = experiments::catchStudySummaryJson(result, settings, base);
  if (!args.out.empty()) {
    CheckedOutputFile csv(args.out + "/throws.csv");
    experiments::writeCatchStudyCsv(result, csv.stream());
    csv.commit();
    CheckedOutputFile json(args.out + "/summary.json");
    json.stream() << summary << "\n";
    json.commit();
  }
  std::cout << (args.json ? experiments::catchStudySummaryJson(result, settings, base, -1) : summary) << "\n";
}

void setupCatchStudy(CLI::App& app) {
  auto [command, args] = addCommand(app, "catch-study", "Seeded throws through the closed loop: catch rate, misses, CPU per step",
                                    &runCatchStudyCommand);
  command->add_option("--config", args->loop.config, "Closed-loop configuration (e.g. experiments/closed_loop_moving.yaml)")
      ->required();
  command->add_option("--throws", args->throws, "Throws drawn")->capture_default_str();
  command->add_option("--seed", args->seed, "Seed of the throw generator")->capture_default_str();
  command->add_option("--mismatch", args->mismatch, "Half-width of the plant's seeded scale factors")
      ->capture_default_str();
  command->add_option("--out", args->out, "Directory for throws.csv and summary.json");
  addSetOption(command, args->loop.settings);
  addJsonFlag(command, args->json, "Print the summary as one JSON line (no progress lines)");
  command->add_option("--N", args->loop.num_points, "Points of the shrinking grid (overrides the file)");
  command->add_option("--ts", args->loop.sample_time, "Controller sample time [s] (overrides the file)");
  command->add_option("--solver", args->loop.solver, "Backend: " + backendList() + " (overrides the file)");
  command->add_option("--objective", args->loop.objective, "time, energy or time-energy (overrides the file)");
}

const CommandRegistrar registrar(61, &setupCatchStudy);

}  // namespace
}  // namespace catchopt::cli
