#pragma once
// ResultStore: the SQLite database of a sweep (results/NAME/results.sqlite).
//
// One row per cell, written in its own transaction as soon as the cell
// finishes, so a sweep killed at any moment loses at most the cells that
// were running. Schema (docs/database.md):
//
//   meta(key TEXT PRIMARY KEY, value TEXT)
//     schema_version, spec_hash, spec_path, spec_text, scenario_path
//   cells(cell_key TEXT PRIMARY KEY, cell_index INTEGER, parameters TEXT (JSON),
//         status TEXT, result TEXT (JSON: the full result),
//         <one column per figure in resultColumns()>, git_revision TEXT,
//         host TEXT, worker_ms REAL, finished_at TEXT)
//
// sqlite3 stays out of this header.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace catchopt::experiments {

struct CellRecord {
  std::string key;              ///< Cell::key()
  int index = 0;                ///< Cell::index
  std::string parameters_json;  ///< Cell::toJson()
  std::string status;           ///< normalized status, e.g. "optimal"
  std::string result_json;      ///< the whole result object
  std::string git_revision;
  std::string host;
  double worker_ms = 0.0;  ///< wall time of the cell in its worker
  std::string finished_at;  ///< ISO 8601 UTC
};

/// Figures copied from a cell's result (or, failing that, its parameters)
/// into columns of their own, for queries and CSV export.
const std::vector<std::string>& resultColumns();

class ResultStore {
 public:
  /// Opens (creating if needed) the database at path. Throws InputError if
  /// it cannot be opened or is not a catchopt results database.
  explicit ResultStore(const std::string& path);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  std::optional<std::string> meta(const std::string& key) const;
  void setMeta(const std::string& key, const std::string& value);

  /// Keys of every stored cell.
  std::set<std::string> storedKeys() const;
  long long count() const;
  /// Stores one cell in one transaction; an existing key is left as it is.
  void insert(const CellRecord& record);
  /// Every cell, in cell_index order.
  std::vector<CellRecord> all() const;

  /// Writes every cell as CSV: key columns, parameters, figures.
  void exportCsv(const std::string& path) const;
  /// Copies every cell of another database that this one lacks; returns how
  /// many. Refuses a database made from a different spec.
  long long mergeFrom(const std::string& other_path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catchopt::experiments
