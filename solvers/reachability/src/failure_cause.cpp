// The cause of a failed solve (failure_cause.hpp).
#include "catchopt/solvers/failure_cause.hpp"

#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt {

FailureCause diagnoseFailedSolve(const PathConstraintSet& constraints, const PathParameterData& data,
                                 PathParameterData& scratch) {
  // The greedy pass gives the least time of the problem's limits (T_catch is
  // not among the reachability rows); it is certified optimal on the
  // problems the builder makes, so T above T_catch means no motion meets it.
  const TimeOptimalProfile least_time = computeTimeOptimalProfile(constraints, data);
  if (least_time.report.feasible) return least_time.exceeds_t_catch ? FailureCause::kTime : FailureCause::kSolver;
  if (data.velocity_limit.size() == 0) return FailureCause::kTorque;
  scratch = data;
  scratch.velocity_limit.resize(0);  // empty: no speed rows (constraint/joint_velocity.hpp)
  scratch.t_catch.reset();
  return analyzeReachability(constraints, scratch).feasible ? FailureCause::kSpeed : FailureCause::kTorque;
}

}  // namespace catchopt
