#include "catchopt/problems/constraint/joint_torque.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/problems/path_verifier.hpp"

namespace catchopt {

void JointTorqueConstraint::intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const {
  for (int j = 0; j < data.numJoints(); ++j) {
    const double b = 0.5 * data.c_mid(j, i);
    rows[static_cast<std::size_t>(j)] = {.a = data.m_mid(j, i), .b0 = b, .b1 = b, .offset = data.g_mid(j, i),
                                         .lower = data.tau_min[j], .upper = data.tau_max[j],
                                         .lower_source = {LimitKind::kTorqueMin, j},
                                         .upper_source = {LimitKind::kTorqueMax, j}};
  }
}

ConstraintViolation JointTorqueConstraint::intervalViolation(const PathParameterData& data, int i, double a,
                                                             double b0, double b1) const {
  const double b_mid = 0.5 * (b0 + b1);
  ConstraintViolation worst;
  for (int j = 0; j < data.numJoints(); ++j) {
    const double tau = data.m_mid(j, i) * a + data.c_mid(j, i) * b_mid + data.g_mid(j, i);
    const double excess = boundViolation(tau, data.tau_min[j], data.tau_max[j]);
    const double scale = std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j]));
    worst.absolute = std::max(worst.absolute, excess);
    worst.relative = std::max(worst.relative, excess / scale);
  }
  return worst;
}

double JointTorqueConstraint::verificationTolerance(const VerificationTolerances& tolerances) const {
  return tolerances.torque_relative;
}

std::string JointTorqueConstraint::failureMessage(const PathParameterData& /*data*/, const ConstraintViolation& worst,
                                                  double /*duration*/) const {
  return "torque limit violated at a midpoint by " + std::to_string(worst.absolute) + " Nm";
}

}  // namespace catchopt
