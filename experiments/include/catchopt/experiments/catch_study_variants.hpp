#pragma once
// A catch study comparing controller variants on the same seeded throws
// (experiments/catch_success.yaml, results/catch_success).
//
// The study file names one closed-loop file, the throws (count, seed, plant
// mismatch) and the variants, each a list of key settings over that file
// (what `--set KEY=VALUE` does):
//
//   description: ...
//   catch_study:
//     closed_loop: closed_loop_moving.yaml   # relative to the study file
//     throws: 215
//     seed: 19
//     mismatch: 0.10
//     compare: [energy, time]                # McNemar: the first against the second
//     variants:
//       - {name: time, set: {objective: time}}
//       - {name: time_energy_3, set: {objective: time-energy, gamma: 3}}
//
// Throw i is the same for every variant (catch_study.hpp: the i-th draw, its
// own plant and noise seeds), so the variants are compared pairwise. Each
// (variant, throw) is a cell of the sweep runner (sweep_runner.hpp): run in
// a worker process and stored in DIR/results.sqlite as it finishes, keyed by
// the SHA-256 of the study file's bytes, the closed-loop file's bytes, the
// result format version (cell_identity.hpp), the variant, its robot
// (robotIdentityJson: the URDF's bytes among them) and the throw, so
// a record of other inputs is never reused; --resume runs only the missing
// cells. Every figure of the tables comes from the stored records.
//
// A run "loses feasibility" when one of its re-solves fails; the cause of a
// failed solve is the exact oracle's (solvers/failure_cause.hpp): time,
// speed, torque, solver, unposed.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "catchopt/experiments/catch_statistics.hpp"
#include "catchopt/experiments/catch_study.hpp"
#include "catchopt/experiments/sweep_runner.hpp"

namespace catchopt::experiments {

struct CatchStudyVariant {
  std::string name;                   ///< letters, digits, '_', '-', '.'
  std::vector<std::string> settings;  ///< "KEY=VALUE" over the closed-loop file, in file order
};

/// The study file's `catch_study:` section.
struct CatchComparisonSpec {
  std::string source;       ///< the study file
  std::string source_text;  ///< its bytes (hashed into every cell's key)
  std::string description;
  std::string closed_loop;  ///< the closed-loop file, absolute
  CatchStudySettings settings;  ///< throws, seed, mismatch
  std::vector<CatchStudyVariant> variants;
  /// The paired comparison: McNemar of compare_first against compare_second.
  std::string compare_first = "energy", compare_second = "time";

  bool IsValid(std::string* error) const;
};

/// Reads a study file (strict keys). Throws InputError, one line.
CatchComparisonSpec loadCatchComparisonSpec(const std::string& path);
CatchComparisonSpec parseCatchComparisonSpec(const std::string& text, const std::string& source);

/// The closed loop of one variant: the closed-loop file with its settings.
/// Throws InputError for a bad setting or a loop the study cannot vary.
CatchSimulationConfig variantConfig(const CatchComparisonSpec& spec, const CatchStudyVariant& variant);

/// One stored (variant, throw): what the tables need.
struct CatchRunRecord {
  std::string variant;
  int index = 0;
  std::string status;  ///< caught, missed, not_catchable; solver_error when its worker failed
  std::string stage;   ///< catchability stage
  std::string objective;
  double gamma = 0.0;
  bool ran = false, caught = false;
  double position_error_m = 0.0, velocity_error = 0.0, energy = 0.0;
  int solves = 0, failed_solves = 0, least_time_fallbacks = 0, regenerations = 0;
  std::map<std::string, int> failure_causes;  ///< failed solves by cause
  std::string first_failure_cause;            ///< "" when no solve failed
  double first_failure_t = 0.0;
  std::string miss_cause;  ///< catch_study.hpp's causes, "" when caught or not run
  long steps = 0;
  int steps_over_sample_time = 0;
  double max_step_cpu_ms = 0.0;
  /// The run's largest CPU times per step [ms], descending, at most
  /// kLargestStepsKept: the variant's p99.9 over all its steps is exact from
  /// them while 0.1 % of those steps is at most that many. Empty for a
  /// record stored without them (largest_steps_stored false).
  std::vector<double> largest_step_cpu_ms;
  bool largest_steps_stored = false;

  nlohmann::json toJson() const;
  static CatchRunRecord fromJson(const nlohmann::json& result);
};

inline constexpr std::size_t kLargestStepsKept = 512;

/// step_cpu_ms: the run's CPU time per controller step [ms], any order.
CatchRunRecord catchRunRecord(const std::string& variant, const CatchSimulationConfig& config,
                              const CatchStudyRecord& record, std::vector<double> step_cpu_ms);

/// One variant over the throws (catchable ones only, except `errors`).
struct CatchVariantSummary {
  std::string name, settings, objective;
  double gamma = 0.0;
  int catchable = 0, caught = 0, errors = 0;
  ProportionInterval rate;  ///< caught / catchable, Wilson 95 %
  double position_median = 0.0, position_p90 = 0.0;  ///< [m] at the ball's arrival
  double velocity_median = 0.0, velocity_p90 = 0.0;  ///< tool speed [m/s] at the ball's arrival
  double energy_median = 0.0;
  long solves = 0, failed_solves = 0, least_time_fallbacks = 0;
  int runs_with_loss = 0;         ///< runs with at least one failed solve
  ProportionInterval loss_rate;   ///< runs_with_loss / catchable, Wilson 95 %
  std::map<std::string, int> failure_causes, first_failure_causes, miss_causes;
  long steps = 0, steps_over_sample_time = 0;
  double max_step_cpu_ms = 0.0;
  /// Nearest rank over every step of every run; NaN where the stored
  /// largest steps do not determine it (CatchRunRecord::largest_step_cpu_ms).
  double p999_step_cpu_ms = 0.0;
};

struct CatchComparison {
  int throws = 0;
  std::map<std::string, int> stages;  ///< throws by catchability stage (controller-independent)
  std::vector<CatchVariantSummary> variants;  ///< in the file's order
  /// compare_first against compare_second on the throws both ran: caught,
  /// and kept feasibility (no failed solve).
  std::string first, second;
  int pairs = 0;
  McNemarResult catches, feasibility;
};

/// The summaries and paired tests from stored records (any order).
CatchComparison compareCatchVariants(const CatchComparisonSpec& spec, const std::vector<CatchRunRecord>& records);

struct CatchComparisonOptions {
  std::string out_dir;  ///< DIR: results.sqlite and the tables
  int jobs = 0;         ///< worker processes (0: one per core)
  bool resume = false;  ///< run only the cells DIR's database lacks
  ProgressMode progress = ProgressMode::kAuto;
};

struct CatchComparisonRun {
  std::vector<CatchRunRecord> records;  ///< every stored cell, throw-major in the file's variant order
  CatchComparison comparison;
  SweepSummary sweep;
};

/// Runs every missing (variant, throw) cell into options.out_dir and reads
/// them all back. Throws InputError for bad input or a folder in use.
CatchComparisonRun runCatchComparison(const CatchComparisonSpec& spec, const CatchComparisonOptions& options);

/// DIR/variants.csv, variants.md (rates, errors, feasibility, misses, the
/// paired tests), records.csv (one row per cell) and summary.json.
void writeCatchComparison(const CatchComparisonSpec& spec, const CatchComparisonRun& run, const std::string& folder);
std::string catchComparisonJson(const CatchComparisonSpec& spec, const CatchComparison& comparison, int indent = 2);
/// The markdown tables of variants.md.
std::string catchComparisonMarkdown(const CatchComparisonSpec& spec, const CatchComparison& comparison);

}  // namespace catchopt::experiments
