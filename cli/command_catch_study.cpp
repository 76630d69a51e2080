// catchopt catch-study --config FILE [--throws N] [--seed S] [--mismatch M] [--out DIR] [--json]
//   [--N N] [--ts TS] [--solver NAME] [--objective time|energy|time-energy] [--set KEY=VALUE]
// Seeded throws through the whole online chain of a closed-loop file
// (experiments/catch_study.hpp): each throw classified, every catchable one
// run; writes DIR/throws.csv (a row per throw) and DIR/summary.json (the
// catch rate with its Wilson interval, miss causes, fallbacks, CPU per step).
//
// catchopt catch-study --study FILE --out DIR [--jobs J] [--resume] [--json]
// The variants of a study file compared on the same throws
// (experiments/catch_study_variants.hpp, e.g. experiments/catch_success.yaml):
// each (variant, throw) stored in DIR/results.sqlite as it finishes, then
// DIR/variants.md, variants.csv, records.csv and summary.json.
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/catch_study.hpp"
#include "catchopt/experiments/catch_study_variants.hpp"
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
  std::string study;
  int jobs = 0;
  bool resume = false;
  bool given_single = false;  ///< a flag of the one-configuration study was given
};

void runStudyFile(const CatchStudyArguments& args) {
  if (args.out.empty()) throw InputError("catch-study: --study needs --out DIR (its database and tables)");
  if (args.jobs < 0) throw InputError("catch-study: --jobs must be >= 0 (0: one per core)");
  const experiments::CatchComparisonSpec spec = experiments::loadCatchComparisonSpec(args.study);
  experiments::CatchComparisonOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.progress = args.json ? experiments::ProgressMode::kNone : experiments::ProgressMode::kAuto;
  const experiments::CatchComparisonRun run = experiments::runCatchComparison(spec, options);
  experiments::writeCatchComparison(spec, run, args.out);
  if (args.json) {
    std::cout << experiments::catchComparisonJson(spec, run.comparison, -1) << "\n";
  } else {
    std::cout << experiments::catchComparisonMarkdown(spec, run.comparison) << "\n"
              << run.sweep.ran << " cells run, " << run.sweep.skipped << " found stored; " << args.out
              << "/variants.md, variants.csv, records.csv, summary.json, results.sqlite\n";
  }
}

void runCatchStudyCommand(const CatchStudyArguments& args) {
  if (!args.study.empty()) {
    const LoopFlags& l = args.loop;
    const bool loop_flags = !l.settings.empty() || l.num_points || l.sample_time || !l.solver.empty() || !l.objective.empty();
    if (!l.config.empty() || args.given_single || loop_flags)
      throw InputError("catch-study: --study takes its closed loop, throws and variants from the file: drop --config, "
                       "--throws, --seed, --mismatch, --set and the loop flags");
    return runStudyFile(args);
  }
  if (args.loop.config.empty()) throw InputError("catch-study: give --config FILE or --study FILE");
  if (args.jobs != 0 || args.resume) throw InputError("catch-study: --jobs and --resume are for --study");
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
  auto [command, args] = addCommand(app, "catch-study",
                                    "Seeded throws through the closed loop: catch rate, misses, CPU per step; or the "
                                    "variants of a study file compared on the same throws",
                                    &runCatchStudyCommand);
  command->add_option("--config", args->loop.config, "Closed-loop configuration (e.g. experiments/closed_loop_moving.yaml)");
  command->add_option("--study", args->study,
                      "Study file comparing variants on the same throws (e.g. experiments/catch_success.yaml)");
  const auto single = [args = args](auto* option) {
    option->each([args](const std::string&) { args->given_single = true; });
    return option;
  };
  single(command->add_option("--throws", args->throws, "Throws drawn"))->capture_default_str();
  single(command->add_option("--seed", args->seed, "Seed of the throw generator"))->capture_default_str();
  single(command->add_option("--mismatch", args->mismatch, "Half-width of the plant's seeded scale factors"))
      ->capture_default_str();
  command->add_option("--out", args->out,
                      "Directory for throws.csv and summary.json (with --study: results.sqlite and the tables)");
  command->add_option("--jobs", args->jobs, "With --study: worker processes (0: one per core)")->capture_default_str();
  command->add_flag("--resume", args->resume, "With --study: run only the (variant, throw) cells not stored in --out");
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
