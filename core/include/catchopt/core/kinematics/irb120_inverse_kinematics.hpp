#pragma once
// Closed-form inverse kinematics for a 6R arm with the IRB 120's geometry,
// read from the Model (so it is checked against the URDF, not a second
// hard-coded copy of the robot):
//   joint 1 about base z, joints 2 and 3 about parallel y axes, joint 4 about
//   x, joint 5 about y, joint 6 about x; every joint frame parallel to the
//   base at q = 0; the wrist spherical (joints 5 and 6 offset along x only).
//
// Pieper's decoupling (Siciliano et al., "Robotics", 2009, sec. 2.12):
//  - wrist centre p_w = p_flange - d6 * x_flange (d6 = 0.072 m, the flange x
//    axis is joint 6's axis);
//  - q1 = atan2(p_wy, p_wx) or that + pi (two shoulder branches; undefined on
//    the base axis, where the current q1 is kept);
//  - q2, q3 from the planar two-link problem in the arm plane with link
//    lengths a2 = 0.27 m and the offset forearm |(0.302, 0.07)| (law of
//    cosines; elbow up / down);
//  - R_36 = (Rz(q1) Ry(q2 + q3))^T R is X-Y-X Euler angles (q4, q5, q6),
//    two wrist flips (q5 and -q5); at q5 = 0 only q4 + q6 is defined and the
//    current q4 is kept;
//  - every joint angle also with its +-2 pi multiples inside the limits
//    (for the IRB 120: q6 in +-400 deg gives up to three values).
// Each candidate is verified by forward kinematics; those outside the joint
// limits are dropped.

#include <Eigen/Core>

#include "catchopt/core/kinematics/inverse_kinematics.hpp"

namespace catchopt {

class Irb120InverseKinematics : public InverseKinematics {
 public:
  /// Throws InputError if the model does not have the geometry above.
  explicit Irb120InverseKinematics(const Model& model);

  /// True if the model has the geometry above; else why not in *reason.
  static bool applies(const Model& model, std::string* reason);

  std::string name() const override { return "irb120-closed-form"; }

  /// Geometry read from the model [m].
  double shoulderHeight() const { return shoulder_height_; }
  double wristOffset() const { return wrist_offset_; }

 protected:
  void solveImpl(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current, IkResult& result) const override;

 private:
  double shoulder_height_ = 0.0;       // joint 2 above the base (z)
  Eigen::Vector2d upper_arm_;          // joint 2 -> joint 3 in (z, x) of link 2
  Eigen::Vector2d forearm_;            // joint 3 -> wrist centre in (z, x) of link 3
  double wrist_offset_ = 0.0;          // wrist centre -> flange along x
};

}  // namespace catchopt
