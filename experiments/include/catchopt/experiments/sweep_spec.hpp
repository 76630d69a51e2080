#pragma once
// SweepSpec: a parameter sweep read from an experiment file.
//
//   sweep:
//     scenario: reference.yaml        # base scenario, relative to this file;
//                                     # left out: this file's own sections
//     combine: product                # product (default) or zip
//     parameters:
//       solver: [ipopt, nlopt, ceres]
//       objective: [time, energy]
//       N: {range: [5, 200, 5]}             # from, to (inclusive), step
//       b_init: {logspace: [1e-6, 1e2, 33]} # from, to, count (log-spaced)
//       t_catch: {linspace: [0.4, 1.0, 7]}  # from, to, count
//       seed: {range: [1, 100, 1]}          # e.g. random scenarios by seed
//     exclude:                        # optional: drop the cells that match
//       - {solver: reachability, objective: energy}
//     store: profiles                 # optional: summary (default), profiles
//                                     # (each cell's s, b, a, tau arrays) or
//                                     # trajectory (those and the motion
//                                     # resampled in time at sample_rate Hz)
//     sample_rate: 1000               # store: trajectory only
//
// Cells are the cartesian product of the value lists in file order (the last
// parameter varies fastest), or, with combine: zip, the lists taken element
// by element (all of one length). A stored cell is identified by the
// SHA-256 of its resolved inputs (cell_identity.hpp), not by the file's
// bytes: comments change nothing, and a grown sweep runs only its new cells.

#include <string>
#include <variant>
#include <vector>

#include "catchopt/experiments/config_schema.hpp"

namespace catchopt::experiments {

/// One parameter value: a number or a word (solver names, objectives).
using ParameterValue = std::variant<double, std::string>;

struct Parameter {
  std::string name;
  std::vector<ParameterValue> values;
};

/// One point of the sweep: (name, value) pairs in the spec's parameter order.
struct Cell {
  int index = 0;  ///< position in the full (unsharded) sweep
  std::vector<std::pair<std::string, ParameterValue>> values;

  /// Canonical label "name=value;..." (names sorted, numbers as %.17g).
  std::string key() const;
  /// The parameters as a JSON object text.
  std::string toJson() const;
  const ParameterValue* find(const std::string& name) const;
};

/// What each cell stores beside its figures (docs/database.md, profiles).
enum class StoreLevel { kSummary, kProfiles, kTrajectory };

struct SweepSpec {
  std::string source_path;    ///< the experiment file
  std::string source_text;    ///< its content, stored with the results
  std::string scenario_path;  ///< base scenario, resolved against the file's folder
  bool zip = false;
  std::vector<Parameter> parameters;
  /// A cell is dropped when it has every (name, value) of one of these.
  std::vector<std::vector<std::pair<std::string, ParameterValue>>> excludes;
  StoreLevel store = StoreLevel::kSummary;
  double sample_rate = 1000.0;  ///< Hz, store: trajectory

  /// Every cell in sweep order, excluded ones dropped; Cell::index counts
  /// the kept cells from 0.
  std::vector<Cell> cells() const;
  /// Number of cells of the product or zip before exclusion.
  long long cellCount() const;
};

/// Reads and checks an experiment file. Throws InputError naming the key
/// path for unknown keys, wrong types, empty or non-finite lists, zip lists
/// of different lengths, or ranges with a zero or wrong-signed step.
SweepSpec loadSweepSpec(const std::string& path);
SweepSpec parseSweepSpec(const std::string& yaml_text, const std::string& source_path);

/// "a/b" with 1 <= a <= b: the a-th of b disjoint round-robin slices.
struct Shard {
  int index = 1;
  int count = 1;
  bool contains(const Cell& cell) const { return cell.index % count == index - 1; }
};
/// Parses "i/n"; throws InputError for anything else.
Shard parseShard(const std::string& text);

/// The ConfigKey rows of `sweep:`.
const std::vector<ConfigKey>& sweepConfigKeys();

}  // namespace catchopt::experiments
