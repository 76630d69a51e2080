// Scenarios: the robot, path, problem and solver sections of a configuration document.
#include "catchopt/experiments/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <tuple>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {

Eigen::VectorXd vectorOf(const YamlReader& node, const std::string& key, int size) {
  const std::vector<double> values = node.getDoubles(key);
  if (size >= 0 && static_cast<int>(values.size()) != size) {
    node.fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// A ball section beside a path that fixes its own end (waypoints, samples):
// the catch point is the tool at the path's end, T_catch the time the flight
// passes nearest it (pathEndCatch, as the closed loop takes it).
BallThrow pathEndThrow(const YamlReader& ball, const Scenario& scenario) {
  const BallSection section = readBallSection(ball, scenario.robot, scenario.q_init, false);
  BallThrow flight = section.flight;
  const BallTrajectory trajectory(BallState{0.0, flight.position, flight.velocity}, section.parameters);
  const PathEndCatch end = pathEndCatch(scenario.robot.loadModel(), scenario.q_catch, trajectory, section.catch_point);
  flight.catch_point = end.target.position;
  flight.t_catch = end.target.t_catch;
  if (!(flight.t_catch > 0.0)) ball.fail("", "the ball passes nearest the path's end at t = 0: no time to get there");
  return flight;
}

// The path (path_config.hpp). With a ball section q_catch comes from the
// catch point, so it is set, and the cubic's tangents computed, after the
// ball; Scenario::q_init / q_catch are the path's ends for every kind.
void setPath(const ConfigDocument& document, Scenario& scenario) {
  const YamlReader node = document.section("path");
  scenario.path = readPathConfig(node, document.baseDir());
  PathConfig& config = scenario.path;
  const auto ball = document.optionalSection("ball");
  if (!config.needsCatch()) {
    scenario.q_init = config.start();
    scenario.q_catch = config.end();
    if (ball) scenario.ball = pathEndThrow(*ball, scenario);
    return;
  }
  scenario.q_init = *config.q_init;
  if (ball) {
    if (config.q_catch) node.fail("q_catch", "comes from the ball section's catch point: leave it out");
    const BallSection section = readBallSection(*ball, scenario.robot, scenario.q_init);
    scenario.ball = section.flight;
    scenario.q_catch = section.plan.q_catch;
    config.q_catch = scenario.q_catch;
  } else {
    if (!config.q_catch) node.fail("q_catch", "missing required list of numbers (or give a ball section)");
    scenario.q_catch = *config.q_catch;
  }
  if (config.kind != "smooth") std::tie(scenario.dq_start, scenario.dq_end) = config.cubicTangents();
}

// torque_limits: a rule name (peak, holding) or a list of symmetric limits.
void readTorqueLimits(const YamlReader& problem, Scenario& scenario) {
  PathParameterSettings& s = scenario.settings;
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
    try {
      s.tau_max = scenario.robot.holdingTorqueLimits(nq);
    } catch (const InputError& error) {
      problem.fail("torque_limits", error.what());
    }
    s.tau_min = -s.tau_max;
  } else if (scenario.torque_limit_rule != "peak" && scenario.torque_limit_rule != "custom") {
    problem.fail("torque_limits", "expected peak, holding or a list of " + std::to_string(nq) + " numbers, got '" +
                                      scenario.torque_limit_rule + "'");
  }
}

void readProblem(const YamlReader& problem, Scenario& scenario) {
  problem.rejectUnknownKeys(keyNames(problemConfigKeys(), "problem"));
  PathParameterSettings& s = scenario.settings;
  s.num_points = problem.optionalInt("N").value_or(s.num_points);
  s.s_begin = problem.optionalDouble("s_begin").value_or(s.s_begin);
  s.b_init = problem.optionalDouble("b_init").value_or(s.b_init);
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
  ProblemModelKeys keys{PathObjective::kTime, s.gamma, s.velocity_limits, s.discretization, s.friction,
                        scenario.problem_options};
  keys.problem_options.device = SqrtDevice::kSpeedVariables;
  keys.problem_options.eliminate_acceleration = false;
  readProblemModelKeys(problem, keys);
  s.objective = keys.objective;
  s.gamma = keys.gamma;
  s.velocity_limits = keys.velocity_limits;  // default on
  s.discretization = keys.discretization;
  s.friction = keys.friction;
  scenario.problem_options = keys.problem_options;
  if (problem.has("acceleration_limits")) {
    s.acceleration_limits = true;
    s.acceleration_limit = vectorOf(problem, "acceleration_limits", static_cast<int>(scenario.q_init.size()));
  }

  readTorqueLimits(problem, scenario);
  if (std::string error; !s.IsValid(&error)) problem.fail("", error);
  if (std::string error; !scenario.problem_options.IsValid(&error)) problem.fail("", error);
}

}  // namespace

RobotDescription robotFromConfig(const ConfigDocument& document) {
  RobotDescription robot;
  try {
    robot = resolveRobot(document.root().optionalString("robot").value_or("irb120"), document.baseDir());
  } catch (const InputError& error) {
    document.root().fail("robot", error.what());
  }
  // The report's model has rigid links only; `armature: none` keeps its
  // figures reproducible on a robot whose YAML gives rotor inertias.
  const std::string armature = document.root().optionalString("armature").value_or("robot");
  if (armature == "none") {
    robot.armature.reset();
  } else if (armature != "robot") {
    document.root().fail("armature", "expected robot or none, got '" + armature + "'");
  }
  return robot;
}

Scenario scenarioFromConfig(const ConfigDocument& document) {
  document.require({"path", "problem"}, "solve, feasibility and sweeps");
  Scenario scenario;
  scenario.source = document.source();
  scenario.robot = robotFromConfig(document);
  scenario.robot_path = scenario.robot.urdf_path;
  setPath(document, scenario);
  readProblem(document.section("problem"), scenario);
  scenario.solver = document.root().optionalString("solver").value_or("ipopt");
  for (const std::string& section : availableSolvers()) {
    const auto node = document.optionalSection(section);
    if (!node) continue;
    for (const std::string& key : node->keys()) scenario.solver_options[section][key] = node->getString(key);
  }
  return scenario;
}

Scenario parseScenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  return scenarioFromConfig(parseConfig(yaml_text, source, base_dir));
}

Scenario loadScenario(const std::string& yaml_path) { return scenarioFromConfig(loadConfig(yaml_path)); }

std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario, const Model& model) {
  return makePath(scenario.path, model);
}

std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario) {
  return makeScenarioPath(scenario, scenario.robot.loadModel());
}

void applySolverOptions(const Scenario& scenario, Solver& solver) {
  const auto section = scenario.solver_options.find(solver.name());
  if (section == scenario.solver_options.end()) return;
  for (const auto& [key, value] : section->second) solver.setOption(key, value);
}

void readProblemModelKeys(const YamlReader& problem, ProblemModelKeys& keys) {
  const std::string objective = problem.optionalString("objective").value_or(std::string(toString(keys.objective)));
  const auto parsed = pathObjectiveFromString(objective);
  if (!parsed) problem.fail("objective", "expected time, energy or time-energy, got " + quotedText(objective));
  keys.objective = *parsed;
  keys.gamma = problem.optionalDouble("gamma").value_or(keys.gamma);
  keys.velocity_limits = problem.optionalBool("velocity_limits").value_or(keys.velocity_limits);
  // discretization: midpoint (the report's collocation) | safe (the default).
  if (const std::optional<std::string> scheme = problem.optionalString("discretization")) {
    const auto parsed_scheme = discretizationFromString(*scheme);
    if (!parsed_scheme) problem.fail("discretization", "expected midpoint or safe, got '" + *scheme + "'");
    keys.discretization = *parsed_scheme;
  }
  // friction: coulomb_viscous (the plant's, default) | coulomb (the report's).
  if (const std::optional<std::string> friction = problem.optionalString("friction")) {
    const auto parsed_friction = frictionFromString(*friction);
    if (!parsed_friction) problem.fail("friction", "expected coulomb or coulomb_viscous, got '" + *friction + "'");
    keys.friction = *parsed_friction;
  }
  PathProblemOptions& options = keys.problem_options;
  const std::string device = problem.optionalString("sqrt_device").value_or(std::string(toString(options.device)));
  const auto parsed_device = sqrtDeviceFromString(device);
  if (!parsed_device) problem.fail("sqrt_device", "expected speed_variables or floor, got " + quotedText(device));
  options.device = *parsed_device;
  options.floor_epsilon = problem.optionalDouble("floor_epsilon").value_or(options.floor_epsilon);
  options.eliminate_acceleration =
      problem.optionalBool("eliminate_acceleration").value_or(options.eliminate_acceleration);
}

const std::vector<ConfigKey>& problemConfigKeys() {
  static const std::vector<ConfigKey> keys = {
      {"problem", "map", "required", "", "the path-parameter problem in b = s'^2, a = s'' (docs/formulation.md)"},
      {"problem.N", "integer", "50", "", "grid points s_i, ends included, >= 2 (simulate: of the shrinking grid)"},
      {"problem.s_begin", "number", "0", "", "first grid point s_0 in [0, 1)"},
      {"problem.b_init", "number", "0", "1/s^2",
       "b_0 = s'(s_begin)^2 (simulate: of the first solve; left out: from the measured state)"},
      {"problem.b_end", "number or free", "0", "1/s^2", "b at s = 1, or free"},
      {"problem.t_catch", "number, none or ball", "ball with a ball section, else none", "s",
       "T <= t_catch; ball: the flight time to the catch point (simulate: ball or none)"},
      {"problem.objective", "string", "time", "", "time, energy or time-energy"},
      {"problem.gamma", "number", "1", "", "weight of the energy in time-energy, >= 0"},
      {"problem.torque_limits", "peak, holding or list of numbers", "peak", "N m",
       "peak: the URDF's effort limits; holding: the robot's holding set; or symmetric limits per joint"},
      {"problem.velocity_limits", "boolean", "true", "",
       "the URDF's joint speed limits on the whole motion (between grid points too); false: the report's torque-only problem"},
      {"problem.acceleration_limits", "list of numbers", "none", "rad/s^2", "symmetric joint acceleration limits"},
      {"problem.sqrt_device", "string", "speed_variables", "", "how sqrt(b) enters: speed_variables or floor"},
      {"problem.floor_epsilon", "number", "1e-6", "1/s^2", "the floor of b under sqrt_device: floor"},
      {"problem.eliminate_acceleration", "boolean", "false", "", "substitute a = (b_{i+1} - b_i) / (2 ds)"},
      {"problem.discretization", "string", "safe", "",
       "safe: torque limits hold on the whole interval; midpoint: the report's collocation at interval midpoints"},
      {"problem.friction", "string", "coulomb_viscous", "",
       "coulomb_viscous: the URDF's Coulomb and viscous friction (sequential convex steps); coulomb: the report's model"},
  };
  return keys;
}

}  // namespace catchopt::experiments
