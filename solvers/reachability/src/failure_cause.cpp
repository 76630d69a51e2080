// The cause of a failed solve (failure_cause.hpp).
#include "catchopt/solvers/failure_cause.hpp"

#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt {

FailureDiagnosis diagnoseFailedSolve(const PathConstraintSet& constraints, const PathParameterData& data,
                                     PathParameterData& scratch) {
  return diagnoseFailedSolve(computeTimeOptimalProfile(constraints, data), constraints, data, scratch);
}

FailureDiagnosis diagnoseFailedSolve(const TimeOptimalProfile& least_time, const PathConstraintSet& constraints,
                                     const PathParameterData& data, PathParameterData& scratch) {
  // The greedy pass gives the least time of the problem's limits (T_catch is
  // not among the reachability rows); it is certified optimal on the
  // problems the builder makes, so T above T_catch means no motion meets it.
  FailureDiagnosis diagnosis;
  if (least_time.report.feasible) {
    diagnosis.cause = least_time.exceeds_t_catch ? FailureCause::kTime : FailureCause::kSolver;
    return diagnosis;
  }
  const BInterval& k0 = least_time.report.b_init_interval;
  diagnosis.b_init_excess = k0.empty() || !(k0.upper > 0.0) ? std::numeric_limits<double>::infinity()
                                                             : data.b_init / k0.upper - 1.0;
  diagnosis.cause = FailureCause::kTorque;
  if (data.velocity_limit.size() == 0) return diagnosis;
  scratch = data;
  scratch.velocity_limit.resize(0);  // empty: no speed rows (constraint/joint_velocity.hpp)
  scratch.t_catch.reset();
  if (analyzeReachability(constraints, scratch).feasible) diagnosis.cause = FailureCause::kSpeed;
  return diagnosis;
}

}  // namespace catchopt
