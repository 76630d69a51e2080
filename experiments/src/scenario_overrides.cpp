#include "catchopt/experiments/scenario_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {
constexpr std::array<const char*, 13> kProblemKeys = {
    "N",           "b_init",          "b_end",       "t_catch",       "objective",     "gamma",
    "s_begin",     "torque_limits",   "velocity_limits", "sqrt_device", "floor_epsilon", "eliminate_acceleration",
    "discretization"};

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
  if (parameter_name.find('.') != std::string::npos || parameter_name == "solver") return parameter_name;
  for (const char* key : kProblemKeys) {
    if (parameter_name == key) return std::string("problem.") + key;
  }
  return parameter_name;
}

std::string overrideScenarioText(const std::string& yaml_text,
                                 const std::vector<std::pair<std::string, ParameterValue>>& overrides) {
  YAML::Node root = YAML::Load(yaml_text);
  for (const auto& [name, value] : overrides) {
    const std::vector<std::string> parts = splitPath(scenarioKeyPath(name));
    // yaml-cpp nodes are handles: walking with operator[] on a copy edits the tree.
    std::vector<YAML::Node> chain{root};
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      YAML::Node next = chain.back()[parts[k]];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
        throw InputError("sweep parameter " + name + ": " + parts[k] + " is not a section of the scenario");
      }
      if (!next.IsDefined() || next.IsNull()) chain.back()[parts[k]] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(chain.back()[parts[k]]);
    }
    YAML::Node leaf = YAML::Load(valueText(value));
    chain.back()[parts.back()] = leaf;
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

}  // namespace catchopt::experiments
