#pragma once
// A scenario: robot, path, path-parameter problem and solver, the sections
// of a configuration document (config.hpp) that `catchopt solve`,
// `catchopt feasibility` and every sweep cell need (experiments/reference.yaml
// is the reference; docs/experiments.md has every key):
//
//   robot: irb120                  # a name in robots/, a robot YAML or a URDF
//   path:                          # path_config.hpp, docs/paths.md
//     kind: cubic                  # cubic | quartic | smooth | waypoints | samples
//     q_init: [6 numbers]          # rad
//     q_catch: [6 numbers]         # rad
//     tangent_factors: [0.5, 1.5]  # q'(0) = f0 (q_catch - q_init), q'(1) = f1 (...)
//     # or dq_start: [...] and dq_end: [...] given explicitly
//   problem:
//     N: 50
//     s_begin: 0
//     b_init: 2.5                  # 1/s^2
//     b_end: 0                     # or "free"
//     t_catch: 0.6                 # s; or "none", or "ball" (the ball's flight time)
//     objective: energy            # time | energy | time-energy
//     gamma: 1
//     torque_limits: peak          # peak | holding (the robot's set) | [nq numbers] (symmetric)
//     velocity_limits: true        # default; false: the report's torque-only problem
//     acceleration_limits: [...]   # optional, rad/s^2
//     sqrt_device: speed_variables # or floor
//     floor_epsilon: 1e-6
//     eliminate_acceleration: false
//     discretization: safe         # or midpoint (the report's collocation: torque limits at midpoints only)
//   ball: {...}                    # optional: q_catch and T_catch from a throw (ball_section.hpp)
//   solver: ipopt
//   ipopt: {key: value, ...}       # one section per backend, applied through
//   nlopt: {...}                   # Solver::setOption when that backend runs
//
// Other sections (loop, sweep) may be present: they are checked on load and
// not used here.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::experiments {

/// The named torque-limit rules of `torque_limits:`.
///  - "peak": the URDF's effort limits (irb120.md's peak proposal,
///    [100, 140, 45, 15, 17, 6.3] Nm).
///  - "holding": the robot's holding set, holding_torque_limits of its
///    description (robots/irb120/irb120.yaml: tau_max_j = max(H_j, 0.2 peak_j)
///    with H_j the largest gravity torque over the joint ranges with the 3 kg
///    rated payload at the flange, [DER]); refused for a robot without one.
///  - "custom": a list in the YAML file.

struct Scenario {
  std::string source;      ///< the YAML file
  RobotDescription robot;  ///< `robot:` (resolveRobot, robot_description.hpp)
  std::string robot_path;  ///< URDF file, robot.urdf_path
  PathConfig path;         ///< `path:` (path_config.hpp); q_catch set from the ball section if any
  /// The path's ends q(0), q(1) (every kind), and the cubic's q'(0), q'(1)
  /// (cubic and quartic kinds; empty otherwise).
  Eigen::VectorXd q_init, q_catch, dq_start, dq_end;
  PathParameterSettings settings;     ///< tau_min/tau_max filled per torque_limit_rule
  std::string torque_limit_rule = "peak";
  PathProblemOptions problem_options;
  std::optional<BallThrow> ball;  ///< set for a ball scenario
  std::string solver = "ipopt";
  /// Per backend section ("ipopt", "nlopt", "ceres", "reachability"): key -> value text.
  std::map<std::string, std::map<std::string, std::string>> solver_options;
};

/// The scenario of a document: needs path and problem (robot, solver and
/// ball optional). Throws InputError (one line, with the file and key path)
/// for anything malformed, unknown or missing.
Scenario scenarioFromConfig(const ConfigDocument& document);
/// loadConfig then scenarioFromConfig.
Scenario loadScenario(const std::string& yaml_path);
/// The same from text; relative paths are resolved against base_dir.
Scenario parseScenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir);

/// The robot a document names (`robot:`, default irb120), its relative path
/// from the document's folder.
RobotDescription robotFromConfig(const ConfigDocument& document);

/// The ConfigKey rows of `problem:`.
const std::vector<ConfigKey>& problemConfigKeys();

/// The keys of `problem:` that a solve and the closed loop read alike: the
/// objective and its weight, the model of the limits and the friction, and
/// how sqrt(b) enters. A key the section leaves out keeps the value given.
struct ProblemModelKeys {
  PathObjective objective = PathObjective::kTime;
  double gamma = 1.0;
  bool velocity_limits = true;
  Discretization discretization = Discretization::kSafe;
  Friction friction = Friction::kCoulombViscous;
  PathProblemOptions problem_options;
};
/// Reads them from a `problem:` node; throws InputError naming the key.
void readProblemModelKeys(const YamlReader& problem, ProblemModelKeys& keys);

/// The scenario's path (makePath of its path section, joint ranges checked
/// against model); the one-argument form loads the scenario's robot.
std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario, const Model& model);
std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario);

/// Applies the scenario's section for solver.name() through setOption.
void applySolverOptions(const Scenario& scenario, Solver& solver);

}  // namespace catchopt::experiments
