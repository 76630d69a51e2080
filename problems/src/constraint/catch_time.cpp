#include "catchopt/problems/constraint/catch_time.hpp"

namespace catchopt {

double CatchTimeConstraint::totalTimeLimit(const PathParameterData& data) const {
  return data.t_catch ? *data.t_catch : kInfinity;
}

std::string CatchTimeConstraint::failureMessage(const PathParameterData& data, const ConstraintViolation& /*worst*/,
                                                double duration) const {
  return "T = " + std::to_string(duration) + " s exceeds T_catch = " + std::to_string(totalTimeLimit(data)) + " s";
}

}  // namespace catchopt
