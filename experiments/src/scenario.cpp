// Scenario files: strict reading of robot, path, problem and solver sections.
#include "catchopt/experiments/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "scenario_ball.hpp"

namespace catchopt::experiments {

namespace {

Eigen::VectorXd vectorOf(const YamlReader& node, const std::string& key, int size) {
  const std::vector<double> values = node.getDoubles(key);
  if (size >= 0 && static_cast<int>(values.size()) != size) {
    node.fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// Reads the path; with a ball section q_catch comes from the catch point,
// so the tangents (multiples of q_catch - q_init) are set after readBall.
void readPath(const YamlReader& path, Scenario& scenario, const std::optional<YamlReader>& ball) {
  path.rejectUnknownKeys({"type", "q_init", "q_catch", "tangent_factors", "dq_start", "dq_end"});
  const std::string type = path.optionalString("type").value_or("cubic");
  if (type != "cubic") path.fail("type", "only 'cubic' is supported here, got '" + type + "'");
  scenario.q_init = vectorOf(path, "q_init", -1);
  const int nq = static_cast<int>(scenario.q_init.size());
  if (ball) {
    if (path.has("q_catch")) path.fail("q_catch", "comes from the ball section's catch point: leave it out");
    readBall(*ball, scenario);
  } else {
    scenario.q_catch = vectorOf(path, "q_catch", nq);
  }
  const Eigen::VectorXd delta = scenario.q_catch - scenario.q_init;
  const bool explicit_tangents = path.has("dq_start") || path.has("dq_end");
  if (explicit_tangents && path.has("tangent_factors")) {
    path.fail("tangent_factors", "give either tangent_factors or dq_start/dq_end, not both");
  }
  if (explicit_tangents) {
    scenario.dq_start = vectorOf(path, "dq_start", nq);
    scenario.dq_end = vectorOf(path, "dq_end", nq);
  } else {
    const Eigen::VectorXd factors =
        path.has("tangent_factors") ? vectorOf(path, "tangent_factors", 2) : Eigen::VectorXd(Eigen::Vector2d(0.5, 1.5));
    scenario.dq_start = factors[0] * delta;
    scenario.dq_end = factors[1] * delta;
  }
}

void readProblem(const YamlReader& problem, Scenario& scenario) {
  problem.rejectUnknownKeys({"N", "s_begin", "b_init", "b_end", "t_catch", "objective", "gamma", "torque_limits",
                             "velocity_limits", "acceleration_limits", "sqrt_device", "floor_epsilon",
                             "eliminate_acceleration"});
  PathParameterSettings& s = scenario.settings;
  s.num_points = problem.optionalInt("N").value_or(s.num_points);
  s.s_begin = problem.optionalDouble("s_begin").value_or(s.s_begin);
  s.b_init = problem.getDouble("b_init");
  if (problem.optionalString("b_end") == std::optional<std::string>("free")) {
    s.b_end.reset();
  } else {
    s.b_end = problem.optionalDouble("b_end").value_or(0.0);
  }
  const std::optional<std::string> t_catch = problem.has("t_catch") ? problem.optionalString("t_catch") : std::nullopt;
  if (t_catch == std::optional<std::string>("ball") || (!t_catch && scenario.ball)) {
    if (!scenario.ball) problem.fail("t_catch", "'ball' needs a ball section");
    s.t_catch = scenario.ball->t_catch;
  } else if (!t_catch || *t_catch == "none") {
    s.t_catch.reset();
  } else {
    s.t_catch = problem.getDouble("t_catch");
  }
  const std::string objective = problem.optionalString("objective").value_or("time");
  const auto parsed = pathObjectiveFromString(objective);
  if (!parsed) problem.fail("objective", "expected time, energy or time-energy, got '" + objective + "'");
  s.objective = *parsed;
  s.gamma = problem.optionalDouble("gamma").value_or(s.gamma);
  s.velocity_limits = problem.optionalBool("velocity_limits").value_or(s.velocity_limits);  // default on
  if (problem.has("acceleration_limits")) {
    s.acceleration_limits = true;
    s.acceleration_limit = vectorOf(problem, "acceleration_limits", static_cast<int>(scenario.q_init.size()));
  }
  const std::string device = problem.optionalString("sqrt_device").value_or("speed_variables");
  const auto parsed_device = sqrtDeviceFromString(device);
  if (!parsed_device) problem.fail("sqrt_device", "expected speed_variables or floor, got '" + device + "'");
  scenario.problem_options.device = *parsed_device;
  scenario.problem_options.floor_epsilon =
      problem.optionalDouble("floor_epsilon").value_or(scenario.problem_options.floor_epsilon);
  scenario.problem_options.eliminate_acceleration = problem.optionalBool("eliminate_acceleration").value_or(false);

  // torque_limits: a rule name or a list.
  const int nq = static_cast<int>(scenario.q_init.size());
  if (problem.has("torque_limits")) {
    bool is_list = false;
    try {
      (void)problem.optionalString("torque_limits");
    } catch (const InputError&) {
      is_list = true;
    }
    if (is_list) {
      scenario.torque_limit_rule = "custom";
      s.tau_max = vectorOf(problem, "torque_limits", nq);
      if (!(s.tau_max.array() > 0.0).all()) problem.fail("torque_limits", "every limit must be > 0");
      s.tau_min = -s.tau_max;
    } else {
      scenario.torque_limit_rule = *problem.optionalString("torque_limits");
    }
  }
  if (scenario.torque_limit_rule == "holding") {
    const RobotDescription& robot = scenario.robot;
    if (!robot.holding_torque_limits) {
      problem.fail("torque_limits", "robot '" + robot.name + "' defines no holding torque set");
    }
    if (robot.holding_torque_limits->size() != nq) {
      problem.fail("torque_limits", "the holding set of robot '" + robot.name + "' has " +
                                        std::to_string(robot.holding_torque_limits->size()) + " entries, the path " +
                                        std::to_string(nq) + " joints");
    }
    s.tau_max = *robot.holding_torque_limits;
    s.tau_min = -s.tau_max;
  } else if (scenario.torque_limit_rule != "peak" && scenario.torque_limit_rule != "custom") {
    problem.fail("torque_limits", "expected peak, holding or a list of " + std::to_string(nq) + " numbers, got '" +
                                      scenario.torque_limit_rule + "'");
  }
  if (std::string error; !s.IsValid(&error)) problem.fail("", error);
  if (std::string error; !scenario.problem_options.IsValid(&error)) problem.fail("", error);
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  const YamlReader root = YamlReader::fromString(yaml_text, source);
  // One options section per registered backend, named after it.
  const std::vector<std::string> backend_sections = availableSolvers();
  std::vector<std::string> allowed = {"robot", "path", "problem", "solver", "ball"};
  allowed.insert(allowed.end(), backend_sections.begin(), backend_sections.end());
  root.rejectUnknownKeys(allowed);
  Scenario scenario;
  scenario.source = source;
  try {
    scenario.robot = resolveRobot(root.optionalString("robot").value_or("default"), base_dir);
  } catch (const InputError& error) {
    root.fail("robot", error.what());
  }
  scenario.robot_path = scenario.robot.urdf_path;
  readPath(root.child("path"), scenario, root.optionalChild("ball"));
  readProblem(root.child("problem"), scenario);
  scenario.solver = root.optionalString("solver").value_or("ipopt");
  for (const std::string& section : backend_sections) {
    const auto node = root.optionalChild(section);
    if (!node) continue;
    for (const std::string& key : node->keys()) scenario.solver_options[section][key] = node->getString(key);
  }
  return scenario;
}

Scenario loadScenario(const std::string& yaml_path) {
  const YamlReader check = YamlReader::fromFile(yaml_path);  // "cannot read" / malformed
  (void)check;
  std::ifstream file(yaml_path);
  std::stringstream text;
  text << file.rdbuf();
  return parseScenario(text.str(), yaml_path, std::filesystem::path(yaml_path).parent_path().string());
}

std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario) {
  return std::make_unique<CubicPath>(scenario.q_init, scenario.q_catch, scenario.dq_start, scenario.dq_end);
}

void applySolverOptions(const Scenario& scenario, Solver& solver) {
  const auto section = scenario.solver_options.find(solver.name());
  if (section == scenario.solver_options.end()) return;
  for (const auto& [key, value] : section->second) solver.setOption(key, value);
}

}  // namespace catchopt::experiments
