#include "catchopt/problems/constraint/joint_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace catchopt {

bool JointVelocityConstraint::boundsPoints(const PathParameterData& data) const {
  return data.velocity_limit.size() == data.numJoints();
}

std::string JointVelocityConstraint::invalidReason(const PathParameterData& data) const {
  const Eigen::VectorXd& limit = data.velocity_limit;
  if (limit.size() == 0 || (limit.size() == data.numJoints() && limit.allFinite() && (limit.array() > 0.0).all())) {
    return {};
  }
  return "velocity_limit must be empty or dim nq, finite and > 0";
}

void JointVelocityConstraint::tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const {
  if (!boundsPoints(data)) return;
  for (int j = 0; j < data.numJoints(); ++j) {
    const double dq = std::abs(data.dq_grid(j, i));
    if (dq == 0.0) continue;  // the joint does not move here: no bound on b
    const double limit = std::pow(data.velocity_limit[j] / dq, 2);
    if (limit < bound.upper) {
      bound.upper = limit;
      bound.upper_source = {LimitKind::kVelocity, j};
    }
  }
}

ConstraintViolation JointVelocityConstraint::pointViolation(const PathParameterData& data, int i, double b) const {
  ConstraintViolation worst;
  if (!boundsPoints(data)) return worst;
  for (int j = 0; j < data.numJoints(); ++j) {
    const double qd = std::abs(data.dq_grid(j, i)) * std::sqrt(std::max(b, 0.0));
    const double excess = std::max(0.0, qd - data.velocity_limit[j]);
    worst.absolute = std::max(worst.absolute, excess);
    worst.relative = std::max(worst.relative, excess / data.velocity_limit[j]);
  }
  return worst;
}

std::string JointVelocityConstraint::failureMessage(const PathParameterData& /*data*/,
                                                    const ConstraintViolation& /*worst*/, double /*duration*/) const {
  return "joint velocity limit violated";
}

}  // namespace catchopt
