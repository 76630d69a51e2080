#pragma once
// A whole ball-catching run from a configuration file: the robot, the ball,
// the catch point (fixed, from the true flight; or moving, from a ball
// estimator fed by noisy 100 Hz camera observations), the mismatched plant,
// the controller options and the backend. Run by `catchopt simulate`.
//
// A plain struct: experiments reads it from a closed-loop configuration file
// (experiments/catch_simulation_config.hpp, layout in
// experiments/closed_loop.yaml).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "catchopt/control/closed_loop.hpp"
#include "catchopt/control/ball_estimator.hpp"
#include "catchopt/core/ball/ball_observations.hpp"
#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/plant/plant.hpp"
#include "catchopt/core/robot_description.hpp"

namespace catchopt {

struct CatchSimulationConfig {
  /// The robot (its model by RobotDescription::loadModel, armature and tool
  /// link applied); an empty urdf_path = the shipped IRB 120's URDF.
  RobotDescription robot;
  Eigen::VectorXd q_init;    ///< dim nq [rad]
  BallState ball;            ///< true ball state at t = 0
  BallParameters ball_parameters;
  CatchPointOptions catch_point;  ///< with the robot's workspace sphere
  /// Moving catch point: the target comes from the ball estimator.
  bool moving = false;
  BallObservationOptions observations;
  BallEstimatorOptions ball_estimator;
  int min_observations = 5;  ///< before the first plan (>= 2)
  ModelScaling plant_scaling;
  PlantOptions plant;
  ClosedLoopOptions loop;
  std::string solver = "ipopt";
  std::map<std::string, std::string> solver_options;  ///< applied by Solver::setOption
  Eigen::VectorXd dq_start, dq_end;  ///< path slopes (empty: straight line)
};

/// Runs the configured simulation. solver: nullptr to build config.solver
/// with config.solver_options; otherwise used as given. Throws InputError
/// if the ball cannot be caught at all (no catch point or no IK solution).
ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, Solver* solver = nullptr);

}  // namespace catchopt
