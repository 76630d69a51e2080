#pragma once
// The `ball:` section: a throw (given, or drawn at random with a seed), the
// flight model and the catch-point options, resolved by the report's
// catch-point heuristic and the inverse kinematics into the catch point,
// q_catch and T_catch. Read by solve, feasibility, path, simulate and
// catch-point alike.
//
//   ball:
//     position: [2, 0, 0]          # m, at t = 0 (base frame)
//     velocity: [-3.15, 0, 2.86]   # m/s
//     # or random_seed: 7          # a random catchable throw (ball_section.cpp)
//     drag: false                  # quadratic air drag in the flight model
//     workspace_radius: 0.58       # m; default: the robot's workspace_sphere
//     tool_offset: 0               # m along tool0's z axis
//     ground_height: 0             # m, the floor the ball must not reach first

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "catchopt/core/ball/ball_flight.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/experiments/config_schema.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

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

/// A read and resolved ball section.
struct BallSection {
  BallThrow flight;
  BallParameters parameters;      ///< drag on or off
  CatchPointOptions catch_point;  ///< the robot's workspace sphere with the section's overrides
  CatchPlan plan;                 ///< from q_init at t = 0 on the true flight
};

/// Reads `ball:` and plans the catch from q_init (dim of the robot's URDF).
/// Throws InputError naming the key when the throw is malformed or, with
/// require_catchable, not catchable by the heuristic (a path that fixes its
/// own end is caught where it ends, not where the heuristic says), or when
/// the robot defines no workspace sphere.
BallSection readBallSection(const YamlReader& ball, const RobotDescription& robot, const Eigen::VectorXd& q_init,
                            bool require_catchable = true);

/// The ConfigKey rows of `ball:`.
const std::vector<ConfigKey>& ballConfigKeys();

}  // namespace catchopt::experiments
