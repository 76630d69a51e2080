#pragma once
// The viscous friction term fv(s) sqrt(b(s)) of the torque (fv = Fv q',
// path_dynamics.hpp) as linear bounds in b, so that the torque rows stay
// linear in (a_i, b_i, b_{i+1}) (constraint/joint_torque.hpp).
//
// sqrt is concave, so around a reference x_r > 0
//   tangent   U(x) = sqrt(x_r) + (x - x_r) / (2 sqrt(x_r))  >= sqrt(x)  for every x >= 0,
//   chords    L(x) = min(x / sqrt(x_r), sqrt(x_r) + (x - x_r) / (sqrt(x_hi) + sqrt(x_r)))
//                                                           <= sqrt(x)  on [0, x_hi],
// both exact at x_r. An upper torque limit needs an upper bound of
// f sqrt(x): f U for f >= 0, f L for f < 0; a lower limit the reverse. The
// chords are a minimum of two affine pieces, so "f L + rest >= limit" (or
// <= with f < 0) is the two linear rows of its pieces; the tangent side gets
// one row (its second row slot has no finite side). The chords need
// x <= x_hi: the torque kind bounds b_i <= viscous_trust_upper_i
// (setViscousReference) as a point bound. Each step is conservative (the
// exact torque is within the limits wherever the rows are), and exact at the
// reference, so sequential convex programming (Debrouwere et al. 2013;
// solvers/sequential_convex.hpp) converges to a point that satisfies the
// exact rows.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

/// One affine piece offset + slope x.
struct AffinePiece {
  double offset = 0.0, slope = 0.0;
  double operator()(double x) const { return offset + slope * x; }
};

/// The bound of f sqrt(x) on one side: `count` pieces (1: the tangent, 2: the
/// chords), each already multiplied by f. upper: an upper bound (every piece
/// must be <= the limit); else a lower bound (every piece >= the limit).
struct ViscousBound {
  std::array<AffinePiece, 2> pieces{};
  int count = 1;
};

/// The reference is raised to this fraction of x_hi (a tangent or chord at
/// x_r = 0 would be vertical).
inline constexpr double kViscousReferenceFloor = 1e-6;
/// The trust region's factor on the reference: b_i <= 4 b_ref_i (twice the
/// path speed), and at least the largest reference b (or 1 / s^2).
inline constexpr double kViscousTrustFactor = 4.0;

/// f sqrt(x) bounded on the side `upper` around x_ref, valid on [0, x_hi]
/// (x_hi >= x_ref; the tangent is valid everywhere). x_hi >= kInfinity: the
/// second chord is flat, sqrt(x_r), valid for every x >= 0 (the builder's
/// data before any reference is set).
ViscousBound viscousBound(double f, bool upper, double x_ref, double x_hi);

/// Sets data.viscous_reference = b_ref (dim N, >= 0; b_0 and a fixed b_end
/// replaced by their fixed values) and data.viscous_trust_upper_i =
/// max(kViscousTrustFactor b_ref_i, max(1, max_k b_ref_k)), at least the
/// fixed values. No-op for kCoulomb data. Allocates nothing once sized.
void setViscousReference(PathParameterData& data, const Eigen::Ref<const Eigen::VectorXd>& b_ref);

/// The exact torque of joint j at grid point or dense sample: m a + c b + g + fv sqrt(b).
inline double viscousTerm(double fv, double b) { return fv * std::sqrt(std::max(b, 0.0)); }

}  // namespace catchopt
