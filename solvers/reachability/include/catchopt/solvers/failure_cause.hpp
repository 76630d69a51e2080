#pragma once
// Why a path-parameter problem has no solution: the exact reachability
// oracle (reachability_analysis.hpp) re-run on the problem as posed, with
// one limit set dropped at a time.
//
//   feasible without T <= T_catch, least time above T_catch   -> kTime
//   feasible as posed (least time within T_catch)             -> kSolver
//     (the backend failed on a feasible problem)
//   infeasible, feasible once the joint speed limits go       -> kSpeed
//     (b_init above what the speed bounds allow ahead)
//   infeasible even without them                              -> kTorque
//     (b_init beyond what the torque limits can brake, or a stage no
//     torque reaches)
//
// O(N J^2) per call, no solver: cheap enough to run on every failed solve of
// the online loop (control/shrinking_horizon_controller.hpp). With viscous
// friction the torque rows are the problem's own linearization, so the
// verdict is about the problem the backend was given.

#include <array>
#include <limits>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt {

enum class FailureCause { kNone, kTime, kSpeed, kTorque, kSolver };
/// Names for toString / parseEnum (core/enum_text.hpp).
constexpr std::array<EnumName<FailureCause>, 5> enumNames(FailureCause) {
  return {{{FailureCause::kNone, "none"},
           {FailureCause::kTime, "time"},
           {FailureCause::kSpeed, "speed"},
           {FailureCause::kTorque, "torque"},
           {FailureCause::kSolver, "solver"}}};
}

struct FailureDiagnosis {
  FailureCause cause = FailureCause::kNone;
  /// kSpeed / kTorque: b_init / max K_0 - 1, how far b_init lies above the
  /// largest b_init of the problem as posed from which the limits still let
  /// the arm reach b_end (K_0, reachability_analysis.hpp); +inf when K_0 is
  /// empty, NaN for the other causes. A tiny excess: the plan rode the
  /// boundary of the feasible set and the state came out just beyond it.
  double b_init_excess = std::numeric_limits<double>::quiet_NaN();
};

/// The cause of a failed solve of data under constraints (the problem's own
/// set, e.g. PathParameterProblem::pathConstraints()). scratch: a copy of
/// data is made into it for the relaxed checks (reused storage; may be
/// anything). Throws InputError on malformed data.
FailureDiagnosis diagnoseFailedSolve(const PathConstraintSet& constraints, const PathParameterData& data,
                                     PathParameterData& scratch);
/// The same from least_time = computeTimeOptimalProfile(constraints, data),
/// computed by the caller (whose fallback is that profile).
FailureDiagnosis diagnoseFailedSolve(const TimeOptimalProfile& least_time, const PathConstraintSet& constraints,
                                     const PathParameterData& data, PathParameterData& scratch);

}  // namespace catchopt
