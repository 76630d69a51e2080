#pragma once
// KnotSplinePath: a C2 cubic interpolating spline per joint through N points
// at given, strictly increasing knots 0 = s_0 < s_1 < ... < s_{N-1} = 1
// (SplinePath is the special case of uniform knots). The base of the
// waypoint and sampled paths (waypoint_path.hpp, sampled_path.hpp).
//
// On [s_k, s_{k+1}], h_k = s_{k+1} - s_k, with M_k = q''(s_k):
//   q(s) = M_k (s_{k+1} - s)^3 / (6 h_k) + M_{k+1} (s - s_k)^3 / (6 h_k)
//        + (Q_k / h_k - M_k h_k / 6) (s_{k+1} - s) + (Q_{k+1} / h_k - M_{k+1} h_k / 6) (s - s_k),
// and continuity of q' at the interior knots gives de Boor's tridiagonal
// system ("A Practical Guide to Splines", ch. IV, eq. (9) in M form)
//   h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1}
//     = 6 ((Q_{k+1} - Q_k) / h_k - (Q_k - Q_{k-1}) / h_{k-1}),  k = 1..N-2,
// closed by one end condition per end (SplineEndCondition):
//   natural   M_0 = 0;
//   clamped   2 h_0 M_0 + h_0 M_1 = 6 ((Q_1 - Q_0) / h_0 - q'(0));
//   not-a-knot M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1 (q''' continuous at
//             s_1), substituted into row 1 so the system stays tridiagonal
//             (and strictly diagonally dominant), M_0 recovered afterwards;
// and the mirror images at s = 1. Solved by the Thomas algorithm in O(N) for
// all joints at once. Evaluation locates the piece by binary search and
// does not allocate.

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/path/spline_path.hpp"

namespace catchopt {

/// One end's condition; slope (dim n) is used by kClamped only.
struct SplineEnd {
  SplineEndCondition condition = SplineEndCondition::kNatural;
  Eigen::VectorXd slope;

  static SplineEnd natural() { return {}; }
  static SplineEnd clamped(const Eigen::VectorXd& dq) { return {SplineEndCondition::kClamped, dq}; }
  static SplineEnd notAKnot() { return {SplineEndCondition::kNotAKnot, {}}; }
};

class KnotSplinePath : public GeometricPath {
 public:
  /// knots: dim N (N >= 2; >= 4 with a not-a-knot end), strictly increasing
  /// from 0 to 1 (ends within 1e-12, then set exactly); points: N x n, row k
  /// = q(s_k). Throws InputError (one line, naming the knot or point) on
  /// wrong sizes, non-finite values or non-increasing knots.
  KnotSplinePath(const Eigen::VectorXd& knots, const Eigen::MatrixXd& points, const SplineEnd& start = {},
                 const SplineEnd& end = {});

  int dof() const override { return static_cast<int>(points_.cols()); }
  int numPoints() const { return static_cast<int>(points_.rows()); }
  const Eigen::VectorXd& knots() const { return knots_; }
  const Eigen::MatrixXd& points() const { return points_; }
  /// N x n: q'' at the knots.
  const Eigen::MatrixXd& secondDerivatives() const { return second_derivatives_; }

 protected:
  void evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                    Eigen::Ref<Eigen::VectorXd> ddq) const override;

 private:
  void solveSecondDerivatives(const SplineEnd& start, const SplineEnd& end);

  Eigen::VectorXd knots_;              // N
  Eigen::MatrixXd points_;             // N x n
  Eigen::MatrixXd second_derivatives_; // N x n
};

}  // namespace catchopt
