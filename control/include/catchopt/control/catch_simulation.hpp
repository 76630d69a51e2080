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
  int min_observations = 3;  ///< camera frames before the first plan (>= 3)
  ModelScaling plant_scaling;
  PlantOptions plant;
  ClosedLoopOptions loop;
  std::string solver = "ipopt";
  std::map<std::string, std::string> solver_options;  ///< applied by Solver::setOption
  Eigen::VectorXd dq_start, dq_end;  ///< path slopes of the cubic (empty: straight line)
  /// The first path, from q(0) = q_init; empty: the cubic from q_init to the
  /// catch configuration with dq_start, dq_end (ClosedLoopSetup::first_path).
  std::shared_ptr<const GeometricPath> first_path;
  /// The first path fixes its own end (waypoints, samples): the catch
  /// configuration is then q(1), the catch point the tool there, T_catch the
  /// time the true flight passes nearest it (fixed catch point; see
  /// simulateCatch). false: the path was made to end at the catch plan's
  /// q_catch (cubic, quartic, smooth).
  bool path_fixes_end = false;
  /// Set by a reader that found no catch on the true flight (no catch point
  /// or no IK solution): simulateCatch then returns the run as a result
  /// (caught and catchable false, the reason in the message) without a loop.
  std::string uncatchable_reason;
};

/// When the flight passes nearest point within [0, horizon], before it
/// reaches the ground: the time [s] and the distance [m]. Sampled every
/// search_step, refined by golden-section search to 1e-9 s.
struct NearestApproach {
  double t = 0.0;
  double distance = 0.0;
};
NearestApproach nearestApproach(const BallTrajectory& flight, const Eigen::Vector3d& point,
                                const CatchPointOptions& options);

/// The catch at the end q_end (dim nq) of a path that fixes its own end:
/// target.q_catch = q_end, target.position the tool point there (the flange
/// plus options.tool_offset along tool0's z, as toolState), target.t_catch
/// the flight's nearest approach to it; distance how near the ball passes.
struct PathEndCatch {
  CatchTarget target;
  double distance = 0.0;  ///< [m]
};
PathEndCatch pathEndCatch(const Model& model, const Eigen::VectorXd& q_end, const BallTrajectory& flight,
                          const CatchPointOptions& options);

/// Runs the configured simulation. solver: nullptr to build config.solver
/// with config.solver_options; otherwise used as given. The throw is first
/// classified (classifyCatchability, catchability.hpp) and the summary says
/// whether it was catchable. A throw without a catch point or IK solution
/// on its true flight is a result without a loop (caught: false, the reason
/// in the message); one that is infeasible under the robot's limits is run
/// all the same. A path that fixes its own end and that the ball never
/// passes within loop.catch_radius is run too (T_catch at the nearest
/// approach) and reported not caught, with the distance in the message.
/// Throws InputError only on a malformed config.
ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, Solver* solver = nullptr);

struct Catchability;
/// The same with the throw already classified (classifyCatchability on
/// config): a catch study classifies each throw once, with its own options,
/// and the run's summary then says what its record says.
ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, const Catchability& catchability,
                               Solver* solver = nullptr);

}  // namespace catchopt
