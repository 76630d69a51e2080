#pragma once
// ResultStore: the SQLite database of a sweep (results/NAME/results.sqlite).
//
// One row per cell, written in its own transaction as soon as the cell
// finishes, so a sweep killed at any moment loses at most the cells that
// were running. Schema (docs/database.md):
//
//   meta(key TEXT PRIMARY KEY, value TEXT)
//     schema_version, spec_path, spec_text, scenario_path, sweep_identity, shard
//   cells(cell_key TEXT PRIMARY KEY (SHA-256 of the resolved inputs),
//         cell_index INTEGER, label TEXT, parameters TEXT (JSON),
//         status TEXT, failure TEXT, result TEXT (JSON: the full result),
//         <one column per figure in resultColumns()>, in_spec INTEGER,
//         git_revision TEXT, build_type TEXT, host TEXT, worker_ms REAL,
//         finished_at TEXT)
//   profiles(cell_key TEXT, name TEXT, rows INTEGER, cols INTEGER,
//            encoding TEXT ('f64le' or 'zlib-f64le'), data BLOB,
//            PRIMARY KEY(cell_key, name))   -- only with `store: profiles`
//
// sqlite3 stays out of this header.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace catchopt::experiments {

/// One stored array of a cell (`store: profiles` / `trajectory`): rows x
/// cols float64 values, column-major (Eigen's order), e.g. "b" 1 x N or
/// "tau" nq x N. Stored as little-endian float64 bytes, zlib-compressed when
/// that is smaller (ProfileArray round-trips bit for bit).
struct ProfileArray {
  std::string name;
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< rows * cols, column-major

  bool operator==(const ProfileArray&) const = default;
};

struct CellRecord {
  std::string key;              ///< the cell's identity: SHA-256 of its resolved inputs (cell_identity.hpp)
  int index = 0;                ///< Cell::index in the sweep as last run
  std::string label;            ///< Cell::key(): "name=value;..." for people
  std::string parameters_json;  ///< Cell::toJson()
  std::string status;           ///< normalized status, e.g. "optimal"
  /// Why a cell has no solver result: "signal" (its worker was killed),
  /// "timeout", "exception" (the cell threw); "" when the cell ran to an answer.
  std::string failure;
  std::string result_json;      ///< the whole result object
  std::string git_revision;     ///< of the build that ran the cell
  std::string build_type;
  std::string host;
  double worker_ms = 0.0;  ///< wall time of the cell in its worker
  std::string finished_at;  ///< ISO 8601 UTC
  bool in_spec = true;      ///< false: its inputs are no longer in the sweep (stale)
  /// Written by insert() in the cell's transaction; all() and select() leave
  /// it empty (read it with ResultStore::profiles).
  std::vector<ProfileArray> profiles;
};

/// An equality filter on a swept parameter (export --where N=50).
struct ParameterFilter {
  std::string name;
  std::string value;  ///< compared as a number when it reads as one, else as text
};

/// Figures copied from a cell's result (or, failing that, its parameters)
/// into columns of their own, for queries and CSV export.
const std::vector<std::string>& resultColumns();

enum class StoreMode { kReadWrite, kReadOnly };

class ResultStore {
 public:
  /// Opens the database at path (read-write: created if needed). Throws
  /// InputError, one line, if it cannot be opened, is corrupt or is not a
  /// catchopt results database of this schema. A read-only store never
  /// writes to the file (merge sources stay byte-identical).
  explicit ResultStore(const std::string& path, StoreMode mode = StoreMode::kReadWrite);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  std::optional<std::string> meta(const std::string& key) const;
  void setMeta(const std::string& key, const std::string& value);

  /// Keys of every stored cell (stale ones too).
  std::set<std::string> storedKeys() const;
  long long count() const;
  /// Stores one cell in one transaction; an existing key is left as it is.
  void insert(const CellRecord& record);
  /// Cells in cell_index order: those of the sweep as last run, or every one.
  std::vector<CellRecord> all(bool include_stale = false) const;
  /// The current cells matching every filter, in cell_index order (values
  /// bound as SQL parameters).
  std::vector<CellRecord> select(const std::vector<ParameterFilter>& filters) const;

  /// The stored arrays of one cell, in name order (empty if none).
  std::vector<ProfileArray> profiles(const std::string& cell_key) const;
  /// Bytes of the profiles table's data column (for the size figures).
  long long profileBytes() const;

  /// Marks the cells of the sweep being run (key -> its cell index) as
  /// current and every other stored cell stale, in one transaction.
  void markCurrent(const std::vector<std::pair<std::string, int>>& current);
  /// Keys of the stale cells.
  std::vector<std::string> staleKeys() const;
  /// Deletes the stale cells; returns how many.
  long long pruneStale();
  /// Deletes the cells whose worker was killed or timed out, so they run
  /// again; returns how many.
  long long removeRetryableFailures();
  /// Makes the file self-contained (WAL checkpointed into it, journal mode
  /// DELETE), so it can be copied or opened read-only on a read-only disk.
  void checkpoint();

  /// Writes the current cells as CSV: key columns, parameters, figures.
  void exportCsv(const std::string& path, const std::vector<ParameterFilter>& filters = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// CSV and JSON text of records (typed: numbers bare, text quoted as needed).
std::string recordsCsv(const std::vector<CellRecord>& records);
std::string recordsJson(const std::vector<CellRecord>& records);

/// The stored arrays as JSON ([{cell_index, cell_key, parameters, profiles:
/// {name: {rows, cols, values}}}]) or CSV (one line per array: cell_index,
/// cell_key, name, rows, cols, then the values column-major), numbers with
/// 17 significant digits so they read back bit for bit.
std::string profilesJson(const ResultStore& store, const std::vector<CellRecord>& records);
std::string profilesCsv(const ResultStore& store, const std::vector<CellRecord>& records);

/// The bytes a ProfileArray is stored as, and back (throws InputError for a
/// blob that does not decode to rows * cols values).
std::string encodeProfile(const ProfileArray& array, std::string* encoding);
std::vector<double> decodeProfile(const std::string& blob, const std::string& encoding, long long count);

}  // namespace catchopt::experiments
