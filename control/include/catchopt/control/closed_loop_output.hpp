#pragma once
// Output of a closed-loop run: the time series as CSV and the summary as JSON.

#include <ostream>
#include <string>

#include "catchopt/control/closed_loop.hpp"

namespace catchopt {

/// One row per sample: t, s_now (true state's projection), s_estimated,
/// q1..qn, qd1..qdn, q_ref*, qd_ref*, tau_ff*, tau_applied*, tau_nlp*,
/// qd_err*, b_inter, dt0, solve_ms, solve_cpu_ms, step_ms, step_cpu_ms, grid_N,
/// mode, status, solver_iterations.
void writeClosedLoopCsv(const ClosedLoopResult& result, std::ostream& out);

/// {"caught", "catch_position_error_m", "catch_velocity_error", "duration_s",
///  "energy", "max_solve_ms", "p99_solve_ms", "failed_solves",
///  "regenerations", ..., "message" (only when set)} on one line (indent < 0)
///  or indented.
std::string closedLoopSummaryJson(const ClosedLoopSummary& summary, int indent = 2);

}  // namespace catchopt
