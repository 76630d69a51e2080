#include "catchopt/problems/constraint/joint_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace catchopt {

bool JointVelocityConstraint::boundsPoints(const PathParameterData& data) const {
  return data.velocity_limit.size() == data.numJoints();
}

std::string JointVelocityConstraint::invalidReason(const PathParameterData& data) const {
  const Eigen::VectorXd& limit = data.velocity_limit;
  if (limit.size() == 0) return {};
  if (!(limit.size() == data.numJoints() && limit.allFinite() && (limit.array() > 0.0).all())) {
    return "velocity_limit must be empty or dim nq, finite and > 0";
  }
  const Eigen::MatrixXd& q = data.dq_squared_max;
  if (!(q.rows() == data.numJoints() && q.cols() == data.numIntervals() && q.allFinite() && (q.array() >= 0.0).all())) {
    return "with velocity limits, dq_squared_max must be nq x (N - 1), finite and >= 0";
  }
  const int M = data.speed_samples_per_interval;
  const Eigen::MatrixXd& dense = data.dq_dense;
  if (!(M >= 1 && dense.rows() == data.numJoints() && dense.cols() == M * data.numIntervals() + 1 &&
        dense.allFinite())) {
    return "with velocity limits, dq_dense must be nq x (M (N - 1) + 1) and finite, M = speed_samples_per_interval >= 1";
  }
  return {};
}

void JointVelocityConstraint::tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const {
  if (!boundsPoints(data)) return;
  // Point i bounds both intervals it ends: i - 1 and i.
  const int first = std::max(i - 1, 0), last = std::min(i, data.numIntervals() - 1);
  for (int interval = first; interval <= last; ++interval) {
    for (int j = 0; j < data.numJoints(); ++j) {
      const double q = data.dq_squared_max(j, interval);
      if (q == 0.0) continue;  // the joint does not move on this interval: no bound on b
      const double limit = data.velocity_limit[j] * data.velocity_limit[j] / q;
      if (limit < bound.upper) {
        bound.upper = limit;
        bound.upper_source = {LimitKind::kVelocity, j};
      }
    }
  }
}

ConstraintViolation JointVelocityConstraint::pointViolation(const PathParameterData& data, int i, double b) const {
  ConstraintViolation worst;
  if (!boundsPoints(data)) return worst;
  const int first = std::max(i - 1, 0), last = std::min(i, data.numIntervals() - 1);
  for (int interval = first; interval <= last; ++interval) {
    for (int j = 0; j < data.numJoints(); ++j) {
      const double qd = std::sqrt(data.dq_squared_max(j, interval) * std::max(b, 0.0));
      const double excess = std::max(0.0, qd - data.velocity_limit[j]);
      worst.absolute = std::max(worst.absolute, excess);
      worst.relative = std::max(worst.relative, excess / data.velocity_limit[j]);
    }
  }
  return worst;
}

std::string JointVelocityConstraint::failureMessage(const PathParameterData& /*data*/,
                                                    const ConstraintViolation& worst, double /*duration*/) const {
  return "joint speed bound violated by " + std::to_string(worst.relative) + " (relative)";
}

}  // namespace catchopt
