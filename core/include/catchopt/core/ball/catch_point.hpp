#pragma once
// Catch point by the report's heuristic ("Catch Point Determination"):
//
//  1. C: the first point, from now on, where the predicted flight enters the
//     workspace, a sphere about the shoulder of radius the reach to the wrist
//     centre (the robot's workspace_sphere in robots/<name>/<name>.yaml;
//     RobotDescription::catchPointOptions()).
//  2. The flight is linearised at C: x(t) = x_C + v_C t, t measured from C.
//  3. N: the point of that line nearest the current end-effector position,
//       t_N = v_C . (x_ee - x_C) / |v_C|^2.
//  4. The catch point is the point of the real predicted flight at t_C + t_N.
//
// t_N is clamped to [0, t_X - t_C], where t_X is the first time after C at
// which the flight leaves the sphere or reaches the ground: a nearest point
// before C (the ball flies away from the arm) gives the catch at C itself, one
// after the exit the catch at the exit point, so the catch point is always a
// point of the flight inside the (closed) sphere and above the ground.
// If the ball is inside the sphere already at t_now, C is the ball's current
// position.
//
// The catching tool faces the ball: tool0's z axis is -v/|v| at the catch
// point; the roll about it keeps tool0's x axis as close as possible to the
// current one (the current x axis projected onto the plane normal to z; the
// current y axis if x is parallel to z). The tool tip lies tool_offset along
// tool0's z from the flange, so the IK target is the flange pose
// T_flange = T_tool0 * Ry(pi/2)^-1 shifted back by tool_offset along z.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "catchopt/core/ball/ball_flight.hpp"

namespace catchopt {

struct CatchPointOptions {
  /// Centre of the workspace sphere [m], base frame: the robot's shoulder.
  /// A robot figure: set from its description (RobotDescription::catchPointOptions()).
  Eigen::Vector3d workspace_centre = Eigen::Vector3d::Zero();
  /// Radius of the workspace sphere [m], the reach to the wrist centre; 0
  /// (invalid) until set from the robot's description.
  double workspace_radius = 0.0;
  /// Height of the ground plane [m]; a flight that reaches it ends there.
  double ground_height = 0.0;
  /// Distance of the tool tip from the flange along tool0's z axis [m].
  double tool_offset = 0.0;
  /// How far ahead of t_now the flight is searched [s].
  double horizon = 5.0;
  /// Step of the entry/exit search [s]; crossings are then bisected to 1e-12 s.
  double search_step = 1e-3;

  bool IsValid(std::string* error) const;
};

/// Where and when to catch, and in which pose.
struct CatchPoint {
  bool catchable = false;
  std::string reason;  ///< why not catchable ("" if catchable)

  double t_entry = 0.0;                                      ///< absolute time of C [s]
  Eigen::Vector3d entry_point = Eigen::Vector3d::Zero();     ///< x_C
  Eigen::Vector3d entry_velocity = Eigen::Vector3d::Zero();  ///< v_C (the linearisation)
  double t_exit = 0.0;     ///< leaves the sphere or reaches the ground [s]
  bool exit_by_ground = false;

  double t_nearest = 0.0;   ///< t_N from the formula, relative to t_entry, before clamping
  double t_offset = 0.0;    ///< t_N after clamping to [0, t_exit - t_entry]
  bool clamped = false;
  double t_catch = 0.0;        ///< absolute flight time of the catch [s]
  double time_remaining = 0.0; ///< t_catch - t_now [s]
  Eigen::Vector3d catch_point = Eigen::Vector3d::Zero();     ///< ball position at t_catch
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();   ///< ball velocity at t_catch

  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();    ///< tool0 frame, tip at the catch point offset
  Eigen::Isometry3d flange_pose = Eigen::Isometry3d::Identity();  ///< the IK target (last link frame)
};

/// The pose of ROS's tool0 frame for a flange (last link) pose: the flange
/// rotated by rpy (0, pi/2, 0), so that tool0's z axis is the flange's x.
Eigen::Isometry3d toolFromFlange(const Eigen::Isometry3d& flange);
Eigen::Isometry3d flangeFromTool(const Eigen::Isometry3d& tool);

/// The heuristic above for the predicted flight, at time t_now, with the arm's
/// current flange pose. Not catchable (with a reason) when the flight never
/// enters the sphere within the horizon or reaches the ground first.
/// Throws InputError on invalid options, non-finite input, or a ball at rest.
CatchPoint computeCatchPoint(const BallTrajectory& flight, double t_now, const Eigen::Isometry3d& current_flange,
                             const CatchPointOptions& options);

}  // namespace catchopt
