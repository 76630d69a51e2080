#pragma once
// Model and Data: the robot description and its preallocated workspace.
//
// Following Pinocchio's split (doc/a-features/b-model-data.md), a Model is an
// immutable description of a serial chain of revolute joints, and a Data holds
// every intermediate quantity the algorithms of dynamics.hpp need, sized once
// in its constructor so that the algorithms never allocate.
//
// Frames: body 0 is the fixed base; body i (1..nq) is the link moved by joint
// i. A body's frame is the frame of the joint that moves it (URDF convention:
// the child link frame coincides with the joint frame), so the joint axis is
// constant in it. Links attached by fixed joints are merged into the body
// they hang from (see urdf.hpp); each keeps its frame as a LinkFrame.
//
// Tool frame: the frame whose pose forward kinematics reports (toolPlacement,
// dynamics.hpp) and inverse kinematics targets. By default it is the URDF's
// last link, so a fixed flange or tool link after the last moving joint is
// kept as the fixed transform tool_placement in the last body's frame;
// setToolLink() chooses any other link of the chain (the robot YAML's
// `tool_link:`).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace catchopt {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Inertial parameters of one rigid body, in that body's frame.
struct BodyInertia {
  double mass = 0.0;                                         ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             ///< centre of mass [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< about the centre of mass, body axes [kg m^2]
};

/// Frame of one URDF link of the chain: its pose in the frame of the body it
/// belongs to (identity for a body's own link, the fixed joints' product for
/// a merged one).
struct LinkFrame {
  std::string name;
  int body = 0;  ///< 0 (base) .. nq
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
};

struct Model {
  int nq = 0;                             ///< number of revolute joints
  std::string name;                       ///< robot name (URDF <robot name>)
  std::string source;                     ///< file or label the model was read from
  std::vector<std::string> joint_names;   ///< dim nq
  std::vector<std::string> link_names;    ///< dim nq + 1: base, then the link moved by each joint

  Eigen::VectorXd position_lower;    ///< dim nq [rad]
  Eigen::VectorXd position_upper;    ///< dim nq [rad]
  Eigen::VectorXd velocity_limit;    ///< dim nq [rad/s]
  Eigen::VectorXd effort_limit;      ///< dim nq, the peak torque limits [Nm]
  Eigen::VectorXd coulomb_friction;  ///< dim nq, Fs [Nm] (URDF <dynamics friction>)
  Eigen::VectorXd viscous_friction;  ///< dim nq, Fv [Nm s/rad] (URDF <dynamics damping>)
  Eigen::VectorXd armature;          ///< dim nq, reflected motor inertia added to diag(M) [kg m^2]; default 0

  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< in the base frame [m/s^2]

  /// dim nq: pose of joint i's frame in the frame of body i - 1 (at q_i = 0).
  std::vector<Eigen::Isometry3d> joint_placements;
  /// dim nq: unit rotation axis of joint i, in its own frame.
  std::vector<Eigen::Vector3d> joint_axes;
  /// dim nq + 1: inertia of each body (index 0 is the base; it never moves).
  std::vector<BodyInertia> inertias;
  /// dim nq + 1: names of the links merged into each body by fixed joints.
  std::vector<std::vector<std::string>> merged_links;
  /// Every URDF link of the chain, root first, with its frame.
  std::vector<LinkFrame> link_frames;

  /// The tool frame (see above): link name, body and pose in that body.
  std::string tool_link;
  int tool_body = 0;
  Eigen::Isometry3d tool_placement = Eigen::Isometry3d::Identity();

  /// Sum of the masses of bodies 1..nq [kg].
  double movingMass() const;
  /// Index (0..nq) of the body called name (a merged link's name maps to the
  /// body it was merged into); throws InputError if there is none.
  int linkIndex(const std::string& link_name) const;
  /// Makes link_name's frame the tool frame; throws InputError naming the
  /// robot and listing its links when the chain has no such link.
  void setToolLink(const std::string& link_name);

};

/// Preallocated workspace of the algorithms in dynamics.hpp. Create one per
/// Model (and per thread); results land in the public members named by each
/// algorithm.
struct Data {
  explicit Data(const Model& model);

  // Results.
  Eigen::VectorXd tau;       ///< dim nq: rnea
  Eigen::VectorXd g;         ///< dim nq: computeGravity
  Eigen::VectorXd friction;  ///< dim nq: computeFriction
  Eigen::VectorXd qdd;       ///< dim nq: forwardDynamics
  Eigen::MatrixXd M;         ///< nq x nq: crba (upper and lower triangle, armature on the diagonal)
  Eigen::MatrixXd C;         ///< nq x nq: computeCoriolisMatrix

  /// dim nq + 1: body poses in the base frame after forwardKinematics.
  std::vector<Eigen::Isometry3d> placements;
  /// Tool frame pose in the base frame after forwardKinematics.
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();

  // Workspace (world-frame spatial quantities, [angular; linear] about the
  // base-frame origin, Featherstone's Plücker coordinates).
  std::vector<Vector6d> axes;           ///< dim nq + 1: motion subspace S_i of joint i
  std::vector<Vector6d> axes_rate;      ///< dim nq + 1: dS_i/dt = v_i x S_i
  std::vector<Vector6d> velocities;     ///< dim nq + 1: body spatial velocity
  std::vector<Vector6d> accelerations;  ///< dim nq + 1: body spatial acceleration
  std::vector<Vector6d> forces;         ///< dim nq + 1: body / subtree force
  std::vector<Matrix6d> inertias;       ///< dim nq + 1: body spatial inertia in the base frame
  std::vector<Matrix6d> composite;      ///< dim nq + 1: composite (subtree) inertia
  std::vector<Matrix6d> composite_gyro; ///< dim nq + 1: subtree sum of (v_i x*) I_i
  Eigen::VectorXd zero;                 ///< dim nq, zeros
  Eigen::VectorXd work;                 ///< dim nq, scratch
  Eigen::VectorXd work2;                ///< dim nq, scratch
  Eigen::VectorXd work3;                ///< dim nq, scratch
  Eigen::MatrixXd work_matrix;          ///< nq x nq, scratch
  Eigen::LLT<Eigen::MatrixXd> llt;      ///< factor of M in forwardDynamics
};

}  // namespace catchopt
