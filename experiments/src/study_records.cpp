#include "catchopt/experiments/study_records.hpp"

#include <chrono>
#include <filesystem>
#include <set>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/run_info.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"

namespace catchopt::experiments {

double studyNumber(const nlohmann::json& object, const std::string& key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto found = object.find(key);
  return found != object.end() && found->is_number() ? found->get<double>() : fallback;
}

StudyRecord solveStudyCell(const Scenario& scenario, const std::string& label, nlohmann::json parameters,
                           const ScenarioRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ScenarioSolve solve = solveScenario(scenario, options);
  StudyRecord record;
  record.worker_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  record.label = label;
  const PathParameterSettings& s = scenario.settings;
  parameters["solver"] = scenario.solver;
  parameters["objective"] = toString(s.objective);
  if (s.objective == PathObjective::kTimeEnergy) parameters["gamma"] = s.gamma;
  parameters["t_catch"] = s.t_catch ? nlohmann::json(*s.t_catch) : nlohmann::json("none");
  parameters["N"] = s.num_points;
  parameters["b_init"] = s.b_init;
  parameters["discretization"] = toString(s.discretization);
  record.parameters = std::move(parameters);
  record.result = solve.summary;
  record.status = solve.summary.value("status", "solver_error");
  return record;
}

void writeStudyDatabase(const std::string& path, const std::string& csv_path, const std::string& study,
                        const std::string& description, const std::vector<StudyRecord>& records) {
  std::set<std::string> labels;
  for (const StudyRecord& record : records) {
    if (!labels.insert(record.label).second) throw InputError(study + ": the study label " + record.label + " repeats");
  }
  std::error_code error;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix, error);
  ResultStore store(path);
  store.setMeta("study", study);
  store.setMeta("description", description);
  store.setMeta("cells_in_sweep", std::to_string(records.size()));
  const RunInfo& info = currentRunInfo();
  std::vector<std::pair<std::string, int>> current;
  int index = 0;
  for (const StudyRecord& record : records) {
    CellRecord row;
    row.key = sha256Hex("catchopt-study/" + study + "\n" + record.label);
    row.index = index;
    row.label = record.label;
    row.parameters_json = record.parameters.dump();
    row.status = record.status;
    row.result_json = record.result.dump();
    row.git_revision = info.git_revision;
    row.build_type = info.build_type;
    row.host = info.host;
    row.worker_ms = record.worker_ms;
    row.finished_at = utcTimestamp();
    store.insert(row);
    current.emplace_back(row.key, index++);
  }
  store.markCurrent(current);
  store.checkpoint();
  store.exportCsv(csv_path);
}

Scenario loadScenarioWithOverrides(const std::string& path,
                                   const std::vector<std::pair<std::string, ParameterValue>>& overrides) {
  const std::string text = overrideScenarioText(readTextFile(path), overrides);
  return parseScenario(text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace catchopt::experiments
