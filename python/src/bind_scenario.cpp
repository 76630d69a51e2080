// catchopt.Scenario, catchopt.solvers(), catchopt.solver_options() and
// catchopt.robots() (docs/python.md#scenarios).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/robots_folder.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/solvers/option_table.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "scenario_handle.hpp"

namespace catchopt::python {

std::vector<std::pair<std::string, std::string>> overrideTexts(const py::dict& overrides) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : overrides) {
    const std::string keyword = py::cast<std::string>(key);
    std::string name;
    for (std::size_t k = 0; k < keyword.size(); ++k) {
      const bool separator = keyword[k] == '_' && k + 1 < keyword.size() && keyword[k + 1] == '_';
      name += separator ? '.' : keyword[k];
      if (separator) ++k;
    }
    std::string text;
    try {
      text = py::cast<std::string>(dumps(value));
    } catch (const py::error_already_set&) {
      throw InputError(name + ": the value is not a number, text, boolean, list or dict");
    }
    out.emplace_back(experiments::scenarioKeyPath(name), text);
  }
  return out;
}

std::string applyOverrides(const std::string& text, const py::dict& overrides) {
  if (overrides.empty()) return text;
  std::vector<std::pair<std::string, experiments::ParameterValue>> values;
  for (auto& [name, value] : overrideTexts(overrides)) values.emplace_back(name, value);
  return experiments::overrideScenarioText(text, values);
}

py::object jsonToPython(const std::string& json_text) { return py::module_::import("json").attr("loads")(json_text); }

ScenarioHandle ScenarioHandle::load(const std::string& path, const py::dict& overrides) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  if (overrides.empty()) {
    ScenarioHandle out{readTextFile(path), path, folder.empty() ? "." : folder, experiments::loadScenario(path)};
    return out;
  }
  return fromText(readTextFile(path), path, folder.empty() ? "." : folder, overrides);
}

ScenarioHandle ScenarioHandle::fromText(const std::string& text, const std::string& source, const std::string& base_dir,
                                        const py::dict& overrides) {
  const std::string edited = applyOverrides(text, overrides);
  return {edited, source, base_dir, experiments::parseScenario(edited, source, base_dir)};
}

ScenarioHandle ScenarioHandle::withOverrides(const py::dict& overrides) const {
  if (overrides.empty()) return *this;
  return fromText(text, source, base_dir, overrides);
}

namespace {

py::list solverOptions(const std::string& name) {
  const BackendEntry* backend = solverRegistry().find(name);
  if (backend == nullptr) (void)makeSolver(name);  // throws the registry's message, listing the backends
  py::list out;
  for (const OptionInfo& option : backend->options) {
    py::dict row;
    row["key"] = option.key;
    row["type"] = std::string(toString(option.type));
    row["default"] = option.default_text;
    row["range"] = option.range_text;
    row["doc"] = option.doc;
    out.append(row);
  }
  return out;
}

ScenarioHandle fromDict(const py::dict& document, const std::string& base_dir, const py::kwargs& overrides) {
  const std::string text = py::cast<std::string>(py::module_::import("json").attr("dumps")(document));
  return ScenarioHandle::fromText(text, "<dict>", base_dir.empty() ? std::filesystem::current_path().string() : base_dir,
                                  overrides);
}

}  // namespace

void bindScenario(py::module_& module) {
  using experiments::Scenario;
  py::class_<ScenarioHandle>(module, "Scenario",
                             "A scenario: robot, path, problem and solver (docs/experiments.md has every key)")
      .def_static("load", [](const std::string& path, const py::kwargs& overrides) { return ScenarioHandle::load(path, overrides); },
                  py::arg("path"), "Reads a configuration file; keywords override keys (N=80, b_init=1.0, ipopt__tol=1e-9)")
      .def_static("from_dict", &fromDict, py::arg("document"), py::arg("base_dir") = "",
                  "The same from a dict laid out as the YAML file (relative paths from base_dir, default the working directory)")
      .def("with_overrides", [](const ScenarioHandle& s, const py::kwargs& overrides) { return s.withOverrides(overrides); },
           "A copy with keys overridden")
      .def_property_readonly("source", [](const ScenarioHandle& s) { return s.source; })
      .def_property_readonly("text", [](const ScenarioHandle& s) { return s.text; }, "the document, overrides applied")
      .def_property_readonly("robot", [](const ScenarioHandle& s) { return s.scenario.robot.name; })
      .def_property_readonly("solver", [](const ScenarioHandle& s) { return s.scenario.solver; })
      .def_property_readonly("objective", [](const ScenarioHandle& s) { return std::string(toString(s.scenario.settings.objective)); })
      .def_property_readonly("N", [](const ScenarioHandle& s) { return s.scenario.settings.num_points; })
      .def_property_readonly("b_init", [](const ScenarioHandle& s) { return s.scenario.settings.b_init; })
      .def_property_readonly("t_catch", [](const ScenarioHandle& s) { return s.scenario.settings.t_catch; })
      .def_property_readonly("path_kind", [](const ScenarioHandle& s) { return s.scenario.path.kind; })
      .def_property_readonly("q_init", [](const ScenarioHandle& s) { return Eigen::VectorXd(s.scenario.q_init); })
      .def_property_readonly("q_catch", [](const ScenarioHandle& s) { return Eigen::VectorXd(s.scenario.q_catch); })
      .def("__repr__", [](const ScenarioHandle& s) { return "<catchopt.Scenario " + s.source + ">"; });

  module.def("solvers", &availableSolvers, "the registered backends, in registry order");
  module.def("solver_options", &solverOptions, py::arg("name"),
             "a backend's options: dicts with key, type, default, range, doc (as `catchopt solvers --json`)");
  module.def("robots", &experiments::knownRobots, "the shipped robots' names");
  module.def("robots_folder", &robotsFolderPath, "where the shipped robots are found (CATCHOPT_ROBOTS overrides)");
}

}  // namespace catchopt::python
