#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/sweep_runner.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"

namespace catchopt::experiments {

namespace {

using nlohmann::json;

json vectorJson(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(v[k]);
  return out;
}

json optionalVector(const std::optional<Eigen::VectorXd>& v) { return v ? vectorJson(*v) : json(nullptr); }

json matrixJson(const Eigen::MatrixXd& m) {
  json out = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(vectorJson(m.row(r).transpose()));
  return out;
}

// A YAML tree as JSON: scalars stay text (the readers interpret them, and
// "1.0" vs "1" is resolved in resolvedScenarioJson), maps keyed and sorted
// by nlohmann's std::map, so key order and formatting vanish.
json yamlJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      json out = json::object();
      for (const auto& item : node) out[item.first.as<std::string>()] = yamlJson(item.second);
      return out;
    }
    case YAML::NodeType::Sequence: {
      json out = json::array();
      for (const auto& item : node) out.push_back(yamlJson(item));
      return out;
    }
    case YAML::NodeType::Scalar:
      return node.Scalar();
    default:
      return nullptr;
  }
}

// Digest of a file's bytes, read afresh for every cell (no cache keyed by
// name: an edited file under the same name must give new keys).
std::string fileDigest(const std::string& path) { return sha256Hex(readTextFile(path)); }

json pathJson(const PathConfig& path) {
  return {{"kind", path.kind},
          {"q_init", optionalVector(path.q_init)},
          {"q_catch", optionalVector(path.q_catch)},
          {"tangent_factors", vectorJson(path.tangent_factors)},
          {"dq_start", optionalVector(path.dq_start)},
          {"dq_end", optionalVector(path.dq_end)},
          {"s_now", path.s_now},
          {"q_catch_previous", optionalVector(path.q_catch_previous)},
          {"num_samples", path.num_samples},
          {"smoothing_solver", path.smoothing_solver},
          {"points", matrixJson(path.points)},
          {"knots", vectorJson(path.knots)}};
}

json settingsJson(const PathParameterSettings& s) {
  return {{"N", s.num_points},
          {"s_begin", s.s_begin},
          {"b_init", s.b_init},
          {"b_end", s.b_end ? json(*s.b_end) : json("free")},
          {"t_catch", s.t_catch ? json(*s.t_catch) : json("none")},
          {"objective", static_cast<int>(s.objective)},
          {"gamma", s.gamma},
          {"tau_min", vectorJson(s.tau_min)},
          {"tau_max", vectorJson(s.tau_max)},
          {"velocity_limits", s.velocity_limits},
          {"b_init_speed_slack", s.b_init_speed_slack},
          {"acceleration_limits", s.acceleration_limits},
          {"acceleration_limit", vectorJson(s.acceleration_limit)},
          {"discretization", static_cast<int>(s.discretization)},
          {"friction", static_cast<int>(s.friction)},
          {"dense_samples", s.dense_samples}};
}

}  // namespace

json robotIdentityJson(const RobotDescription& robot) {
  json out = {{"name", robot.name},
              {"urdf_sha256", fileDigest(robot.urdf_path)},
              {"holding_torque_limits", optionalVector(robot.holding_torque_limits)},
              {"armature", optionalVector(robot.armature)},
              {"tool_link", robot.tool_link}};
  if (robot.workspace_sphere) {
    out["workspace_sphere"] = {{"centre", vectorJson(robot.workspace_sphere->centre)},
                               {"radius", robot.workspace_sphere->radius}};
  }
  return out;
}

std::string sha256Hex(std::string_view bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed (libcrypto)");
  }
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int k = 0; k < length; ++k) {
    char pair[3];
    std::snprintf(pair, sizeof pair, "%02x", digest[k]);
    hex += pair;
  }
  return hex;
}

std::string cellKeyOf(const std::string& canonical_inputs) {
  return sha256Hex(std::string("catchopt-cell/") + kResultFormatVersion + "\n" + canonical_inputs);
}

json resolvedScenarioJson(const Scenario& scenario) {
  json out = {{"robot", robotIdentityJson(scenario.robot)},
              {"path", pathJson(scenario.path)},
              {"q_init", vectorJson(scenario.q_init)},
              {"q_catch", vectorJson(scenario.q_catch)},
              {"dq_start", vectorJson(scenario.dq_start)},
              {"dq_end", vectorJson(scenario.dq_end)},
              {"settings", settingsJson(scenario.settings)},
              {"torque_limit_rule", scenario.torque_limit_rule},
              {"sqrt_device", static_cast<int>(scenario.problem_options.device)},
              {"floor_epsilon", scenario.problem_options.floor_epsilon},
              {"eliminate_acceleration", scenario.problem_options.eliminate_acceleration},
              {"solver", scenario.solver},
              {"solver_options", scenario.solver_options}};
  if (scenario.ball) {
    out["ball"] = {{"position", vectorJson(scenario.ball->position)},
                   {"velocity", vectorJson(scenario.ball->velocity)},
                   {"catch_point", vectorJson(scenario.ball->catch_point)},
                   {"t_catch", scenario.ball->t_catch},
                   {"draws", scenario.ball->draws}};
  }
  return out;
}

std::string scenarioCellInputs(const std::string& base_text, const SweepSpec& spec, const Cell& cell) {
  const std::string text = overrideScenarioText(base_text, cell.values);
  YAML::Node root = YAML::Load(text);
  // The sweep's own sections do not enter a cell: growing or rewording the
  // sweep keeps every stored cell.
  if (root.IsMap()) {
    root.remove("sweep");
    root.remove("description");
  }
  const Scenario scenario = cellScenario(base_text, spec, cell.values);
  // nlohmann's default object is a std::map: dump() is canonical (sorted
  // keys, shortest round-trip numbers, escaped control characters).
  const json inputs = {{"document", yamlJson(root)}, {"resolved", resolvedScenarioJson(scenario)}};
  return inputs.dump();
}

std::string parameterCellInputs(const Cell& cell) {
  return json{{"parameters", json::parse(cell.toJson())}}.dump();
}

CellInputs scenarioSweepInputs(const std::string& base_text, const SweepSpec& spec, bool with_oracle) {
  return [&base_text, &spec, with_oracle](const Cell& cell) {
    nlohmann::json inputs{{"scenario", scenarioCellInputs(base_text, spec, cell)}, {"oracle", with_oracle}};
    if (spec.store == StoreLevel::kProfiles) inputs["store"] = "profiles";
    if (spec.store == StoreLevel::kTrajectory) {
      inputs["store"] = "trajectory";
      inputs["sample_rate"] = spec.sample_rate;
    }
    return inputs.dump();
  };
}

}  // namespace catchopt::experiments
