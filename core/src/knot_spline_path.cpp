#include "catchopt/core/path/knot_spline_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "catchopt/core/error.hpp"
#include "spline_piece.hpp"

namespace catchopt {

namespace {

constexpr double kEndTolerance = 1e-12;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void checkEnd(const SplineEnd& end, Eigen::Index n, const char* which) {
  if (end.condition != SplineEndCondition::kClamped) return;
  if (end.slope.size() != n) {
    throw InputError(std::string("spline: the ") + which + " slope has " + std::to_string(end.slope.size()) +
                     " entries, the points " + std::to_string(n));
  }
  if (!end.slope.allFinite()) throw InputError(std::string("spline: the ") + which + " slope must be finite");
}

}  // namespace

KnotSplinePath::KnotSplinePath(const Eigen::VectorXd& knots, const Eigen::MatrixXd& points, const SplineEnd& start,
                               const SplineEnd& end)
    : knots_(knots), points_(points) {
  const Eigen::Index count = points.rows();
  if (count < 2 || points.cols() < 1) throw InputError("spline: need at least 2 points of dim >= 1");
  if (knots.size() != count) {
    throw InputError("spline: " + std::to_string(knots.size()) + " knots for " + std::to_string(count) + " points");
  }
  const bool not_a_knot =
      start.condition == SplineEndCondition::kNotAKnot || end.condition == SplineEndCondition::kNotAKnot;
  if (not_a_knot && count < 4) throw InputError("spline: a not-a-knot end needs at least 4 points");
  for (Eigen::Index k = 0; k < count; ++k) {
    if (!points.row(k).allFinite()) throw InputError("spline: point " + std::to_string(k + 1) + " is not finite");
    if (!std::isfinite(knots(k))) throw InputError("spline: knot " + std::to_string(k + 1) + " is not finite");
    if (k > 0 && !(knots(k) > knots(k - 1))) {
      throw InputError("spline: knots must increase strictly, knot " + std::to_string(k + 1) + " (s = " +
                       number(knots(k)) + ") follows s = " + number(knots(k - 1)));
    }
  }
  if (std::abs(knots(0)) > kEndTolerance || std::abs(knots(count - 1) - 1.0) > kEndTolerance) {
    throw InputError("spline: knots must run from s = 0 to s = 1, got " + number(knots(0)) + " to " +
                     number(knots(count - 1)));
  }
  knots_(0) = 0.0;
  knots_(count - 1) = 1.0;
  checkEnd(start, points.cols(), "start");
  checkEnd(end, points.cols(), "end");
  solveSecondDerivatives(start, end);
}

void KnotSplinePath::solveSecondDerivatives(const SplineEnd& start, const SplineEnd& end) {
  const Eigen::Index count = points_.rows();
  const Eigen::Index last = count - 1;
  const Eigen::VectorXd h = knots_.tail(last) - knots_.head(last);
  // slopes.row(k) = (Q_{k+1} - Q_k) / h_k.
  Eigen::MatrixXd slopes(last, points_.cols());
  for (Eigen::Index k = 0; k < last; ++k) slopes.row(k) = (points_.row(k + 1) - points_.row(k)) / h(k);

  // Rows: lower(k) M_{k-1} + diagonal(k) M_k + upper(k) M_{k+1} = rhs(k).
  Eigen::VectorXd lower = Eigen::VectorXd::Zero(count), diagonal(count), upper = Eigen::VectorXd::Zero(count);
  Eigen::MatrixXd rhs(count, points_.cols());
  for (Eigen::Index k = 1; k < last; ++k) {
    lower(k) = h(k - 1);
    diagonal(k) = 2.0 * (h(k - 1) + h(k));
    upper(k) = h(k);
    rhs.row(k) = 6.0 * (slopes.row(k) - slopes.row(k - 1));
  }
  // The first and last unknown of the reduced system (not-a-knot ends drop M_0, M_{N-1}).
  Eigen::Index first = 0, final = last;
  switch (start.condition) {
    case SplineEndCondition::kNatural:
      diagonal(0) = 1.0;
      rhs.row(0).setZero();
      break;
    case SplineEndCondition::kClamped:
      diagonal(0) = 2.0 * h(0);
      upper(0) = h(0);
      rhs.row(0) = 6.0 * (slopes.row(0) - start.slope.transpose());
      break;
    case SplineEndCondition::kNotAKnot:
      // Row 1 with M_0 = ((h0 + h1) M_1 - h0 M_2) / h1 substituted.
      diagonal(1) += h(0) * (h(0) + h(1)) / h(1);
      upper(1) -= h(0) * h(0) / h(1);
      lower(1) = 0.0;
      first = 1;
      break;
  }
  switch (end.condition) {
    case SplineEndCondition::kNatural:
      diagonal(last) = 1.0;
      rhs.row(last).setZero();
      break;
    case SplineEndCondition::kClamped:
      diagonal(last) = 2.0 * h(last - 1);
      lower(last) = h(last - 1);
      rhs.row(last) = 6.0 * (end.slope.transpose() - slopes.row(last - 1));
      break;
    case SplineEndCondition::kNotAKnot: {
      // Row N-2 with M_{N-1} = ((h_{N-3} + h_{N-2}) M_{N-2} - h_{N-2} M_{N-3}) / h_{N-3}.
      const double a = h(last - 2), b = h(last - 1);
      diagonal(last - 1) += b * (a + b) / a;
      lower(last - 1) -= b * b / a;
      upper(last - 1) = 0.0;
      final = last - 1;
      break;
    }
  }
  // Thomas algorithm on rows first..final (diagonally dominant: no pivoting).
  for (Eigen::Index k = first + 1; k <= final; ++k) {
    const double factor = lower(k) / diagonal(k - 1);
    diagonal(k) -= factor * upper(k - 1);
    rhs.row(k) -= factor * rhs.row(k - 1);
  }
  second_derivatives_.setZero(count, points_.cols());
  second_derivatives_.row(final) = rhs.row(final) / diagonal(final);
  for (Eigen::Index k = final - 1; k >= first; --k) {
    second_derivatives_.row(k) = (rhs.row(k) - upper(k) * second_derivatives_.row(k + 1)) / diagonal(k);
  }
  if (first == 1) {
    second_derivatives_.row(0) =
        ((h(0) + h(1)) * second_derivatives_.row(1) - h(0) * second_derivatives_.row(2)) / h(1);
  }
  if (final == last - 1) {
    const double a = h(last - 2), b = h(last - 1);
    second_derivatives_.row(last) =
        ((a + b) * second_derivatives_.row(last - 1) - b * second_derivatives_.row(last - 2)) / a;
  }
}

void KnotSplinePath::evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                                  Eigen::Ref<Eigen::VectorXd> ddq) const {
  // The piece [s_k, s_{k+1}] holding s (the last piece for s = 1).
  const double* begin = knots_.data();
  const double* found = std::upper_bound(begin, begin + knots_.size(), s);
  const Eigen::Index k =
      std::clamp<Eigen::Index>(static_cast<Eigen::Index>(found - begin) - 1, 0, knots_.size() - 2);
  const double h = knots_(k + 1) - knots_(k);
  const double left = s - knots_(k);    // s - s_k
  const double right = knots_(k + 1) - s;  // s_{k+1} - s
  detail::evaluateSplinePiece(points_, second_derivatives_, k, h, left, right, q, dq, ddq);
}

}  // namespace catchopt
