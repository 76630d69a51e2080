#pragma once
// What the subcommands share: declaring a subcommand with its arguments,
// the options several of them take (--json, --urdf, --objective), the
// checks of numeric flags and vectors as JSON. Header only, for the
// command_*.cpp files.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::cli {

/// A subcommand of app whose callback runs run(*arguments) once its options
/// are parsed into arguments; the caller adds the options.
template <typename Arguments>
std::pair<CLI::App*, std::shared_ptr<Arguments>> addCommand(CLI::App& app, const std::string& name,
                                                             const std::string& description,
                                                             void (*run)(const Arguments&)) {
  auto arguments = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(name, description);
  command->callback([arguments, run] { run(*arguments); });
  return {command, arguments};
}

/// --set KEY=VALUE (repeatable): any configuration key, named as in a sweep.
inline void addSetOption(CLI::App* command, std::vector<std::string>& settings) {
  command->add_option("--set", settings,
                      "KEY=VALUE: set a configuration key before the file is read (repeatable; KEY as in a sweep: "
                      "N, velocity_limits, armature, path.kind, ...; VALUE in YAML)");
}

inline void addJsonFlag(CLI::App* command, bool& json, const std::string& description = "Print one JSON object") {
  command->add_flag("--json", json, description);
}

/// Every registered backend, "a, b, c" (the --solver help).
inline std::string backendList() {
  std::string list;
  for (const std::string& name : availableSolvers()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

/// --urdf FILE, its default (the shipped robot) shown in --help.
inline void addUrdfOption(CLI::App* command, std::string& urdf) {
  command->add_option("--urdf", urdf, "Robot description (URDF)")->capture_default_str();
}

/// The value of --objective (time, energy or time-energy).
inline PathObjective objectiveOption(const std::string& text) {
  const auto objective = pathObjectiveFromString(text);
  if (!objective) throw InputError("--objective: expected time, energy or time-energy, got '" + text + "'");
  return *objective;
}

inline void requireFinite(const std::optional<double>& value, const char* flag) {
  if (value && !std::isfinite(*value)) throw InputError(std::string(flag) + ": expected a finite number");
}

inline nlohmann::json vectorJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

/// A matrix as a list of its rows.
inline nlohmann::json rowsJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vectorJson(m.row(i).transpose()));
  return rows;
}

}  // namespace catchopt::cli
