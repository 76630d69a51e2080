#pragma once
// Joint torque limits, in the data's Discretization.
//
// kMidpoint (the report's collocation): one row per joint and interval,
//   tau_min <= m_{i+1/2} a_i + c_{i+1/2} (b_i + b_{i+1})/2 + g_{i+1/2} <= tau_max,
// (A_a, A_b0, A_b1, offset) = (m, c/2, c/2, g). Nothing bounds tau between
// the midpoints.
//
// kSafe: the limits hold on the whole interval as the problem interpolates
// it (b linear in s, a_i constant, so tau(s) = m(s) a_i + c(s) b(s) + g(s)).
// For f on an interval of length h, f - (its chord) vanishes at both ends, so
//   f(s) <= max(f(s_i), f(s_{i+1})) + h^2/8 max|f''|
// (and >= min(...) - the same). With b' = 2a,
//   tau'' = (m'' + 4 c') a + c'' b + g'',
//   |tau''| <= A |a| + B max(b_i, b_{i+1}) + G
// (A, B, G: data.torque_curvature_a/_b/_g), and max(b_i, b_{i+1}) =
// (b_i + b_{i+1})/2 + ds |a| on the dynamics b_{i+1} - b_i = 2 a ds. A Coulomb
// step Fs sgn(q') inside the interval adds data.torque_jump = 2 |Fs|. The margin
//   mu = ds^2/8 [(A + B ds) |a| + B (b_i + b_{i+1})/2 + G] + jump
// is convex in a; imposing
//   tau_j(s_e; a_i, b_e) + sigma K a_i + B' (b_i + b_{i+1}) + G' <= tau_max,
//   tau_j(s_e; a_i, b_e) - sigma K a_i - B' (b_i + b_{i+1}) - G' >= tau_min
// for both ends e in {i, i+1} and both signs sigma = +-1 (K = ds^2/8 (A + B ds),
// B' = ds^2/16 B, G' = ds^2/8 G + jump) holds iff the |a| form does. So the
// safe scheme is 8 LINEAR one-sided rows per joint and interval in
// (a_i, b_i, b_{i+1}): every NLP backend, the reachability oracle and the
// verifier read it through intervalRows(). It is conservative by O(ds^2).
//
// Viscous friction (data.friction == kCoulombViscous, viscous_friction.hpp):
// the torque gains fv(s) sqrt(b(s)). kMidpoint: the rows carry the linear
// bound of fv_mid sqrt(b_mid) on the side of each limit (4 rows per joint:
// two pieces per side, the tangent side's second without a finite side).
// kSafe: the affine part is bounded as above and the viscous part by its
// extreme over the interval, fv_hi sqrt(max(b_i, b_{i+1})) (fv_hi >= 0) or
// fv_hi sqrt(min(b_i, b_{i+1})) (fv_hi < 0) on the upper side, likewise with
// fv_lo below; max / min b = (b_i + b_{i+1})/2 +- ds |a| enter through the
// same sigma rows (16 per joint). This keeps the O(ds) variation of the
// viscous term inside the margin. The chords need b_i <= viscous_trust_upper_i:
// tightenPointBound() imposes it. intervalViolation() evaluates the exact
// sqrt, not the bound.
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class JointTorqueConstraint final : public PathConstraint {
 public:
  /// Rows per joint and interval in the safe scheme (2 ends x 2 signs x 2 sides).
  static constexpr int kSafeRowsPerJoint = 8;

  std::string_view name() const override { return "torque"; }
  int rowsPerInterval(const PathParameterData& data) const override;
  std::string invalidReason(const PathParameterData& data) const override;
  void intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const override;
  /// With viscous friction: b_i <= data.viscous_trust_upper_i (the chords' range).
  bool boundsPoints(const PathParameterData& data) const override { return data.hasViscousFriction(); }
  void tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const override;
  /// kMidpoint: tau from m a + c (b_i + b_{i+1})/2 + g; kSafe: the end
  /// torques widened by the margin; relative to max(|tau_min_j|, |tau_max_j|).
  ConstraintViolation intervalViolation(const PathParameterData& data, int i, double a, double b0,
                                        double b1) const override;
  double verificationTolerance(const VerificationTolerances& tolerances) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
  bool reportsAbsoluteViolation() const override { return true; }
};

/// The safe scheme's margin mu (the file comment) of joint j on interval i
/// at (a, b_i, b_{i+1}): |tau_j(s) - chord(s)| <= mu on [s_i, s_{i+1}].
/// Needs data.discretization == kSafe's curvature bounds.
double safeTorqueMargin(const PathParameterData& data, int i, int j, double a, double b0, double b1);

}  // namespace catchopt
