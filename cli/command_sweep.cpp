// catchopt sweep SPEC.yaml [--jobs K] [--out DIR] [--resume] [--shard i/n]
//   [--no-oracle] [--cell-timeout S] [--progress auto|bar|lines|none]
//
// Runs every cell of an experiment file (experiments/*.yaml: a base
// scenario and a grid of parameter values) in isolated worker processes,
// storing each verified result in DIR/results.sqlite as it finishes, then
// writes DIR/results.csv, DIR/summary.md and DIR/cells.md.
#include <filesystem>
#include <iostream>
#include <set>
#include <thread>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/experiments/sweep_tables.hpp"
#include "catchopt/solvers/solver.hpp"
#include "command.hpp"
#include "command_support.hpp"


namespace catchopt::cli {
namespace {

struct SweepArguments {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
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

void runSweepCommand(const SweepArguments& args) {
  const experiments::SweepSpec spec = experiments::loadSweepSpec(args.spec);
  const std::string base_text = readTextFile(spec.scenario_path);
  checkEveryValue(base_text, spec);

  experiments::SweepOptions options;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.shard = experiments::parseShard(args.shard);
  options.cell_timeout_s = args.cell_timeout_s;
  options.progress = parseEnumOrThrow<experiments::ProgressMode>(args.progress, "--progress");
  options.out_dir = args.out.empty() ? "results/" + std::filesystem::path(args.spec).stem().string() : args.out;

  experiments::ScenarioRunOptions run_options;
  run_options.with_oracle = !args.no_oracle;
  const auto summary = experiments::runSweep(spec, options, [&](const experiments::Cell& cell) {
    return experiments::solveScenario(experiments::cellScenario(base_text, spec, cell.values), run_options).summary.dump();
  });

  experiments::ResultStore store(summary.database);
  const std::string csv = (std::filesystem::path(options.out_dir) / "results.csv").string();
  store.exportCsv(csv);
  const std::string table = (std::filesystem::path(options.out_dir) / "summary.md").string();
  experiments::writeSolverComparison(store, table);
  const std::string cells = (std::filesystem::path(options.out_dir) / "cells.md").string();
  experiments::writeCellTable(store, cells);
  std::cout << "sweep " << spec.source_path << ": " << summary.total << " cells in this shard, " << summary.skipped
            << " already stored, " << summary.ran << " run (" << summary.failed << " not optimal, "
            << summary.worker_deaths << " worker deaths) in " << summary.wall_s << " s\n"
            << "  database: " << summary.database << "\n  table:    " << csv << "\n  summary:  " << table << "\n  cells:    " << cells << "\n";
  if (summary.ran > 0 && summary.wall_s > 0.0) {
    const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
    std::cout << "  throughput: " << static_cast<double>(summary.ran) / summary.wall_s / std::max(1, jobs)
              << " cells/s per worker\n";
  }
}

void setupSweep(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "sweep", "Run an experiment file's grid of cells and store every result", &runSweepCommand);
  command->add_option("spec", args->spec, "Experiment file (experiments/NAME.yaml)")->required();
  command->add_option("--out", args->out, "Result folder (default: results/NAME)");
  command->add_option("--jobs", args->jobs, "Worker processes (default: one per core)")->check(CLI::NonNegativeNumber);
  command->add_flag("--resume", args->resume, "Continue a stored sweep: run only its missing cells");
  command->add_option("--shard", args->shard, "Run the i-th of n disjoint slices, i/n (1-based)");
  command->add_flag("--no-oracle", args->no_oracle, "Skip the reachability oracle's verdict per cell");
  command->add_option("--cell-timeout", args->cell_timeout_s, "Seconds before a cell is killed (solver_error)");
  command->add_option("--progress", args->progress, "auto, bar, lines or none");
}

const CommandRegistrar registrar(70, &setupSweep);

}  // namespace
}  // namespace catchopt::cli
