#pragma once
// Joint velocity limits at the grid points: |q'_j(s_i)| s' <= qd_max_j, i.e.
// the bounds b_i <= (qd_max_j / |q'_j(s_i)|)^2 (none where q'_j(s_i) = 0).
// Present where data.velocity_limit has dim nq.
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class JointVelocityConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "velocity"; }
  bool boundsPoints(const PathParameterData& data) const override;
  std::string invalidReason(const PathParameterData& data) const override;
  void tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const override;
  /// In joint-speed units: max_j max(0, |q'_j| sqrt(b) - qd_max_j) / qd_max_j.
  ConstraintViolation pointViolation(const PathParameterData& data, int i, double b) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
};

}  // namespace catchopt
