#include "catchopt/experiments/sweep_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::experiments {

namespace {

// "<backend>.<key>" parameters tune a backend, they do not name an instance.
bool isBackendOption(const std::string& name) {
  for (const std::string& backend : availableSolvers()) {
    if (name.rfind(backend + ".", 0) == 0) return true;
  }
  return false;
}

std::string instanceKey(const nlohmann::json& parameters) {
  nlohmann::json instance = nlohmann::json::object();
  if (parameters.is_object()) {
    for (const auto& item : parameters.items()) {
      if (item.key() != "solver" && !isBackendOption(item.key())) instance[item.key()] = item.value();
    }
  }
  return instance.dump();  // nlohmann's object keeps keys sorted
}

double numberOr(const nlohmann::json& object, const char* key, double fallback) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return fallback;
  return object[key].get<double>();
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

struct Entry {
  std::string instance;
  std::string status;
  double objective_value;
  double solve_ms;
  double relative_violation;
  nlohmann::json oracle;  // true, false or null
  double duration;
  double energy;
  nlohmann::json t_catch_active;  // true, false or null
};

}  // namespace

std::vector<SolverComparisonRow> compareSolvers(const ResultStore& store) {
  std::map<std::pair<std::string, std::string>, std::vector<Entry>> rows;  // (objective, solver)
  std::map<std::pair<std::string, std::string>, double> best;              // (objective, instance) -> f*
  for (const CellRecord& record : store.all()) {
    const auto result = nlohmann::json::parse(record.result_json, nullptr, false);
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    auto text = [&](const char* key) {
      if (result.is_object() && result.contains(key) && result[key].is_string()) return result[key].get<std::string>();
      if (parameters.is_object() && parameters.contains(key) && parameters[key].is_string()) {
        return parameters[key].get<std::string>();
      }
      return std::string("?");
    };
    Entry entry;
    entry.instance = instanceKey(parameters);
    entry.status = record.status;
    entry.objective_value = numberOr(result, "objective_value", std::numeric_limits<double>::quiet_NaN());
    entry.solve_ms = numberOr(result, "solve_ms", 0.0);
    entry.relative_violation = numberOr(result, "max_relative_torque_violation", 0.0);
    entry.oracle = result.is_object() && result.contains("oracle_feasible") ? result["oracle_feasible"] : nlohmann::json();
    entry.duration = numberOr(result, "duration_s", std::numeric_limits<double>::quiet_NaN());
    entry.energy = numberOr(result, "energy", std::numeric_limits<double>::quiet_NaN());
    entry.t_catch_active =
        result.is_object() && result.contains("t_catch_active") ? result["t_catch_active"] : nlohmann::json();
    const std::string objective = text("objective");
    if (entry.status == "optimal" && std::isfinite(entry.objective_value)) {
      auto [it, inserted] = best.try_emplace({objective, entry.instance}, entry.objective_value);
      if (!inserted) it->second = std::min(it->second, entry.objective_value);
    }
    rows[{objective, text("solver")}].push_back(std::move(entry));
  }

  std::vector<SolverComparisonRow> out;
  for (const auto& [key, entries] : rows) {
    SolverComparisonRow row;
    row.objective = key.first;
    row.solver = key.second;
    double log_sum = 0.0;
    std::vector<double> gaps, durations, energies;
    for (const Entry& entry : entries) {
      ++row.cells;
      if (entry.status == "optimal") {
        ++row.optimal;
        if (std::isfinite(entry.duration)) durations.push_back(entry.duration);
        if (std::isfinite(entry.energy)) energies.push_back(entry.energy);
        if (entry.t_catch_active.is_boolean()) {
          ++row.t_catch_cells;
          if (entry.t_catch_active.get<bool>()) ++row.t_catch_active;
        }
        row.max_relative_violation = std::max(row.max_relative_violation, entry.relative_violation);
        const double f_best = best.at({row.objective, entry.instance});
        if (std::isfinite(entry.objective_value)) {
          gaps.push_back((entry.objective_value - f_best) / std::max(std::fabs(f_best), 1e-12));
        }
      } else if (entry.status == "infeasible") {
        ++row.infeasible;
      } else {
        ++row.other;
      }
      log_sum += std::log(std::max(entry.solve_ms, 0.0) + kSolveTimeShiftMs);
      if (entry.oracle.is_boolean()) {
        ++row.oracle_cells;
        const bool feasible = entry.oracle.get<bool>();
        if (feasible && entry.status == "infeasible") ++row.false_infeasible;
        if (!feasible && entry.status == "optimal") ++row.false_feasible;
      }
    }
    row.shifted_geomean_solve_ms = std::exp(log_sum / row.cells) - kSolveTimeShiftMs;
    row.median_objective_gap = median(gaps);
    row.median_duration_s = median(durations);
    row.median_energy_s = median(energies);
    row.max_objective_gap = gaps.empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : *std::max_element(gaps.begin(), gaps.end());
    out.push_back(row);
  }
  return out;
}

void writeSolverComparison(const ResultStore& store, const std::string& markdown_path) {
  CheckedOutputFile file(markdown_path);  // written whole or not at all (core/checked_output.hpp)
  std::ostream& out = file.stream();
  const auto rows = compareSolvers(store);
  out << "| objective | solver | cells | optimal | infeasible | other | success | SGM solve [ms] | median gap | "
         "max gap | max rel. violation | false infeasible | false feasible |\n"
      << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char line[512];
  for (const auto& row : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %s | %d | %d | %d | %d | %.1f%% | %.3g | %.2e | %.2e | %.2e | %d / %d | %d / %d |\n",
                  row.objective.c_str(), row.solver.c_str(), row.cells, row.optimal, row.infeasible, row.other,
                  100.0 * row.optimal / std::max(1, row.cells), row.shifted_geomean_solve_ms,
                  row.median_objective_gap, row.max_objective_gap, row.max_relative_violation, row.false_infeasible,
                  row.oracle_cells, row.false_feasible, row.oracle_cells);
    out << line;
  }
  out << "\n| objective | solver | optimal | median T [s] | median E [s] | T_catch active |\n"
      << "|---|---|---:|---:|---:|---:|\n";
  for (const auto& row : rows) {
    std::snprintf(line, sizeof line, "| %s | %s | %d | %.4g | %.4g | %d / %d |\n", row.objective.c_str(),
                  row.solver.c_str(), row.optimal, row.median_duration_s, row.median_energy_s, row.t_catch_active,
                  row.t_catch_cells);
    out << line;
  }
  out << "\nsuccess: share of cells verified optimal. SGM: shifted geometric mean of the backend's solve time, shift "
      << kSolveTimeShiftMs
      << " ms. gap: (f - f_best) / |f_best| against the best verified optimum of any backend on the same instance "
         "(same parameters but the solver). violation: the verifier's largest torque-limit violation relative to "
         "tau_max, over optimal cells. false infeasible / false feasible: verdicts that the exact reachability oracle "
         "contradicts, out of the cells where it gives one. T, E: medians over the optimal cells. T_catch active: optimal "
         "cells whose duration reaches T_catch (within 1e-4 relative), out of those with a T_catch.\n";
  file.commit();
}

void writeCellTable(const ResultStore& store, const std::string& markdown_path, int max_rows) {
  CheckedOutputFile file(markdown_path);  // written whole or not at all (core/checked_output.hpp)
  std::ostream& out = file.stream();
  const std::vector<CellRecord> records = store.all();
  std::vector<std::string> names;
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    if (!parameters.is_object()) continue;
    for (const auto& item : parameters.items()) {
      if (std::find(names.begin(), names.end(), item.key()) == names.end()) names.push_back(item.key());
    }
  }
  out << "|";
  for (const auto& name : names) out << ' ' << name << " |";
  out << " status | T [s] | E [s] | objective | iterations | solve [ms] | oracle |\n|";
  for (std::size_t k = 0; k < names.size() + 7; ++k) out << "---|";
  out << "\n";
  auto cell = [](const nlohmann::json& object, const std::string& key) -> std::string {
    if (!object.is_object() || !object.contains(key) || object[key].is_null()) return "";
    const auto& value = object[key];
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "feasible" : "infeasible";
    if (value.is_number_integer()) return std::to_string(value.get<long long>());
    if (value.is_number()) {
      char text[32];
      std::snprintf(text, sizeof text, "%.6g", value.get<double>());
      return text;
    }
    return value.dump();
  };
  int rows = 0;
  for (const auto& record : records) {
    if (rows++ == max_rows) {
      out << "\n(" << records.size() - static_cast<std::size_t>(max_rows) << " more cells in results.csv)\n";
      break;
    }
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    const auto result = nlohmann::json::parse(record.result_json, nullptr, false);
    out << "|";
    for (const auto& name : names) out << ' ' << cell(parameters, name) << " |";
    out << ' ' << record.status << " | " << cell(result, "duration_s") << " | " << cell(result, "energy") << " | "
        << cell(result, "objective_value") << " | " << cell(result, "iterations") << " | " << cell(result, "solve_ms")
        << " | " << cell(result, "oracle_feasible") << " |\n";
  }
  file.commit();
}

}  // namespace catchopt::experiments
