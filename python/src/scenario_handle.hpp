#pragma once
// catchopt.Scenario: a configuration document's text with the scenario read
// from it. Overrides edit the text by key path (overrideScenarioText, the
// sweep cells' mechanism) and the result is read by the ordinary parser, so
// an override is checked exactly like a value written in the file.
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "catchopt/experiments/scenario.hpp"

namespace catchopt::python {

namespace py = pybind11;

struct ScenarioHandle {
  std::string text;      ///< the YAML (or JSON) document
  std::string source;    ///< the file, or "<dict>", for messages
  std::string base_dir;  ///< relative paths start here
  experiments::Scenario scenario;

  /// Reads the document; with no overrides exactly as loadScenario does.
  static ScenarioHandle load(const std::string& path, const py::dict& overrides);
  static ScenarioHandle fromText(const std::string& text, const std::string& source, const std::string& base_dir,
                                 const py::dict& overrides);
  /// A copy with overrides applied to the text.
  ScenarioHandle withOverrides(const py::dict& overrides) const;
};

/// (key path, JSON text) for each keyword: "a__b" names the key path a.b;
/// a short name is a problem key (N, b_init, ...) or "solver", as a sweep
/// parameter (scenarioKeyPath); values are given as Python objects.
std::vector<std::pair<std::string, std::string>> overrideTexts(const py::dict& overrides);

/// The document's text with the overrides set (unchanged when there are none).
std::string applyOverrides(const std::string& text, const py::dict& overrides);

/// A nlohmann::json value as the Python object json.loads makes of its text.
py::object jsonToPython(const std::string& json_text);

}  // namespace catchopt::python
