#pragma once
// Joint speed limits on the whole motion: |qd_j(s)| = |q'_j(s)| s' <= qd_max_j
// for every s, not only at the grid points. b is linear in s on interval i
// (b' = 2a with a_i constant), so on [s_i, s_{i+1}]
//   qd_j(s)^2 = q'_j(s)^2 b(s) <= Q_ij max(b_i, b_{i+1}),
// Q_ij = data.dq_squared_max(j, i) >= max over the interval of q'_j(s)^2
// (path_parameter_builder.hpp: how Q is bounded). The limit therefore holds
// on the interval when
//   b_i Q_ij <= qd_max_j^2   and   b_{i+1} Q_ij <= qd_max_j^2,
// i.e. the plain bounds b_k <= min over the intervals next to k and the
// joints of qd_max_j^2 / Q_ij (none where Q_ij = 0). Every backend and the
// reachability oracle read them as bounds on b; the verifier checks them and
// also recomputes the speed on a dense resampling (path_verifier.hpp).
// Present where data.velocity_limit has dim nq.
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class JointVelocityConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "velocity"; }
  bool boundsPoints(const PathParameterData& data) const override;
  /// Also requires dq_squared_max (nq x (N - 1), finite, >= 0) and dq_dense
  /// (nq x (M (N - 1) + 1), M = speed_samples_per_interval >= 1).
  std::string invalidReason(const PathParameterData& data) const override;
  void tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const override;
  /// In joint-speed units: max_j max(0, sqrt(Q_ij b) - qd_max_j) / qd_max_j
  /// over the intervals next to point i (the bound's own check).
  ConstraintViolation pointViolation(const PathParameterData& data, int i, double b) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
};

}  // namespace catchopt
