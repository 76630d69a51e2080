#pragma once
// One piece of a C2 cubic interpolating spline in its second-derivative form
// (de Boor, "A Practical Guide to Splines", ch. IV): on [s_k, s_{k+1}] of
// length h, with the knot values p_k, p_{k+1} and second derivatives m_k,
// m_{k+1},
//   q(s) = m_k r^3 / (6h) + m_{k+1} l^3 / (6h) + (p_k / h - m_k h / 6) r + (p_{k+1} / h - m_{k+1} h / 6) l,
// l = s - s_k, r = s_{k+1} - s. Shared by SplinePath (uniform knots) and
// KnotSplinePath (any knots). Element-wise so that evaluation does not
// allocate (the path dynamics call it at every grid point).

#include <Eigen/Core>

namespace catchopt::detail {

inline void evaluateSplinePiece(const Eigen::MatrixXd& points, const Eigen::MatrixXd& second_derivatives,
                                Eigen::Index k, double h, double left, double right, Eigen::Ref<Eigen::VectorXd> q,
                                Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> ddq) {
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    const double m0 = second_derivatives(k, j);
    const double m1 = second_derivatives(k + 1, j);
    const double a = points(k, j) / h - m0 * (h / 6.0);
    const double b = points(k + 1, j) / h - m1 * (h / 6.0);
    q(j) = m0 * (right * right * right / (6.0 * h)) + m1 * (left * left * left / (6.0 * h)) + a * right + b * left;
    dq(j) = -m0 * (right * right / (2.0 * h)) + m1 * (left * left / (2.0 * h)) - a + b;
    ddq(j) = m0 * (right / h) + m1 * (left / h);
  }
}

}  // namespace catchopt::detail
