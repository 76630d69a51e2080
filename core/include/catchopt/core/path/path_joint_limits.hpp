#pragma once
// Joint limits along a path: does q_j(s) leave [position_lower_j,
// position_upper_j] of the robot anywhere on s in [0, 1]?
//
// Method (a local maximization, not a sampled test alone): the extremes of a
// C1 function q_j over [0, 1] lie at the ends or where q'_j = 0. The path is
// sampled on a uniform grid of Options::intervals cells; every sign change of
// q'_j between neighbouring grid points brackets a stationary point, located
// by Newton's method on q'_j = 0 (q''_j from the path) safeguarded by
// bisection, to |ds| <= 1e-13. The largest excess over the range among the
// grid points and these stationary points is reported. A cell whose q'_j
// has two zeros (no sign change) can hide an extremum; on a cell of width h
// the path differs from its chord by at most h^2/8 max|q''_j| (the linear
// interpolation bound), 1.25e-7 max|q''_j| rad for the default 1000 cells.

#include <optional>
#include <string>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

struct Model;

struct JointRangeExcursion {
  int joint = 0;      ///< 0-based joint index
  double s = 0.0;     ///< where the excess over the range is largest
  double q = 0.0;     ///< q_joint(s) [rad]
  double lower = 0.0; ///< the joint's range [rad]
  double upper = 0.0;
  double excess = 0.0;  ///< max(lower - q, q - upper) > tolerance [rad]
};

struct PathJointLimitOptions {
  /// Grid cells of the search (>= 1).
  int intervals = 1000;
  /// Excess over the range still accepted [rad] (rounding of a path whose
  /// points sit on a limit).
  double tolerance = 1e-9;
};

/// The worst excursion of path from model's joint ranges, or nullopt when the
/// path stays inside them. Throws InputError if path.dof() != model.nq or the
/// options are invalid.
std::optional<JointRangeExcursion> checkPathJointLimits(const GeometricPath& path, const Model& model,
                                                        const PathJointLimitOptions& options = {});

/// "the path leaves joint 3's range [-1.2, 1.4] rad at s = 0.42 (q = 1.52)",
/// joints counted from 1 as in the URDF's joint order.
std::string describeExcursion(const JointRangeExcursion& excursion);

}  // namespace catchopt
