// The closed loop from a configuration document (catch_simulation_config.hpp).
#include "catchopt/experiments/catch_simulation_config.hpp"

#include <cmath>
#include <stdexcept>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt {

namespace {
using experiments::ConfigDocument;
using experiments::YamlReader;

Eigen::VectorXd vectorOf(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

template <class T>
void checkValid(const YamlReader& node, const std::string& key, const T& options) {
  std::string error;
  if (!options.IsValid(&error)) node.fail(key, error);
}

void readPlant(const YamlReader& node, CatchSimulationConfig& c) {
  node.rejectUnknownKeys(experiments::keyNames(experiments::loopConfigKeys(), "loop.plant"));
  auto& s = c.plant_scaling;
  s.mass_scale = node.optionalDouble("mass_scale").value_or(s.mass_scale);
  s.inertia_scale = node.optionalDouble("inertia_scale").value_or(s.inertia_scale);
  s.viscous_friction_scale = node.optionalDouble("viscous_friction_scale").value_or(s.viscous_friction_scale);
  s.coulomb_friction_scale = node.optionalDouble("coulomb_friction_scale").value_or(s.coulomb_friction_scale);
  checkValid(node, "mass_scale", s);
  // Per link and per joint: one list entry per joint of the robot (checked
  // against it once the robot is read, in checkPlantSizes).
  if (auto link = node.optionalDoubles("link_mass_scales")) s.link_mass_scale = vectorOf(*link);
  checkValid(node, "link_mass_scales", s);
  auto& p = c.plant;
  p.integration_step = node.optionalDouble("integration_step").value_or(p.integration_step);
  if (auto kp = node.optionalDoubles("kp")) p.kp = vectorOf(*kp);
  if (auto kd = node.optionalDoubles("kd")) p.kd = vectorOf(*kd);
  p.saturate = node.optionalBool("saturate").value_or(p.saturate);
  if (auto limits = node.optionalDoubles("torque_limit_scales")) p.torque_limit_scale = vectorOf(*limits);
  p.position_noise_std = node.optionalDouble("position_noise_std").value_or(p.position_noise_std);
  p.velocity_noise_std = node.optionalDouble("velocity_noise_std").value_or(p.velocity_noise_std);
  if (auto seed = node.optionalInt("seed")) {
    if (*seed < 0) node.fail("seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(*seed);
  }
  if (p.torque_limit_scale.size() > 0 && !(p.torque_limit_scale.allFinite() && (p.torque_limit_scale.array() > 0.0).all())) {
    node.fail("torque_limit_scales", "must be finite and > 0");
  }
  checkValid(node, "integration_step", p);
}

template <class E>
void readEnum(const YamlReader& node, const std::string& key, E& value) {
  if (auto name = node.optionalString(key)) {
    const auto parsed = parseEnum<E>(*name);
    if (!parsed) node.fail(key, "expected " + enumNameList<E>() + ", got '" + *name + "'");
    value = *parsed;
  }
}

void readMoving(const YamlReader& mv, CatchSimulationConfig& c) {
  mv.rejectUnknownKeys(experiments::keyNames(experiments::loopConfigKeys(), "loop.moving_catch_point"));
  c.moving = true;
  c.observations.rate = mv.optionalDouble("camera_rate").value_or(c.observations.rate);
  c.observations.noise_std = mv.optionalDouble("noise_std").value_or(c.observations.noise_std);
  if (auto seed = mv.optionalInt("seed")) {
    if (*seed < 0) mv.fail("seed", "must be >= 0");
    c.observations.seed = static_cast<std::uint64_t>(*seed);
  }
  checkValid(mv, "camera_rate", c.observations);
  c.ball_estimator.noise_std = c.observations.noise_std;
  c.min_observations = mv.optionalInt("min_observations").value_or(c.min_observations);
  if (c.min_observations < 3) mv.fail("min_observations", "must be >= 3");
  c.loop.regeneration_tolerance = mv.optionalDouble("regeneration_tolerance").value_or(c.loop.regeneration_tolerance);
  c.loop.regeneration_min_time = mv.optionalDouble("regeneration_min_time").value_or(c.loop.regeneration_min_time);
  readEnum(mv, "regeneration_reference", c.loop.regeneration_reference);
  c.loop.retime_target = mv.optionalBool("retime_target").value_or(c.loop.retime_target);
  c.loop.retime_window = mv.optionalDouble("retime_window").value_or(c.loop.retime_window);
  c.loop.camera_period = 1.0 / c.observations.rate;
}

// The problem each solve of the loop poses. Defaults are the schema's
// (problem.N 50, objective time), not ClosedLoopOptions'.
void readLoopProblem(const YamlReader& node, CatchSimulationConfig& c) {
  node.rejectUnknownKeys(experiments::keyNames(experiments::problemConfigKeys(), "problem"));
  auto unsupported = [&](const std::string& key, const std::string& why) { node.fail(key, "simulate: " + why); };
  if (node.optionalDouble("s_begin").value_or(0.0) != 0.0) unsupported("s_begin", "the closed loop starts at s = 0");
  if (node.has("b_end") && node.optionalString("b_end") != std::optional<std::string>("0")) {
    unsupported("b_end", "the closed loop stops at the catch point (b_end: 0)");
  }
  if (node.has("torque_limits") && node.optionalString("torque_limits") != std::optional<std::string>("peak")) {
    unsupported("torque_limits", "the closed loop uses the URDF's effort limits (peak)");
  }
  if (node.has("acceleration_limits")) unsupported("acceleration_limits", "not in the closed loop");
  auto& o = c.loop;
  o.num_points = node.optionalInt("N").value_or(PathParameterSettings{}.num_points);
  experiments::ProblemModelKeys keys{PathObjective::kTime, 1.0, true, o.discretization, o.friction, o.problem};
  keys.problem_options.device = SqrtDevice::kSpeedVariables;
  keys.problem_options.eliminate_acceleration = false;
  experiments::readProblemModelKeys(node, keys);
  o.objective = keys.objective;
  o.gamma = keys.gamma;
  const std::string t_catch = node.optionalString("t_catch").value_or("ball");
  if (t_catch != "ball" && t_catch != "none") unsupported("t_catch", "expected ball or none, got " + quotedText(t_catch));
  o.time_constraint = t_catch == "ball";
  if (auto b = node.optionalDouble("b_init")) o.first_b_init = *b;
  o.velocity_limits = keys.velocity_limits;
  o.discretization = keys.discretization;
  o.friction = keys.friction;
  o.problem = keys.problem_options;
}

// The first path of any kind (catch_simulation.hpp): cubic, quartic and
// smooth run to the ball's catch configuration, made here from the ball
// section's plan (as setPath in scenario.cpp does) except the cubic, which
// the loop makes itself from its slopes; waypoints and samples fix their own
// end, and the heuristic's catch point is then needed only when it moves.
void readFirstPath(const YamlReader& node, const experiments::PathConfig& path, const experiments::BallSection& ball,
                   const RobotDescription& robot, CatchSimulationConfig& c) {
  c.path_fixes_end = !path.needsCatch();
  experiments::PathConfig with_catch = path;
  if (path.needsCatch()) with_catch.q_catch = ball.plan.q_catch;
  try {
    c.first_path = experiments::makePath(with_catch, robot.loadModel());
  } catch (const std::runtime_error& error) {
    node.fail("kind", error.what());  // a failed smoothing solve: the file cannot be run
  }
}

// q_init and the first path; the ball's catch plan from q_init.
void readPathAndBall(const ConfigDocument& document, const RobotDescription& robot, CatchSimulationConfig& c) {
  const YamlReader node = document.section("path");
  const experiments::PathConfig path = experiments::readPathConfig(node, document.baseDir());
  if (path.q_catch) node.fail("q_catch", "simulate: q_catch comes from the ball's catch point: leave it out");
  c.q_init = path.start();  // the plant starts at rest at q(0)
  // A throw out of reach is a result, not bad input (simulateCatch: caught
  // and catchable false, with the reason): the first path to a catch pose
  // that does not exist is then not made.
  const experiments::BallSection ball =
      experiments::readBallSection(document.section("ball"), robot, c.q_init, false);
  c.ball.t = 0.0;
  c.ball.position = ball.flight.position;
  c.ball.velocity = ball.flight.velocity;
  c.ball_parameters = ball.parameters;
  c.catch_point = ball.catch_point;
  c.loop.tool_offset = c.catch_point.tool_offset;
  const bool needs_plan = path.needsCatch() || c.moving;
  if (needs_plan && !ball.plan.catchable) {
    c.uncatchable_reason = ball.plan.reason;
    return;
  }
  if (path.kind != "cubic") return readFirstPath(node, path, ball, robot, c);
  // The loop's own default slope is the chord q_catch - q_init (factors [1, 1], dq left empty).
  const bool explicit_tangents = path.dq_start.has_value();
  const bool chord = !explicit_tangents && path.tangent_factors == Eigen::Vector2d(1.0, 1.0);
  if (chord) return;
  if (c.moving && !explicit_tangents) {
    node.fail("tangent_factors", "simulate: a moving catch point takes [1, 1] (the chord) or dq_start/dq_end");
  }
  experiments::PathConfig with_catch = path;
  with_catch.q_catch = ball.plan.q_catch;
  std::tie(c.dq_start, c.dq_end) = with_catch.cubicTangents();
}

void readLoop(const YamlReader& node, CatchSimulationConfig& c) {
  node.rejectUnknownKeys(experiments::keyNames(experiments::loopConfigKeys(), "loop"));
  auto& o = c.loop;
  o.sample_time = node.optionalDouble("sample_time").value_or(o.sample_time);
  o.termination_tolerance = node.optionalDouble("termination_tolerance").value_or(o.termination_tolerance);
  readEnum(node, "averaging", o.averaging);
  readEnum(node, "resolve", o.resolve);
  o.warm_start = node.optionalBool("warm_start").value_or(o.warm_start);
  o.b_init_speed_slack = node.optionalDouble("b_init_speed_slack").value_or(o.b_init_speed_slack);
  if (auto name = node.optionalString("estimator")) {
    try {
      o.estimator.kind = parseEnumOrThrow<PathEstimatorKind>(*name, "path estimator");
    } catch (const InputError& e) {
      node.fail("estimator", e.what());
    }
  }
  o.estimator.gamma = node.optionalDouble("estimator_gamma").value_or(o.estimator.gamma);
  o.estimator.search_half_width = node.optionalDouble("search_half_width").value_or(o.estimator.search_half_width);
  o.estimator.discrete_samples = node.optionalInt("discrete_samples").value_or(o.estimator.discrete_samples);
  o.interpolation.measured_slope = node.optionalBool("measured_slope").value_or(o.interpolation.measured_slope);
  o.least_time_fallback = node.optionalBool("least_time_fallback").value_or(o.least_time_fallback);
  o.actuation_delay_samples = node.optionalInt("actuation_delay_samples").value_or(o.actuation_delay_samples);
  readEnum(node, "predictor", o.predictor);
  o.arrival_margin = node.optionalDouble("arrival_margin").value_or(o.arrival_margin);
  o.time_after_catch = node.optionalDouble("time_after_catch").value_or(o.time_after_catch);
  o.catch_radius = node.optionalDouble("catch_radius").value_or(o.catch_radius);
  o.rest_speed = node.optionalDouble("rest_speed").value_or(o.rest_speed);
  if (auto plant = node.optionalChild("plant")) readPlant(*plant, c);
  if (auto moving = node.optionalChild("moving_catch_point")) readMoving(*moving, c);
}

// The per-link and per-joint plant lists against the robot's joint count.
void checkPlantSizes(const YamlReader& loop, const CatchSimulationConfig& c, Eigen::Index nq) {
  const auto plant = loop.optionalChild("plant");
  if (!plant) return;
  const auto check = [&](const char* key, const Eigen::VectorXd& values) {
    if (values.size() != 0 && values.size() != nq) {
      plant->fail(key, "expected " + std::to_string(nq) + " numbers (one per joint), got " + std::to_string(values.size()));
    }
  };
  check("link_mass_scales", c.plant_scaling.link_mass_scale);
  check("torque_limit_scales", c.plant.torque_limit_scale);
}

}  // namespace

CatchSimulationConfig catchSimulationFromConfig(const ConfigDocument& document) {
  document.require({"path", "problem", "ball", "loop"}, "simulate");
  CatchSimulationConfig c;
  const RobotDescription robot = experiments::robotFromConfig(document);
  if (!robot.workspace_sphere) {
    try {
      (void)robot.workspaceSphere();
    } catch (const InputError& error) {
      document.root().fail("robot", error.what());
    }
  }
  c.robot = robot;
  readLoop(document.section("loop"), c);  // first: whether the catch point moves
  readPathAndBall(document, robot, c);
  checkPlantSizes(document.section("loop"), c, c.q_init.size());
  readLoopProblem(document.section("problem"), c);
  if (std::string error; !c.loop.IsValid(&error)) document.section("loop").fail("", error);
  c.solver = document.root().optionalString("solver").value_or(c.solver);
  c.solver_options = experiments::solverOptionsFromConfig(document, c.solver);
  return c;
}

CatchSimulationConfig parseCatchSimulationConfig(const std::string& yaml_text, const std::string& source,
                                                 const std::string& base_dir) {
  return catchSimulationFromConfig(experiments::parseConfig(yaml_text, source, base_dir.empty() ? "." : base_dir));
}

CatchSimulationConfig loadCatchSimulationConfig(const std::string& path) {
  return catchSimulationFromConfig(experiments::loadConfig(path));
}

namespace experiments {

std::map<std::string, std::string> solverOptionsFromConfig(const ConfigDocument& document, const std::string& name) {
  std::map<std::string, std::string> options;
  if (const auto section = document.optionalSection(name)) {
    for (const std::string& key : section->keys()) options[key] = section->getString(key);
  }
  return options;
}

const std::vector<ConfigKey>& loopConfigKeys() {
  static const std::vector<ConfigKey> keys = {
      {"loop", "map", "required by simulate", "", "the online shrinking-horizon closed loop (control/closed_loop.hpp)"},
      {"loop.sample_time", "number", "0.004", "s", "controller sample time Ts (250 Hz)"},
      {"loop.termination_tolerance", "number", "1", "",
       "terminate when the first interval of a solution lasts less than this times Ts"},
      {"loop.averaging", "string", "count", "", "termination averaging: count (the report's) or duration"},
      {"loop.resolve", "string", "every_sample", "", "when to re-solve: every_sample or per_interval (the report's)"},
      {"loop.warm_start", "boolean", "true", "", "warm-start each solve from the previous solution"},
      {"loop.b_init_speed_slack", "number", "0.15", "",
       "a measured b_init up to this fraction above the speed bound is planned from the bound, not refused"},
      {"loop.estimator", "string", "continuous", "", "path estimator of s_now: continuous or discrete"},
      {"loop.estimator_gamma", "number", "0.001", "", "weight of the slope residual of the path estimator"},
      {"loop.search_half_width", "number", "0.05", "", "half width of the estimator's search about the last s"},
      {"loop.discrete_samples", "integer", "200", "", "samples of the discrete estimator"},
      {"loop.measured_slope", "boolean", "true", "", "interpolate the torque with the measured path slope"},
      {"loop.least_time_fallback", "boolean", "true", "",
       "a failed solve under T_catch is replaced by the verified least-time motion"},
      {"loop.actuation_delay_samples", "integer", "1", "samples",
       "from the measurement a command is computed from to the drives applying it"},
      {"loop.predictor", "string", "model", "",
       "delay compensation: model (the controller's model over the delay), linear (constant velocity) or none"},
      {"loop.arrival_margin", "number", "0", "s",
       "every solve plans to reach the catch configuration this long before T_catch (at most half the time left)"},
      {"loop.time_after_catch", "number", "0.2", "s", "simulated time after T_catch"},
      {"loop.catch_radius", "number", "0.02", "m", "a catch: the tool within this distance of the ball"},
      {"loop.rest_speed", "number", "0.1", "m/s", "a catch: the tool slower than this"},
      {"loop.plant", "map", "the controller's model", "", "the simulated robot"},
      {"loop.plant.mass_scale", "number", "1", "", "link masses against the controller's model"},
      {"loop.plant.inertia_scale", "number", "1", "", "link inertias against the controller's model"},
      {"loop.plant.viscous_friction_scale", "number", "1", "", "viscous friction Fv of the URDF, scaled"},
      {"loop.plant.coulomb_friction_scale", "number", "1", "", "Coulomb friction Fc of the URDF, scaled"},
      {"loop.plant.link_mass_scales", "list of numbers", "all 1", "",
       "per moving link (one per joint, > 0): its mass and rotational inertia scaled together, on top of mass_scale and inertia_scale"},
      {"loop.plant.integration_step", "number", "0.00025", "s", "RK4 step of the plant"},
      {"loop.plant.kp", "list of numbers", "10 effort_limit per rad", "N m/rad", "drive PD proportional gains"},
      {"loop.plant.kd", "list of numbers", "damping ratio 0.7", "N m s/rad", "drive PD derivative gains"},
      {"loop.plant.saturate", "boolean", "true", "", "clip the applied torque at the effort limits"},
      {"loop.plant.torque_limit_scales", "list of numbers", "all 1", "",
       "per joint (> 0): the drives clip at this times the effort limit; the controller and the energy keep the URDF's limits"},
      {"loop.plant.position_noise_std", "number", "0", "rad", "measurement noise of q"},
      {"loop.plant.velocity_noise_std", "number", "0", "rad/s", "measurement noise of qd"},
      {"loop.plant.seed", "integer", "1", "", "seed of the measurement noise"},
      {"loop.moving_catch_point", "map", "none (a fixed catch point)", "",
       "the catch point follows a ball estimate from noisy camera observations"},
      {"loop.moving_catch_point.camera_rate", "number", "100", "Hz", "camera frame rate"},
      {"loop.moving_catch_point.noise_std", "number", "0.005", "m", "observation noise per axis"},
      {"loop.moving_catch_point.seed", "integer", "1", "", "seed of the observation noise"},
      {"loop.moving_catch_point.min_observations", "integer", "3", "", "observations before the first plan, >= 3"},
      {"loop.moving_catch_point.regeneration_tolerance", "number", "0.01", "m",
       "a catch-point move beyond this regenerates the path"},
      {"loop.moving_catch_point.regeneration_min_time", "number", "0.1", "s", "no regeneration this close to T_catch"},
      {"loop.moving_catch_point.regeneration_reference", "string", "chord", "",
       "a regenerated quartic stays near: old_path (the old path's remainder, the report's) or chord (the straight line to the new catch configuration)"},
      {"loop.moving_catch_point.retime_target", "boolean", "true", "",
       "between regenerations T_catch follows each estimate: when its flight passes nearest the path's catch point"},
      {"loop.moving_catch_point.retime_window", "number", "0.05", "s",
       "half-width of that search about the last T_catch"},
  };
  return keys;
}

}  // namespace experiments

}  // namespace catchopt
