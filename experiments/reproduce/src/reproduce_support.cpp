#include "reproduce_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "catchopt/experiments/sweep_tables.hpp"

namespace catchopt::reproduce {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

experiments::SweepOptions sweepOptions(const Context& context, const fs::path& folder) {
  experiments::SweepOptions options;
  options.jobs = context.options->jobs;
  options.out_dir = folder.string();
  options.cell_timeout_s = 600.0;
  // The full run may take many minutes: the sweeps' own progress lines show it.
  options.progress = context.options->progress ? experiments::ProgressMode::kLines : experiments::ProgressMode::kNone;
  options.progress_interval_s = 15.0;
  return options;
}

SweepRun readBack(const fs::path& folder, double wall_s) {
  SweepRun run;
  run.folder = folder;
  run.wall_s = wall_s;
  experiments::ResultStore store((folder / "results.sqlite").string());
  for (const auto& record : store.all()) {
    SweepCell cell;
    cell.parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    cell.result = nlohmann::json::parse(record.result_json, nullptr, false);
    cell.status = record.status;
    run.cells.push_back(std::move(cell));
  }
  store.exportCsv((folder / "results.csv").string());
  return run;
}
}  // namespace

void Context::progress(const std::string& line) const {
  if (options->progress) *options->progress << "reproduce: " << line << std::endl;
}

fs::path Context::experiment(const std::string& relative) const { return source_dir / "experiments" / relative; }

fs::path Context::freshFolder(const std::string& id) const {
  const fs::path folder = out_dir / id;
  std::error_code error;
  fs::remove_all(folder, error);
  fs::create_directories(folder, error);
  if (error) throw InputError(folder.string() + ": cannot create the folder (" + error.message() + ")");
  return folder;
}

Link Context::link(const std::string& label, const fs::path& file) const {
  return {label, fs::relative(fs::absolute(file), out_dir).generic_string()};
}

Link Context::experimentLink(const fs::path& file) const {
  return link("experiments/" + fs::relative(file, experiment("")).generic_string(), file);
}

std::vector<Link> Context::folderLinks(const fs::path& folder, std::initializer_list<const char*> names) const {
  std::vector<Link> links;
  for (const char* name : names) links.push_back(link(name, folder / name));
  return links;
}

FindingSweep runFindingSweep(const Context& context, const std::string& id, const std::string& spec_relative) {
  FindingSweep sweep;
  sweep.folder = context.freshFolder(id);
  sweep.spec = context.experiment(spec_relative);
  sweep.run = runScenarioSweep(context, sweep.spec, sweep.folder);
  return sweep;
}

const std::vector<std::pair<std::string, experiments::ParameterValue>>& Context::overrides() const {
  static const std::vector<std::pair<std::string, experiments::ParameterValue>> none;
  return options->report_problem ? experiments::reportProblemOverrides() : none;
}

CatchSimulationConfig Context::simulationConfig(const std::string& relative) const {
  return catchSimulationFromConfig(experiments::loadConfigWithOverrides(experiment(relative).string(), overrides()));
}

SweepRun runScenarioSweep(const Context& context, const fs::path& spec_path, const fs::path& folder) {
  const experiments::SweepSpec spec = experiments::loadSweepSpec(spec_path.string());
  // The run's settings first, so that a sweep's own parameters still win.
  const std::string base_text = context.overrides().empty()
                                    ? readTextFile(spec.scenario_path)
                                    : experiments::overrideScenarioText(readTextFile(spec.scenario_path), context.overrides());
  experiments::ScenarioRunOptions run_options;
  run_options.with_oracle = true;
  const auto start = std::chrono::steady_clock::now();
  // The cells are keyed as `catchopt sweep` keys them, so that a finding's
  // database resumes with the command line.
  experiments::runSweep(
      spec, sweepOptions(context, folder),
      [&](const experiments::Cell& cell) {
        return experiments::solveScenario(experiments::cellScenario(base_text, spec, cell.values), run_options)
            .summary.dump();
      },
      experiments::scenarioSweepInputs(base_text, spec, run_options.with_oracle));
  SweepRun run = readBack(folder, secondsSince(start));
  experiments::ResultStore store((folder / "results.sqlite").string());
  experiments::writeSolverComparison(store, (folder / "summary.md").string());
  experiments::writeCellTable(store, (folder / "cells.md").string());
  return run;
}

SweepRun runJobs(const Context& context, const std::string& description, const std::vector<std::string>& names,
                 const fs::path& anchor_file, const fs::path& folder,
                 const std::function<std::string(const std::string& name)>& run_job) {
  // The jobs are the cells of a one-parameter sweep, so they get the
  // runner's worker processes, timeouts and database for free. The anchor
  // (the experiment file the jobs read) stands in as the sweep's scenario.
  std::string text = "description: " + description + "\nsweep:\n  scenario: " + anchor_file.string() +
                     "\n  parameters:\n    job: [";
  for (std::size_t k = 0; k < names.size(); ++k) text += (k ? ", " : "") + names[k];
  text += "]\n";
  const experiments::SweepSpec spec = experiments::parseSweepSpec(text, (folder / "jobs.yaml").string());
  writeText(folder / "jobs.yaml", text);
  const auto start = std::chrono::steady_clock::now();
  experiments::runSweep(spec, sweepOptions(context, folder), [&](const experiments::Cell& cell) {
    const auto* value = cell.find("job");
    return run_job(value && std::holds_alternative<std::string>(*value) ? std::get<std::string>(*value) : "");
  });
  return readBack(folder, secondsSince(start));
}

SweepRun runSpecCells(const Context& context, const fs::path& spec_path, const fs::path& folder,
                      const std::function<std::string(const std::string& text, const experiments::SweepSpec& spec)>& run_cell) {
  const experiments::SweepSpec spec = experiments::loadSweepSpec(spec_path.string());
  const std::string base_text = experiments::overrideScenarioText(readTextFile(spec.scenario_path), context.overrides());
  const auto start = std::chrono::steady_clock::now();
  experiments::runSweep(spec, sweepOptions(context, folder), [&](const experiments::Cell& cell) {
    return run_cell(experiments::overrideScenarioText(base_text, cell.values), spec);
  });
  return readBack(folder, secondsSince(start));
}

Link drawPlot(const Context& context, const fs::path& folder, const std::string& name, const std::string& script,
              const fs::path& data_file) {
  const std::string script_name = name + ".gp";
  const std::string png_name = name + ".png";
  const std::string& label = png_name;
  writeText(folder / script_name, script);
  if (!context.gnuplot) return context.link(label + " (data; plot not drawn: gnuplot not found)", data_file);
  const std::string command = "cd '" + folder.string() + "' && gnuplot '" + script_name + "' >gnuplot.log 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0 || !fs::exists(folder / png_name)) {
    return context.link(label + " (data; plot not drawn: gnuplot failed, see gnuplot.log)", data_file);
  }
  fs::remove(folder / "gnuplot.log");
  return context.link(label, folder / png_name);
}

std::string plotHeader(const std::string& name, int width, int height) {
  return "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
         " noenhanced\nset output '" + name + ".png'\n";
}

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string number(double value) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string datum(double value) { return std::isfinite(value) ? number(value) : std::string{"NaN"}; }

double numberOr(const nlohmann::json& object, const std::string& key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto found = object.find(key);
  return found != object.end() && found->is_number() ? found->get<double>() : fallback;
}

void writeText(const fs::path& file, const std::string& text) { writeFileAtomically(file.string(), text); }

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  if (p == 50.0 && values.size() % 2 == 0) {
    return 0.5 * (values[values.size() / 2 - 1] + values[values.size() / 2]);
  }
  // Nearest rank: the smallest value with at least p % of the values at or below it.
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const auto index = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  return values[index];
}

}  // namespace catchopt::reproduce
