#include "catchopt/problems/constraint/joint_acceleration.hpp"

#include <algorithm>

namespace catchopt {

int JointAccelerationConstraint::rowsPerInterval(const PathParameterData& data) const {
  return data.acceleration_limit.size() == data.numJoints() ? data.numJoints() : 0;
}

std::string JointAccelerationConstraint::invalidReason(const PathParameterData& data) const {
  const Eigen::VectorXd& limit = data.acceleration_limit;
  if (limit.size() == 0 || (limit.size() == data.numJoints() && limit.allFinite() && (limit.array() > 0.0).all())) {
    return {};
  }
  return "acceleration_limit must be empty or dim nq, finite and > 0";
}

void JointAccelerationConstraint::intervalRows(const PathParameterData& data, int i,
                                               std::span<IntervalRow> rows) const {
  for (int j = 0; j < rowsPerInterval(data); ++j) {
    const double b = 0.5 * data.ddq_mid(j, i), limit = data.acceleration_limit[j];
    rows[static_cast<std::size_t>(j)] = {.a = data.dq_mid(j, i), .b0 = b, .b1 = b, .offset = 0.0, .lower = -limit,
                                         .upper = limit, .lower_source = {LimitKind::kAccelerationMin, j},
                                         .upper_source = {LimitKind::kAccelerationMax, j}};
  }
}

ConstraintViolation JointAccelerationConstraint::intervalViolation(const PathParameterData& data, int i, double a,
                                                                   double b0, double b1) const {
  const double b_mid = 0.5 * (b0 + b1);
  ConstraintViolation worst;
  for (int j = 0; j < rowsPerInterval(data); ++j) {
    const double qdd = data.dq_mid(j, i) * a + data.ddq_mid(j, i) * b_mid;
    const double limit = data.acceleration_limit[j];
    const double excess = boundViolation(qdd, -limit, limit);
    worst.absolute = std::max(worst.absolute, excess);
    worst.relative = std::max(worst.relative, excess / limit);
  }
  return worst;
}

std::string JointAccelerationConstraint::failureMessage(const PathParameterData& /*data*/,
                                                        const ConstraintViolation& /*worst*/,
                                                        double /*duration*/) const {
  return "joint acceleration limit violated";
}

}  // namespace catchopt
