#pragma once
// The catch-time limit T(x) <= T_catch, the one nonlinear row of the NLP.
// T = sum_i 2 ds / (sqrt(b_i) + sqrt(b_{i+1})) is not a canonical linear row:
// the NLP evaluates it (value, gradient, Hessian) through its sqrt device,
// the verifier with the exact sqrt(b), the reachability analysis on its
// greedy profile. Present where data.t_catch is set.
#include "catchopt/problems/constraint.hpp"

namespace catchopt {

class CatchTimeConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "t_catch"; }
  bool limitsTotalTime(const PathParameterData& data) const override { return data.t_catch.has_value(); }
  double totalTimeLimit(const PathParameterData& data) const override;
  std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                             double duration) const override;
};

}  // namespace catchopt
