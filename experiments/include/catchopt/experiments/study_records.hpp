#pragma once
// The solves of a study (pareto_study.hpp, calibration_study.hpp) as cells
// of a results database, the same SQLite store and CSV export the sweeps
// write (result_store.hpp, docs/database.md), so that every figure of a
// study's tables can be traced to a stored solve with its status, solver,
// options, grid and timings.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

struct StudyRecord {
  std::string label;       ///< unique within the study, e.g. "reference;holding;safe;gamma=0.01"
  nlohmann::json parameters;  ///< what was varied, as a flat object
  nlohmann::json result;      ///< solveScenario's summary
  std::string status;         ///< the result's status
  double worker_ms = 0.0;     ///< wall time of the solve
};

/// object[key] when it is a number, else fallback (a result writes a
/// non-finite figure as text).
double studyNumber(const nlohmann::json& object, const std::string& key, double fallback);

/// Solves scenario (solveScenario with options) and returns the record:
/// parameters as given, plus "solver", "objective", "gamma", "t_catch", "N",
/// "b_init", "discretization" of the scenario.
StudyRecord solveStudyCell(const Scenario& scenario, const std::string& label, nlohmann::json parameters,
                           const ScenarioRunOptions& options = {});

/// Writes the records into the database at path, replacing any file there
/// (one cell per record, keyed by the SHA-256 of study and label, in order),
/// and exports them as CSV to csv_path. Throws InputError if a label repeats
/// or the files cannot be written.
void writeStudyDatabase(const std::string& path, const std::string& csv_path, const std::string& study,
                        const std::string& description, const std::vector<StudyRecord>& records);

/// The scenario file at path with the overrides set (scenario_overrides.hpp),
/// read as that file.
Scenario loadScenarioWithOverrides(const std::string& path,
                                   const std::vector<std::pair<std::string, ParameterValue>>& overrides);

}  // namespace catchopt::experiments
