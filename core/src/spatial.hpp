#pragma once
// Spatial (Plücker) vector algebra, [angular; linear], in fixed-size Eigen
// types so that nothing allocates (Featherstone 2008, ch. 2).
// Written out here because Eigen has no spatial algebra and these few
// operators do not justify another dependency.

#include <Eigen/Core>

#include "catchopt/core/model.hpp"

namespace catchopt::detail {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// v x m u (motion cross product, Featherstone eq. 2.31).
inline Vector6d crossMotion(const Vector6d& v, const Vector6d& u) {
  Vector6d r;
  r.head<3>() = v.head<3>().cross(u.head<3>());
  r.tail<3>() = v.head<3>().cross(u.tail<3>()) + v.tail<3>().cross(u.head<3>());
  return r;
}

/// v x* f (force cross product, Featherstone eq. 2.32).
inline Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d r;
  r.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  r.tail<3>() = v.head<3>().cross(f.tail<3>());
  return r;
}

/// The 6 x 6 matrix of v x*.
inline Matrix6d crossForceMatrix(const Vector6d& v) {
  Matrix6d m = Matrix6d::Zero();
  const Eigen::Matrix3d w = skew(v.head<3>());
  m.topLeftCorner<3, 3>() = w;
  m.topRightCorner<3, 3>() = skew(v.tail<3>());
  m.bottomRightCorner<3, 3>() = w;
  return m;
}

/// Spatial inertia about the frame origin of a body of mass m with centre of
/// mass c and rotational inertia Ic about c, all in that frame
/// (Featherstone eq. 2.63).
inline Matrix6d spatialInertia(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
  const Eigen::Matrix3d cx = skew(c);
  Matrix6d I;
  I.topLeftCorner<3, 3>() = Ic - mass * cx * cx;
  I.topRightCorner<3, 3>() = mass * cx;
  I.bottomLeftCorner<3, 3>() = -mass * cx;
  I.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace catchopt::detail
