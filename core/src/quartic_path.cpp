#include "catchopt/core/path/quartic_path.hpp"

#include <Eigen/LU>
#include <cmath>

#include "catchopt/core/error.hpp"

namespace catchopt {

QuarticPath::QuarticPath(const Eigen::MatrixXd& coefficients) : coefficients_(coefficients) {
  if (coefficients.rows() < 1 || coefficients.cols() != 5) {
    throw InputError("QuarticPath: coefficients must be n x 5 with n >= 1");
  }
  if (!coefficients.allFinite()) throw InputError("QuarticPath: coefficients must be finite");
}

QuarticPath QuarticPath::fit(const Eigen::VectorXd& q_start, const Eigen::VectorXd& dq_start,
                             const Eigen::VectorXd& q_end, const Eigen::VectorXd& dq_end,
                             const Eigen::MatrixXd& reference) {
  const Eigen::Index n = q_start.size();
  if (n < 1 || dq_start.size() != n || q_end.size() != n || dq_end.size() != n || reference.cols() != n) {
    throw InputError("QuarticPath::fit: q_start, dq_start, q_end, dq_end and the reference columns must share one dim");
  }
  if (reference.rows() < 3) throw InputError("QuarticPath::fit: need at least 3 reference samples");
  if (!q_start.allFinite() || !dq_start.allFinite() || !q_end.allFinite() || !dq_end.allFinite() ||
      !reference.allFinite()) {
    throw InputError("QuarticPath::fit: non-finite input");
  }
  const Eigen::Index samples = reference.rows();
  Eigen::MatrixXd design(samples, 5);
  for (Eigen::Index i = 0; i < samples; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(samples - 1);
    double power = 1.0;
    for (int k = 0; k < 5; ++k, power *= s) design(i, k) = power;
  }
  Eigen::Matrix<double, 4, 5> conditions;
  conditions << 1, 0, 0, 0, 0,  // q(0)
      0, 1, 0, 0, 0,            // q'(0)
      1, 1, 1, 1, 1,            // q(1)
      0, 1, 2, 3, 4;            // q'(1)
  Eigen::Matrix<double, 9, 9> kkt = Eigen::Matrix<double, 9, 9>::Zero();
  kkt.topLeftCorner<5, 5>() = 2.0 * design.transpose() * design;
  kkt.topRightCorner<5, 4>() = conditions.transpose();
  kkt.bottomLeftCorner<4, 5>() = conditions;
  Eigen::MatrixXd rhs(9, n);
  rhs.topRows<5>() = 2.0 * design.transpose() * reference;
  rhs.row(5) = q_start.transpose();
  rhs.row(6) = dq_start.transpose();
  rhs.row(7) = q_end.transpose();
  rhs.row(8) = dq_end.transpose();
  // One factor for every joint (the joints decouple, see the header).
  const Eigen::MatrixXd solution = kkt.fullPivLu().solve(rhs);
  return QuarticPath(solution.topRows<5>().transpose());
}

QuarticPath QuarticPath::regenerate(const GeometricPath& old_path, double s_now, const Eigen::VectorXd& q_end,
                                    int num_samples) {
  if (!std::isfinite(s_now) || s_now < 0.0 || s_now >= 1.0) {
    throw InputError("QuarticPath::regenerate: s_now must be in [0, 1)");
  }
  if (num_samples < 3) throw InputError("QuarticPath::regenerate: num_samples must be >= 3");
  const int n = old_path.dof();
  if (q_end.size() != n) throw InputError("QuarticPath::regenerate: q_end must have the old path's dim");
  Eigen::VectorXd q(n), dq(n), ddq(n);
  old_path.evaluate(s_now, q, dq, ddq);
  const Eigen::VectorXd q_start = q;
  const Eigen::VectorXd dq_start = (1.0 - s_now) * dq;  // chain rule of sigma(s)
  Eigen::MatrixXd reference(num_samples, n);
  for (int i = 0; i < num_samples; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(num_samples - 1);
    old_path.evaluate(s_now + (1.0 - s_now) * s, q, dq, ddq);
    reference.row(i) = q.transpose();
  }
  return fit(q_start, dq_start, q_end, Eigen::VectorXd::Zero(n), reference);
}

QuarticPath QuarticPath::regenerateTowardsChord(const GeometricPath& old_path, double s_now,
                                                const Eigen::VectorXd& q_end, int num_samples) {
  if (!std::isfinite(s_now) || s_now < 0.0 || s_now >= 1.0) {
    throw InputError("QuarticPath::regenerateTowardsChord: s_now must be in [0, 1)");
  }
  if (num_samples < 3) throw InputError("QuarticPath::regenerateTowardsChord: num_samples must be >= 3");
  const int n = old_path.dof();
  if (q_end.size() != n) throw InputError("QuarticPath::regenerateTowardsChord: q_end must have the old path's dim");
  Eigen::VectorXd q(n), dq(n), ddq(n);
  old_path.evaluate(s_now, q, dq, ddq);
  Eigen::MatrixXd reference(num_samples, n);
  for (int i = 0; i < num_samples; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(num_samples - 1);
    reference.row(i) = (q + s * (q_end - q)).transpose();
  }
  return fit(q, (1.0 - s_now) * dq, q_end, Eigen::VectorXd::Zero(n), reference);
}

void QuarticPath::evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                               Eigen::Ref<Eigen::VectorXd> ddq) const {
  const auto& c = coefficients_;
  // Horner's scheme for the polynomial and its two derivatives.
  q = c.col(0) + s * (c.col(1) + s * (c.col(2) + s * (c.col(3) + s * c.col(4))));
  dq = c.col(1) + s * (2.0 * c.col(2) + s * (3.0 * c.col(3) + s * 4.0 * c.col(4)));
  ddq = 2.0 * c.col(2) + s * (6.0 * c.col(3) + s * 12.0 * c.col(4));
}

}  // namespace catchopt
