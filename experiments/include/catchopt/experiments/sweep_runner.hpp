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
#include <vector>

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
  /// Continue a sweep whose database exists: run only the cells whose key
  /// (SHA-256 of their resolved inputs) is not stored. Without it an
  /// existing, non-empty database is refused.
  bool resume = false;
  /// Delete the stored cells whose inputs are no longer in the sweep
  /// (without it they are kept, marked stale and reported).
  bool prune = false;
  /// Run again the cells whose worker was killed or timed out.
  bool retry_failed = false;
  /// Which slice of the cells this run does (1/1: all).
  Shard shard;
  /// A cell running longer than this is killed and recorded as solver_error.
  double cell_timeout_s = 600.0;
  ProgressMode progress = ProgressMode::kAuto;
  /// Extra meta rows stored with the run (e.g. with_oracle), key -> value.
  std::vector<std::pair<std::string, std::string>> meta;
  /// Seconds between plain progress lines.
  double progress_interval_s = 10.0;
  /// The cell statuses that are a result: the progress line's "failures"
  /// and SweepSummary::failed count the others. Default: a solve's
  /// optimum; a catch study's cells are each a result (caught, missed,
  /// not_catchable), so only a cell whose worker failed counts there.
  std::vector<std::string> result_statuses = {"optimal"};

  bool IsValid(std::string* error) const;
};

/// Runs one cell, inside a worker process. Returns the result as a JSON
/// object text with at least "status"; may throw (recorded as solver_error).
using CellRunner = std::function<std::string(const Cell& cell)>;

/// The canonical inputs of a cell (cell_identity.hpp); its key is their
/// SHA-256. Runs in the parent, once per cell.
using CellInputs = std::function<std::string(const Cell& cell)>;

/// A scenario sweep's cell inputs, the same for `catchopt sweep` and
/// `catchopt reproduce`: the cell's resolved scenario (scenarioCellInputs)
/// and the run options that change what it stores (with or without the
/// oracle's verdict, its profiles). The store level enters only when it is
/// not the default, so sweeps that store figures only keep their keys.
/// base_text and spec must outlive the returned function.
CellInputs scenarioSweepInputs(const std::string& base_text, const SweepSpec& spec, bool with_oracle);

struct SweepSummary {
  long long total = 0;    ///< cells in this shard
  long long skipped = 0;  ///< already stored (resume)
  long long stale = 0;    ///< stored cells whose inputs left the sweep (kept unless pruned)
  long long pruned = 0;
  long long retried = 0;  ///< killed or timed-out cells run again
  long long ran = 0;      ///< run now
  long long failed = 0;   ///< run now with a status not in SweepOptions::result_statuses
  long long worker_deaths = 0;
  double wall_s = 0.0;
  /// Sum over the cells run now of their time in the worker (solve, verifier,
  /// oracle) and of the parent's database write (one transaction each).
  double worker_s = 0.0;
  double store_s = 0.0;
  std::string database;  ///< path of results.sqlite
};

/// Runs every cell of spec's shard whose key the database lacks, holding
/// the folder's lock (folder_lock.hpp) throughout. Throws InputError for
/// invalid options, an existing database without resume, or a folder in use.
/// cell_inputs defaults to parameterCellInputs (cells that are only their
/// parameters); scenario sweeps pass scenarioCellInputs.
SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const CellRunner& run_cell,
                      const CellInputs& cell_inputs = {});

/// What a result folder holds against its sweep as it is now.
struct SweepStatus {
  long long cells = 0;    ///< in the sweep (this shard of it)
  long long done = 0;     ///< stored with the current inputs
  long long missing = 0;  ///< not stored
  long long stale = 0;    ///< stored, inputs no longer in the sweep
  long long failed = 0;   ///< done but solver_error (killed, timed out, threw)
  std::string shard;      ///< "i/n" of the stored run
};
/// Reads dir/results.sqlite read-only; spec is the sweep as it is now.
SweepStatus sweepStatus(const SweepSpec& spec, const std::string& dir, const CellInputs& cell_inputs = {});

/// Every cell's key, in cell order (keys[k] is cells[k]'s).
std::vector<std::string> cellKeys(const std::vector<Cell>& cells, const CellInputs& cell_inputs);

}  // namespace catchopt::experiments
