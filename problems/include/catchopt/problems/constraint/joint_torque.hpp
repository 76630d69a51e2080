#pragma once
// Joint torque limits at the interval midpoints (midpoint collocation):
//   tau_min <= m_{i+1/2} a_i + c_{i+1/2} (b_i + b_{i+1})/2 + g_{i+1/2} <= tau_max,
// one row per joint and interval: (A_a, A_b0, A_b1, offset) = (m, c/2, c/2, g).
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class JointTorqueConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "torque"; }
  int rowsPerInterval(const PathParameterData& data) const override { return data.numJoints(); }
  void intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const override;
  /// tau from m a + c (b_i + b_{i+1})/2 + g, relative to max(|tau_min_j|, |tau_max_j|).
  ConstraintViolation intervalViolation(const PathParameterData& data, int i, double a, double b0,
                                        double b1) const override;
  double verificationTolerance(const VerificationTolerances& tolerances) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
  bool reportsAbsoluteViolation() const override { return true; }
};

}  // namespace catchopt
