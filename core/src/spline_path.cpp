#include "catchopt/core/path/spline_path.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/core/error.hpp"
#include "spline_piece.hpp"

namespace catchopt {

namespace {
void checkPoints(const Eigen::MatrixXd& points) {
  if (points.rows() < 2 || points.cols() < 1) throw InputError("SplinePath: need at least 2 points of dim >= 1");
  if (!points.allFinite()) throw InputError("SplinePath: points must be finite");
}
}  // namespace

SplinePath::SplinePath(const Eigen::MatrixXd& points) : points_(points) {
  checkPoints(points);
  solveSecondDerivatives(nullptr, nullptr);
}

SplinePath::SplinePath(const Eigen::MatrixXd& points, const Eigen::VectorXd& dq_start, const Eigen::VectorXd& dq_end)
    : points_(points), end_condition_(SplineEndCondition::kClamped) {
  checkPoints(points);
  if (dq_start.size() != points.cols() || dq_end.size() != points.cols()) {
    throw InputError("SplinePath: end derivatives must have the points' dim");
  }
  if (!dq_start.allFinite() || !dq_end.allFinite()) throw InputError("SplinePath: end derivatives must be finite");
  solveSecondDerivatives(&dq_start, &dq_end);
}

void SplinePath::solveSecondDerivatives(const Eigen::VectorXd* dq_start, const Eigen::VectorXd* dq_end) {
  const Eigen::Index count = points_.rows();
  const Eigen::Index n = points_.cols();
  step_ = 1.0 / static_cast<double>(count - 1);
  const double h = step_;
  // Rows: lower(k) M_{k-1} + diagonal(k) M_k + upper(k) M_{k+1} = rhs(k).
  Eigen::VectorXd lower = Eigen::VectorXd::Zero(count), diagonal(count), upper = Eigen::VectorXd::Zero(count);
  Eigen::MatrixXd rhs(count, n);
  for (Eigen::Index k = 1; k + 1 < count; ++k) {
    lower(k) = 1.0;
    diagonal(k) = 4.0;
    upper(k) = 1.0;
    rhs.row(k) = 6.0 / (h * h) * (points_.row(k + 1) - 2.0 * points_.row(k) + points_.row(k - 1));
  }
  if (dq_start == nullptr) {
    diagonal(0) = 1.0;
    rhs.row(0).setZero();
    diagonal(count - 1) = 1.0;
    rhs.row(count - 1).setZero();
  } else {
    // q'(0) = (Q1 - Q0)/h - h (2 M0 + M1) / 6, and the mirror image at s = 1.
    diagonal(0) = 2.0;
    upper(0) = 1.0;
    rhs.row(0) = 6.0 / h * ((points_.row(1) - points_.row(0)) / h - dq_start->transpose());
    diagonal(count - 1) = 2.0;
    lower(count - 1) = 1.0;
    rhs.row(count - 1) =
        6.0 / h * (dq_end->transpose() - (points_.row(count - 1) - points_.row(count - 2)) / h);
  }
  // Thomas algorithm (the system is strictly diagonally dominant: stable
  // without pivoting).
  for (Eigen::Index k = 1; k < count; ++k) {
    const double factor = lower(k) / diagonal(k - 1);
    diagonal(k) -= factor * upper(k - 1);
    rhs.row(k) -= factor * rhs.row(k - 1);
  }
  second_derivatives_.resize(count, n);
  second_derivatives_.row(count - 1) = rhs.row(count - 1) / diagonal(count - 1);
  for (Eigen::Index k = count - 2; k >= 0; --k) {
    second_derivatives_.row(k) = (rhs.row(k) - upper(k) * second_derivatives_.row(k + 1)) / diagonal(k);
  }
}

void SplinePath::evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                              Eigen::Ref<Eigen::VectorXd> ddq) const {
  const double h = step_;
  const Eigen::Index last = points_.rows() - 2;
  const Eigen::Index k = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor(s / h)), 0, last);
  const double left = s - static_cast<double>(k) * h;  // s - s_k
  const double right = h - left;                      // s_{k+1} - s
  detail::evaluateSplinePiece(points_, second_derivatives_, k, h, left, right, q, dq, ddq);
}

}  // namespace catchopt
