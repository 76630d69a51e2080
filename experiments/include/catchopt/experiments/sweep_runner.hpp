#pragma once
// runSweep: runs the cells of a sweep in isolated worker processes and
// stores each result as it arrives.
//
// Workers are forked child processes, each running cells one at a time: a
// backend that aborts, crashes or hangs takes down only its worker. The cell
// is then recorded as solver_error with the reason ("worker died: signal 6",
// "timeout after 600 s") and a new worker takes its place. The parent is a
// single-threaded event loop (poll on the workers' pipes), so forking a
// replacement is safe at any time.

#include <array>
#include <functional>
#include <string>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

enum class ProgressMode {
  kAuto,   ///< a bar on a terminal, plain lines otherwise
  kBar,    ///< a one-line bar redrawn in place
  kLines,  ///< a plain line every progress_interval_s
  kNone,
};
/// Names on the command line (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<ProgressMode>, 4> enumNames(ProgressMode) {
  return {{{ProgressMode::kAuto, "auto"}, {ProgressMode::kBar, "bar"},
           {ProgressMode::kLines, "lines"}, {ProgressMode::kNone, "none"}}};
}

struct SweepOptions {
  /// Worker processes; 0 means one per core.
  int jobs = 0;
  /// Folder of the results; the database is out_dir/results.sqlite.
  std::string out_dir;
  /// Continue a sweep whose database exists: run only the missing cells.
  /// Without it an existing, non-empty database is refused.
  bool resume = false;
  /// Which slice of the cells this run does (1/1: all).
  Shard shard;
  /// A cell running longer than this is killed and recorded as solver_error.
  double cell_timeout_s = 600.0;
  ProgressMode progress = ProgressMode::kAuto;
  /// Seconds between plain progress lines.
  double progress_interval_s = 10.0;

  bool IsValid(std::string* error) const;
};

/// Runs one cell, inside a worker process. Returns the result as a JSON
/// object text with at least "status"; may throw (recorded as solver_error).
using CellRunner = std::function<std::string(const Cell& cell)>;

struct SweepSummary {
  long long total = 0;    ///< cells in this shard
  long long skipped = 0;  ///< already stored (resume)
  long long ran = 0;      ///< run now
  long long failed = 0;   ///< run now with a status other than optimal
  long long worker_deaths = 0;
  double wall_s = 0.0;
  std::string database;  ///< path of results.sqlite
};

/// Runs every cell of spec's shard that the database lacks. Throws
/// InputError for invalid options, an existing database without resume, or
/// a database made from another spec.
SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const CellRunner& run_cell);

}  // namespace catchopt::experiments
