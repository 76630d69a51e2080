#pragma once
// What the findings share: where files go and how they are linked, running a
// sweep into a finding's folder, drawing a gnuplot script, number formatting.
// Private to the reproduce library (its .cpp files only).

#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "catchopt/reproduce/reproduce.hpp"

namespace catchopt::reproduce {

namespace fs = std::filesystem;

/// One run's surroundings, handed to every finding.
struct Context {
  const ReproduceOptions* options = nullptr;
  fs::path out_dir;     ///< absolute
  fs::path source_dir;  ///< absolute; experiments/ is below it
  bool gnuplot = false;  ///< gnuplot found on PATH

  bool quick() const { return options->quick; }
  /// Key settings applied to every experiment file this run reads: the
  /// report's problem with ReproduceOptions::report_problem, else none.
  const std::vector<std::pair<std::string, experiments::ParameterValue>>& overrides() const;
  /// The closed-loop configuration experiments/relative, with overrides().
  CatchSimulationConfig simulationConfig(const std::string& relative) const;
  /// A line on the progress stream (if any), prefixed "reproduce: ".
  void progress(const std::string& line) const;
  /// source_dir/experiments/relative.
  fs::path experiment(const std::string& relative) const;
  /// out_dir/id, emptied and created.
  fs::path freshFolder(const std::string& id) const;
  /// A link to an absolute file, relative to REPORT.md.
  Link link(const std::string& label, const fs::path& file) const;
  /// A link to a file below source_dir/experiments, labelled by its path
  /// from the source folder ("experiments/report/x.yaml").
  Link experimentLink(const fs::path& file) const;
  /// Links to files in folder, each labelled by its name, in the order given.
  std::vector<Link> folderLinks(const fs::path& folder, std::initializer_list<const char*> names) const;
};

/// One stored sweep cell: its parameters and its result (solveScenario's summary).
struct SweepCell {
  nlohmann::json parameters;
  nlohmann::json result;
  std::string status;
};

struct SweepRun {
  std::vector<SweepCell> cells;  ///< in cell order
  fs::path folder;               ///< results.sqlite, results.csv, summary.md, cells.md
  double wall_s = 0.0;
};

/// Runs the sweep file spec_path (experiments/*.yaml) into folder with the
/// reachability oracle on, as `catchopt sweep` would, and reads every cell back.
SweepRun runScenarioSweep(const Context& context, const fs::path& spec_path, const fs::path& folder);

/// A finding's sweep: its folder (out_dir/id, emptied), the spec file and
/// the run, as runScenarioSweep gives it.
struct FindingSweep {
  fs::path folder;
  fs::path spec;
  SweepRun run;
};
/// Runs experiments/spec_relative into a fresh folder out_dir/id.
FindingSweep runFindingSweep(const Context& context, const std::string& id, const std::string& spec_relative);

/// Runs the cells of the sweep file spec_path (its parameters set on its
/// base's text after the run's overrides(), as a sweep would) through
/// run_cell in the sweep runner's worker processes, into folder/results.sqlite,
/// and reads every cell back; for files whose cells are not solves (closed
/// loops). run_cell gets the edited text and the spec, and returns a JSON
/// object text with "status". Cells are keyed by their parameters.
SweepRun runSpecCells(const Context& context, const fs::path& spec_path, const fs::path& folder,
                      const std::function<std::string(const std::string& text, const experiments::SweepSpec& spec)>& run_cell);

/// Runs named jobs in the sweep runner's worker processes (one job per cell,
/// isolated and in parallel); run_job returns a JSON object text with
/// "status". The jobs' results are stored in folder/results.sqlite.
SweepRun runJobs(const Context& context, const std::string& description, const std::vector<std::string>& names,
                 const fs::path& anchor_file, const fs::path& folder,
                 const std::function<std::string(const std::string& name)>& run_job);

/// Writes the gnuplot script folder/NAME.gp beside its data and runs
/// gnuplot there to draw folder/NAME.png. Returns the link to the PNG when it
/// was drawn, else a link to the data with a label saying the plot was not
/// drawn (and why).
Link drawPlot(const Context& context, const fs::path& folder, const std::string& name, const std::string& script,
              const fs::path& data_file);

/// The first lines of a gnuplot script drawing NAME.png of width x height
/// pixels: terminal and output.
std::string plotHeader(const std::string& name, int width, int height);

/// Fixed-point text with `digits` decimals ("n/a" for a non-finite value).
std::string fixed(double value, int digits);
/// Shortest round-trip-ish text with 4 significant digits.
std::string number(double value);
/// A number for a gnuplot data file ("NaN" when not finite, which gnuplot skips).
std::string datum(double value);
/// A JSON number or NaN (null, missing or not a number).
double numberOr(const nlohmann::json& object, const std::string& key, double fallback = std::nan(""));
/// Writes text to a file; throws InputError if it cannot.
void writeText(const fs::path& file, const std::string& text);
/// Median and a percentile (0..100, nearest rank) of values; NaN if empty.
double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);

}  // namespace catchopt::reproduce
