#include "catchopt/experiments/scenario_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/core/text_file.hpp"

namespace catchopt::experiments {

namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string valueText(const ParameterValue& value) {
  if (std::holds_alternative<std::string>(value)) return std::get<std::string>(value);
  const double number = std::get<double>(value);
  char text[32];
  if (number == std::floor(number) && std::fabs(number) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", number);
  } else {
    std::snprintf(text, sizeof text, "%.17g", number);
  }
  return text;
}
}  // namespace

std::string scenarioKeyPath(const std::string& parameter_name) {
  if (parameter_name.find('.') != std::string::npos) return parameter_name;
  for (const ConfigKey& key : topLevelConfigKeys()) {
    if (parameter_name == key.path) return parameter_name;
  }
  for (const std::string& key : keyNames(problemConfigKeys(), "problem")) {
    if (parameter_name == key) return "problem." + key;
  }
  return parameter_name;
}

namespace {
// A swept value as YAML: a string that is not YAML (an unclosed bracket) is
// the sweep file's error, reported with the parameter's name.
YAML::Node parameterNode(const std::string& name, const ParameterValue& value) {
  try {
    return YAML::Load(valueText(value));
  } catch (const YAML::Exception& error) {
    throw InputError("sweep parameter " + escapedText(name) + ": the value " + quotedText(valueText(value)) +
                     " is not YAML (" + escapedText(error.msg) + ")");
  }
}
}  // namespace

std::string overrideScenarioText(const std::string& yaml_text,
                                 const std::vector<std::pair<std::string, ParameterValue>>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw InputError("sweep scenario: malformed YAML: " + escapedText(error.msg, 200));
  }
  if (!root.IsMap()) throw InputError("sweep scenario: expected a map of keys at the top level");
  for (const auto& [name, value] : overrides) {
    const std::vector<std::string> parts = splitPath(scenarioKeyPath(name));
    // yaml-cpp nodes are handles: walking with operator[] on a copy edits the tree.
    std::vector<YAML::Node> chain{root};
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      YAML::Node next = chain.back()[parts[k]];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
        throw InputError("sweep parameter " + escapedText(name) + ": " + escapedText(parts[k]) + " is not a section of the scenario");
      }
      if (!next.IsDefined() || next.IsNull()) chain.back()[parts[k]] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(chain.back()[parts[k]]);
    }
    chain.back()[parts.back()] = parameterNode(name, value);
  }
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

Scenario cellScenario(const std::string& base_text, const SweepSpec& spec,
                      const std::vector<std::pair<std::string, ParameterValue>>& values) {
  const std::string text = overrideScenarioText(base_text, values);
  const std::string folder = std::filesystem::path(spec.scenario_path).parent_path().string();
  return parseScenario(text, spec.scenario_path, folder);
}

const std::vector<std::pair<std::string, ParameterValue>>& reportProblemOverrides() {
  static const std::vector<std::pair<std::string, ParameterValue>> overrides = {
      {"velocity_limits", std::string("false")},
      {"discretization", std::string("midpoint")},
      {"friction", std::string("coulomb")},
      {"armature", std::string("none")},
  };
  return overrides;
}

std::vector<std::pair<std::string, ParameterValue>> parseKeySettings(const std::vector<std::string>& settings) {
  std::vector<std::pair<std::string, ParameterValue>> overrides;
  for (const std::string& setting : settings) {
    const std::size_t equals = setting.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set: expected KEY=VALUE (e.g. --set velocity_limits=false), got '" + setting + "'");
    }
    overrides.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
  }
  return overrides;
}

ConfigDocument loadConfigWithOverrides(const std::string& path,
                                       const std::vector<std::pair<std::string, ParameterValue>>& overrides) {
  if (overrides.empty()) return loadConfig(path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  std::string text;
  try {
    text = overrideScenarioText(readTextFile(path), overrides);
  } catch (const YAML::Exception& error) {
    throw InputError(path + ": " + error.msg);
  }
  return parseConfig(text, path, folder.empty() ? "." : folder);
}

}  // namespace catchopt::experiments
