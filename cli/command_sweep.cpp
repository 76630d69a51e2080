// catchopt sweep SPEC.yaml [--jobs K] [--out DIR] [--resume [--prune] [--retry-failed]]
//   [--shard i/n|auto] [--no-oracle] [--cell-timeout S] [--progress auto|bar|lines|none]
//   [--slurm [--array K] [--partition P] [--time HH:MM:SS] [--cpus-per-task C] [--dry-run]]
// catchopt sweep --status DIR
//
// Runs every cell of an experiment file (experiments/*.yaml: a base
// scenario and a grid of parameter values) in isolated worker processes,
// storing each verified result in DIR/results.sqlite as it finishes, then
// writes DIR/results.csv, DIR/summary.md and DIR/cells.md.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/cell_profiles.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/experiments/sweep_tables.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"
#include "command_support.hpp"
#include "sweep_slurm.hpp"


namespace catchopt::cli {
namespace {

struct SweepArguments {
  std::string spec;
  std::string out;
  std::string status_dir;
  int jobs = 0;
  bool resume = false;
  bool prune = false;
  bool retry_failed = false;
  bool slurm = false;
  SlurmOptions slurm_options;
  std::string shard = "1/1";
  bool no_oracle = false;
  double cell_timeout_s = 600.0;
  std::string progress = "auto";
};

// Every value of every parameter is checked once here, in the parent, so a
// typo is one clear line before any worker starts, not a column of failures.
void checkEveryValue(const std::string& base_text, const experiments::SweepSpec& spec) {
  for (const auto& parameter : spec.parameters) {
    std::set<std::string> seen;
    for (const auto& value : parameter.values) {
      experiments::Cell probe;
      probe.values = {{parameter.name, value}};
      if (!seen.insert(probe.key()).second) continue;
      try {
        const experiments::Scenario scenario = experiments::cellScenario(base_text, spec, probe.values);
        makeSolver(scenario.solver);
        if (std::string error; !scenario.settings.IsValid(&error)) throw InputError(error);
      } catch (const InputError& error) {
        throw InputError(spec.source_path + ": sweep parameter " + probe.key() + ": " + error.what());
      }
    }
  }
}

// A sweep's cells are solves: a parameter of the closed loop (loop.*) would
// change nothing they compute, so such a file is refused rather than run as
// solves that ignore it (experiments/sensitivity.yaml is run by `catchopt
// reproduce --only sensitivity`, whose cells are closed loops).
void refuseLoopParameters(const experiments::SweepSpec& spec) {
  for (const auto& parameter : spec.parameters) {
    const std::string key = experiments::scenarioKeyPath(parameter.name);
    if (key == "loop" || key.rfind("loop.", 0) == 0) {
      throw InputError(spec.source_path + ": sweep parameter " + parameter.name +
                       ": sweep runs solves, which no loop key changes (closed-loop sweeps run with `catchopt reproduce`, "
                       "e.g. --only sensitivity)");
    }
  }
}

// One cell in its worker: the summary, and the arrays when the sweep stores them.
std::string runScenarioCell(const std::string& base_text, const experiments::SweepSpec& spec,
                            experiments::ScenarioRunOptions run_options, const experiments::Cell& cell) {
  if (spec.store == experiments::StoreLevel::kTrajectory) {
    TrajectorySamplingOptions sampling;
    sampling.sample_rate = spec.sample_rate;
    run_options.trajectory = sampling;
  }
  const auto solve = experiments::solveScenario(experiments::cellScenario(base_text, spec, cell.values), run_options);
  if (spec.store == experiments::StoreLevel::kSummary) return solve.summary.dump();
  nlohmann::json answer = solve.summary;
  answer["profiles"] = experiments::profilesToJson(experiments::cellProfiles(solve));
  return answer.dump();
}

// --status DIR: the sweep the folder was made from, as its file is now.
void printStatus(const std::string& dir) {
  const std::string database = (std::filesystem::path(dir) / "results.sqlite").string();
  if (!std::filesystem::exists(database)) throw InputError(database + ": no results database there");
  std::string spec_path, spec_text;
  bool with_oracle = true;
  {
    const experiments::ResultStore store(database, experiments::StoreMode::kReadOnly);
    spec_path = store.meta("spec_path").value_or("");
    spec_text = store.meta("spec_text").value_or("");
    with_oracle = store.meta("with_oracle").value_or("1") == "1";
  }
  const bool on_disk = std::filesystem::exists(spec_path);
  const experiments::SweepSpec spec =
      on_disk ? experiments::loadSweepSpec(spec_path) : experiments::parseSweepSpec(spec_text, spec_path);
  const std::string base_text = readTextFile(spec.scenario_path);
  const auto status = experiments::sweepStatus(spec, dir, experiments::scenarioSweepInputs(base_text, spec, with_oracle));
  std::cout << dir << ": sweep " << spec_path << (on_disk ? "" : " (file gone: its stored text)") << ", shard "
            << status.shard << "\n  cells:   " << status.cells << "\n  done:    " << status.done << " ("
            << status.failed << " failed: solver_error)\n  missing: " << status.missing << "\n  stale:   "
            << status.stale << " (inputs no longer in the sweep; --resume --prune deletes them)\n";
}

void runSweepCommand(const SweepArguments& args) {
  if (!args.status_dir.empty()) {
    printStatus(args.status_dir);
    return;
  }
  if (args.spec.empty()) throw InputError("sweep: an experiment file is needed (or --status DIR)");
  if ((args.prune || args.retry_failed) && !args.resume) throw InputError("--prune and --retry-failed need --resume");
  const experiments::SweepSpec spec = experiments::loadSweepSpec(args.spec);
  refuseLoopParameters(spec);
  const std::string base_text = readTextFile(spec.scenario_path);
  checkEveryValue(base_text, spec);
  const std::string out_dir =
      args.out.empty() ? "results/" + std::filesystem::path(args.spec).stem().string() : args.out;
  if (args.slurm) {
    SlurmOptions slurm = args.slurm_options;
    if (args.no_oracle) slurm.extra_sweep_flags += " --no-oracle";
    slurm.extra_sweep_flags += " --cell-timeout " + std::to_string(args.cell_timeout_s);
    submitSlurmSweep(args.spec, out_dir, slurm);
    return;
  }

  experiments::SweepOptions options;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.prune = args.prune;
  options.retry_failed = args.retry_failed;
  options.shard = experiments::parseShard(args.shard == "auto" ? shardFromSlurmEnvironment() : args.shard);
  options.cell_timeout_s = args.cell_timeout_s;
  options.progress = parseEnumOrThrow<experiments::ProgressMode>(args.progress, "--progress");
  options.out_dir = out_dir;

  experiments::ScenarioRunOptions run_options;
  run_options.with_oracle = !args.no_oracle;
  options.meta = {{"with_oracle", run_options.with_oracle ? "1" : "0"}};
  const auto summary = experiments::runSweep(
      spec, options,
      [&](const experiments::Cell& cell) { return runScenarioCell(base_text, spec, run_options, cell); },
      experiments::scenarioSweepInputs(base_text, spec, run_options.with_oracle));

  const experiments::ResultStore store(summary.database, experiments::StoreMode::kReadOnly);
  const std::string csv = (std::filesystem::path(options.out_dir) / "results.csv").string();
  store.exportCsv(csv);
  const std::string table = (std::filesystem::path(options.out_dir) / "summary.md").string();
  experiments::writeSolverComparison(store, table);
  const std::string cells = (std::filesystem::path(options.out_dir) / "cells.md").string();
  experiments::writeCellTable(store, cells);
  std::cout << "sweep " << spec.source_path << ": " << summary.total << " cells in this shard, " << summary.skipped
            << " already stored, " << summary.ran << " run (" << summary.failed << " not optimal, "
            << summary.worker_deaths << " worker deaths) in " << summary.wall_s << " s\n";
  if (summary.stale > 0) {
    std::cout << "  stale:    " << summary.stale << " stored cells whose inputs are no longer in the sweep"
              << (options.prune ? " (deleted: --prune)" : " (kept, not exported; --resume --prune deletes them)") << "\n";
  }
  if (summary.retried > 0) std::cout << "  retried:  " << summary.retried << " killed or timed-out cells\n";
  std::cout << "  database: " << summary.database << "\n  table:    " << csv << "\n  summary:  " << table
            << "\n  cells:    " << cells << "\n";
  if (summary.ran > 0 && summary.wall_s > 0.0) {
    const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
    std::cout << "  throughput: " << static_cast<double>(summary.ran) / summary.wall_s << " cells/s ("
              << static_cast<double>(summary.ran) / summary.wall_s / std::max(1, jobs) << " per worker)\n";
    const double ran = static_cast<double>(summary.ran);
    // What a cell costs beyond its solve: the worker's pipe round trip and
    // scheduling (the rest of jobs x wall) and the database write.
    std::cout << "  per cell: " << 1e3 * summary.worker_s / ran << " ms in the worker, "
              << 1e3 * summary.store_s / ran << " ms database write, "
              << 1e3 * (jobs * summary.wall_s - summary.worker_s) / ran << " ms overhead per worker slot\n";
  }
}

void setupSweep(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "sweep", "Run an experiment file's grid of cells and store every result", &runSweepCommand);
  command->add_option("spec", args->spec, "Experiment file (experiments/NAME.yaml)");
  command->add_option("--status", args->status_dir, "Say how many cells of DIR are done, missing, stale or failed");
  command->add_option("--out", args->out, "Result folder (default: results/NAME)");
  command->add_option("--jobs", args->jobs, "Worker processes (default: one per core)")->check(CLI::NonNegativeNumber);
  command->add_flag("--resume", args->resume, "Continue a stored sweep: run only cells whose inputs are not stored");
  command->add_flag("--prune", args->prune, "With --resume: delete stored cells whose inputs left the sweep");
  command->add_flag("--retry-failed", args->retry_failed, "With --resume: run again cells killed by a signal or timeout");
  command->add_option("--shard", args->shard,
                      "Run the i-th of n disjoint slices, i/n (1-based); auto: SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
  command->add_flag("--slurm", args->slurm, "Submit the sweep as a Slurm job array and a merge job (docs/cluster.md)");
  command->add_option("--array", args->slurm_options.array, "--slurm: array tasks (shards)")->capture_default_str();
  command->add_option("--partition", args->slurm_options.partition, "--slurm: partition (default: the cluster's)");
  command->add_option("--time", args->slurm_options.time, "--slurm: time limit per task")->capture_default_str();
  command->add_option("--cpus-per-task", args->slurm_options.cpus_per_task, "--slurm: CPUs (= --jobs) per task")
      ->capture_default_str();
  command->add_flag("--dry-run", args->slurm_options.dry_run, "--slurm: print the sbatch scripts, submit nothing");
  command->add_flag("--no-oracle", args->no_oracle, "Skip the reachability oracle's verdict per cell");
  command->add_option("--cell-timeout", args->cell_timeout_s, "Seconds before a cell is killed (solver_error)");
  command->add_option("--progress", args->progress, "auto, bar, lines or none");
}

const CommandRegistrar registrar(70, &setupSweep);

}  // namespace
}  // namespace catchopt::cli
