#pragma once
// A scenario: robot, path, path-parameter problem and solver, read from one
// YAML file (experiments/reference.yaml is the reference). Used by
// `catchopt solve` and `catchopt feasibility`.
//
//   robot: default                 # or a robot description (robots/NAME/NAME.yaml) or a
//                                  # bare URDF, relative to the YAML file (resolveRobot)
//   path:
//     type: cubic                  # Hermite cubic: q(0), q(1), q'(0), q'(1)
//     q_init: [6 numbers]          # rad
//     q_catch: [6 numbers]         # rad
//     tangent_factors: [0.5, 1.5]  # q'(0) = f0 (q_catch - q_init), q'(1) = f1 (...)
//     # or dq_start: [...] and dq_end: [...] given explicitly
//   problem:
//     N: 50
//     s_begin: 0
//     b_init: 2.5                  # 1/s^2
//     b_end: 0                     # or "free"
//     t_catch: 0.6                 # s; or "none"
//     objective: energy            # time | energy | time-energy
//     gamma: 1
//     torque_limits: peak          # peak | holding (the robot's set) | [6 numbers] (symmetric)
//     velocity_limits: true        # default; false: the report's torque-only problem
//     acceleration_limits: [...]   # optional, rad/s^2
//     sqrt_device: speed_variables # or floor
//     floor_epsilon: 1e-6
//     eliminate_acceleration: false
//   ball:                          # optional: q_catch and T_catch from a throw
//     position: [2, 0, 0]          # m, at t = 0 (base frame)
//     velocity: [-3.15, 0, 2.86]   # m/s
//     # or random_seed: 7          # a random catchable throw (scenario_ball.cpp)
//     workspace_radius: 0.58       # m; default: the robot's workspace_sphere
//     tool_offset: 0               # m along tool0's z axis
//   (with ball:, path.q_catch is left out, and problem.t_catch may be "ball":
//   the time from the throw to the catch point)
//   solver: ipopt
//   ipopt: {key: value, ...}       # one section per backend, applied through
//   nlopt: {...}                   # Solver::setOption when that backend runs
//   ceres: {...}
//   reachability: {...}
//
// Every map is read strictly: an unknown key is refused with its path.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/robot_description.hpp"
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

/// The throw a ball scenario was made from, and what the catch-point
/// heuristic and the inverse kinematics made of it.
struct BallThrow {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< at t = 0 [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< at t = 0 [m/s]
  std::optional<int> random_seed;  ///< set when the throw was drawn at random
  int draws = 1;                   ///< throws drawn until one was catchable
  Eigen::Vector3d catch_point = Eigen::Vector3d::Zero();
  double t_catch = 0.0;  ///< flight time to the catch point [s]
};

struct Scenario {
  std::string source;      ///< the YAML file
  RobotDescription robot;  ///< `robot:` (resolveRobot, robot_description.hpp)
  std::string robot_path;  ///< URDF file, robot.urdf_path
  Eigen::VectorXd q_init, q_catch, dq_start, dq_end;  ///< the cubic path's four conditions per joint
  PathParameterSettings settings;     ///< tau_min/tau_max filled per torque_limit_rule
  std::string torque_limit_rule = "peak";
  PathProblemOptions problem_options;
  std::optional<BallThrow> ball;  ///< set for a ball scenario
  std::string solver = "ipopt";
  /// Per backend section ("ipopt", "nlopt", "ceres", "reachability"): key -> value text.
  std::map<std::string, std::map<std::string, std::string>> solver_options;
};

/// Reads and checks a scenario file. Throws InputError (one line, with the
/// file and key path) for anything malformed or unknown.
Scenario loadScenario(const std::string& yaml_path);
/// The same from text; relative robot paths are resolved against base_dir.
Scenario parseScenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir);

/// The scenario's path (a CubicPath).
std::unique_ptr<GeometricPath> makeScenarioPath(const Scenario& scenario);

/// Applies the scenario's section for solver.name() through setOption.
void applySolverOptions(const Scenario& scenario, Solver& solver);

}  // namespace catchopt::experiments
