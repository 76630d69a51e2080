// Strict reading of the closed-loop configuration (catch_simulation_config.hpp).
#include "catchopt/experiments/catch_simulation_config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt {

namespace {
using experiments::YamlReader;

Eigen::VectorXd vectorOf(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Eigen::Vector3d vector3(const YamlReader& node, const std::string& key) {
  const std::vector<double> v = node.getDoubles(key);
  if (v.size() != 3) node.fail(key, "expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

template <class T>
void checkValid(const YamlReader& node, const std::string& key, const T& options) {
  std::string error;
  if (!options.IsValid(&error)) node.fail(key, error);
}

void readPlant(const YamlReader& node, CatchSimulationConfig& c) {
  node.rejectUnknownKeys({"mass_scale", "inertia_scale", "viscous_friction_scale", "coulomb_friction_scale",
                          "integration_step", "kp", "kd", "saturate", "position_noise_std", "velocity_noise_std",
                          "seed"});
  auto& s = c.plant_scaling;
  s.mass_scale = node.optionalDouble("mass_scale").value_or(s.mass_scale);
  s.inertia_scale = node.optionalDouble("inertia_scale").value_or(s.inertia_scale);
  s.viscous_friction_scale = node.optionalDouble("viscous_friction_scale").value_or(s.viscous_friction_scale);
  s.coulomb_friction_scale = node.optionalDouble("coulomb_friction_scale").value_or(s.coulomb_friction_scale);
  checkValid(node, "mass_scale", s);
  auto& p = c.plant;
  p.integration_step = node.optionalDouble("integration_step").value_or(p.integration_step);
  if (auto kp = node.optionalDoubles("kp")) p.kp = vectorOf(*kp);
  if (auto kd = node.optionalDoubles("kd")) p.kd = vectorOf(*kd);
  p.saturate = node.optionalBool("saturate").value_or(p.saturate);
  p.position_noise_std = node.optionalDouble("position_noise_std").value_or(p.position_noise_std);
  p.velocity_noise_std = node.optionalDouble("velocity_noise_std").value_or(p.velocity_noise_std);
  if (auto seed = node.optionalInt("seed")) {
    if (*seed < 0) node.fail("seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(*seed);
  }
  checkValid(node, "integration_step", p);
}

void readController(const YamlReader& node, CatchSimulationConfig& c) {
  node.rejectUnknownKeys({"sample_time", "num_points", "objective", "gamma", "time_constraint", "first_b_init",
                          "termination_tolerance", "averaging", "resolve", "warm_start", "estimator",
                          "estimator_gamma", "search_half_width", "discrete_samples", "measured_slope",
                          "sqrt_device", "time_after_catch", "catch_radius", "rest_speed",
                          "velocity_limits", "b_init_speed_slack"});
  auto& o = c.loop;
  o.sample_time = node.optionalDouble("sample_time").value_or(o.sample_time);
  o.num_points = node.optionalInt("num_points").value_or(o.num_points);
  if (auto name = node.optionalString("objective")) {
    auto objective = pathObjectiveFromString(*name);
    if (!objective) node.fail("objective", "expected time, energy or time-energy, got '" + *name + "'");
    o.objective = *objective;
  }
  o.gamma = node.optionalDouble("gamma").value_or(o.gamma);
  o.time_constraint = node.optionalBool("time_constraint").value_or(o.time_constraint);
  o.velocity_limits = node.optionalBool("velocity_limits").value_or(o.velocity_limits);
  o.b_init_speed_slack = node.optionalDouble("b_init_speed_slack").value_or(o.b_init_speed_slack);
  if (auto b = node.optionalDouble("first_b_init")) o.first_b_init = *b;
  o.termination_tolerance = node.optionalDouble("termination_tolerance").value_or(o.termination_tolerance);
  if (auto name = node.optionalString("averaging")) {
    const auto averaging = parseEnum<TerminationAveraging>(*name);
    if (!averaging) node.fail("averaging", "expected " + enumNameList<TerminationAveraging>() + ", got '" + *name + "'");
    o.averaging = *averaging;
  }
  if (auto name = node.optionalString("resolve")) {
    const auto resolve = parseEnum<ResolvePolicy>(*name);
    if (!resolve) node.fail("resolve", "expected " + enumNameList<ResolvePolicy>() + ", got '" + *name + "'");
    o.resolve = *resolve;
  }
  o.warm_start = node.optionalBool("warm_start").value_or(o.warm_start);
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
  if (auto name = node.optionalString("sqrt_device")) {
    auto device = sqrtDeviceFromString(*name);
    if (!device) node.fail("sqrt_device", "expected speed_variables or floor, got '" + *name + "'");
    o.problem.device = *device;
  }
  o.time_after_catch = node.optionalDouble("time_after_catch").value_or(o.time_after_catch);
  o.catch_radius = node.optionalDouble("catch_radius").value_or(o.catch_radius);
  o.rest_speed = node.optionalDouble("rest_speed").value_or(o.rest_speed);
}

}  // namespace

CatchSimulationConfig parseCatchSimulationConfig(const std::string& yaml_text, const std::string& source) {
  return [&] {
    const YamlReader root = YamlReader::fromString(yaml_text, source);
    root.rejectUnknownKeys({"robot", "q_init", "dq_start", "dq_end", "ball", "catch_point", "moving_catch_point",
                            "plant", "controller", "solver"});
    CatchSimulationConfig c;
    const RobotDescription robot = experiments::resolveRobot(root.optionalString("robot").value_or("default"), "");
    if (!robot.workspace_sphere) root.fail("robot", "robot '" + robot.name + "' defines no workspace sphere");
    c.robot = robot.urdf_path;
    c.catch_point = robot.catchPointOptions();
    c.q_init = vectorOf(root.getDoubles("q_init"));
    if (auto v = root.optionalDoubles("dq_start")) c.dq_start = vectorOf(*v);
    if (auto v = root.optionalDoubles("dq_end")) c.dq_end = vectorOf(*v);

    const YamlReader ball = root.child("ball");
    ball.rejectUnknownKeys({"position", "velocity", "drag"});
    c.ball.t = 0.0;
    c.ball.position = vector3(ball, "position");
    c.ball.velocity = vector3(ball, "velocity");
    c.ball_parameters.drag_enabled = ball.optionalBool("drag").value_or(false);

    if (auto cp = root.optionalChild("catch_point")) {
      cp->rejectUnknownKeys({"workspace_radius", "tool_offset", "ground_height"});
      c.catch_point.workspace_radius = cp->optionalDouble("workspace_radius").value_or(c.catch_point.workspace_radius);
      c.catch_point.tool_offset = cp->optionalDouble("tool_offset").value_or(c.catch_point.tool_offset);
      c.catch_point.ground_height = cp->optionalDouble("ground_height").value_or(c.catch_point.ground_height);
      checkValid(*cp, "tool_offset", c.catch_point);
    }
    c.loop.tool_offset = c.catch_point.tool_offset;

    if (auto mv = root.optionalChild("moving_catch_point")) {
      mv->rejectUnknownKeys({"camera_rate", "noise_std", "seed", "min_observations", "regeneration_tolerance",
                             "regeneration_min_time"});
      c.moving = true;
      c.observations.rate = mv->optionalDouble("camera_rate").value_or(c.observations.rate);
      c.observations.noise_std = mv->optionalDouble("noise_std").value_or(c.observations.noise_std);
      if (auto seed = mv->optionalInt("seed")) {
        if (*seed < 0) mv->fail("seed", "must be >= 0");
        c.observations.seed = static_cast<std::uint64_t>(*seed);
      }
      checkValid(*mv, "camera_rate", c.observations);
      c.ball_estimator.noise_std = c.observations.noise_std;
      c.min_observations = mv->optionalInt("min_observations").value_or(c.min_observations);
      if (c.min_observations < 3) mv->fail("min_observations", "must be >= 3");
      c.loop.regeneration_tolerance = mv->optionalDouble("regeneration_tolerance").value_or(c.loop.regeneration_tolerance);
      c.loop.regeneration_min_time = mv->optionalDouble("regeneration_min_time").value_or(c.loop.regeneration_min_time);
      c.loop.camera_period = 1.0 / c.observations.rate;
    }
    if (auto plant = root.optionalChild("plant")) readPlant(*plant, c);
    if (auto controller = root.optionalChild("controller")) readController(*controller, c);
    std::string error;
    if (!c.loop.IsValid(&error)) throw InputError(source + ": controller: " + error);

    if (auto solver = root.optionalChild("solver")) {
      solver->rejectUnknownKeys({"name", "options"});
      c.solver = solver->optionalString("name").value_or(c.solver);
      if (auto options = solver->optionalChild("options"))
        for (const std::string& key : options->keys()) c.solver_options[key] = options->getString(key);
    }
    return c;
  }();
}

CatchSimulationConfig loadCatchSimulationConfig(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot read");
  std::stringstream text;
  text << file.rdbuf();
  return parseCatchSimulationConfig(text.str(), path);
}

}  // namespace catchopt
