#pragma once
// SplinePath: a C2 cubic interpolating spline per joint through N points at
// uniform knots s_k = k / (N - 1), for a discretised path such as the result
// of the path-smoothing problem (problems/path_smoothing.hpp): q, q' and q''
// are continuous, as the path dynamics (path_dynamics.hpp) need.
//
// End conditions: natural (q''(0) = q''(1) = 0, the default: no end slopes
// have to be invented for a point path) or clamped (given q'(0), q'(1)). The
// second derivatives at the knots come from the tridiagonal system of
// de Boor, "A Practical Guide to Splines", ch. IV, solved by the Thomas
// algorithm in O(N) for all joints at once; written here because Eigen's
// unsupported Splines module interpolates with a dense solve and offers
// neither natural nor clamped end conditions.

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

/// End conditions of the C2 cubic splines (SplinePath, KnotSplinePath).
///  - kNatural: q'' = 0 at the end;
///  - kClamped: q' given at the end;
///  - kNotAKnot: q''' continuous across the second (or second-to-last)
///    knot, i.e. the first two (last two) pieces are one cubic; needs no end
///    data and keeps the O(h^4) accuracy up to the ends (KnotSplinePath only).
enum class SplineEndCondition { kNatural, kClamped, kNotAKnot };

class SplinePath : public GeometricPath {
 public:
  /// points: N x n (N >= 2), row k = q(s_k). Natural end conditions.
  /// Throws InputError on too few points or non-finite values.
  explicit SplinePath(const Eigen::MatrixXd& points);
  /// Clamped: q'(0) = dq_start, q'(1) = dq_end (dim n).
  SplinePath(const Eigen::MatrixXd& points, const Eigen::VectorXd& dq_start, const Eigen::VectorXd& dq_end);

  int dof() const override { return static_cast<int>(points_.cols()); }
  int numPoints() const { return static_cast<int>(points_.rows()); }
  SplineEndCondition endCondition() const { return end_condition_; }
  const Eigen::MatrixXd& points() const { return points_; }

 protected:
  void evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                    Eigen::Ref<Eigen::VectorXd> ddq) const override;

 private:
  void solveSecondDerivatives(const Eigen::VectorXd* dq_start, const Eigen::VectorXd* dq_end);

  Eigen::MatrixXd points_;             // N x n
  Eigen::MatrixXd second_derivatives_; // N x n, q'' at the knots
  double step_ = 1.0;
  SplineEndCondition end_condition_ = SplineEndCondition::kNatural;
};

}  // namespace catchopt
