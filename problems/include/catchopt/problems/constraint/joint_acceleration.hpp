#pragma once
// Joint acceleration limits at the interval midpoints:
//   |q'_{i+1/2} a_i + q''_{i+1/2} (b_i + b_{i+1})/2| <= acc_max,
// one row per joint and interval: (A_a, A_b0, A_b1, offset) = (q', q''/2, q''/2, 0).
// Present where data.acceleration_limit has dim nq.
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class JointAccelerationConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "acceleration"; }
  int rowsPerInterval(const PathParameterData& data) const override;
  std::string invalidReason(const PathParameterData& data) const override;
  void intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const override;
  /// qdd from q' a + q'' (b_i + b_{i+1})/2, relative to acc_max_j.
  ConstraintViolation intervalViolation(const PathParameterData& data, int i, double a, double b0,
                                        double b1) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
};

}  // namespace catchopt
