#pragma once
// The closed-loop runs behind the tracking-error, b_init, moving-catch-point
// and solve-time findings: each is `catchopt simulate` on a shipped config
// with a few overrides, run in a worker process, its time series written to
// closed_loop.csv and its figures returned as JSON.

#include <string>
#include <vector>

#include "reproduce_support.hpp"

namespace catchopt::reproduce {

struct ClosedLoopRunSpec {
  std::string name;         ///< job name and folder, e.g. "n15_ts4"
  std::string config;       ///< file below experiments/, e.g. "closed_loop.yaml"
  int num_points = 0;       ///< N; 0 = the file's
  double sample_time = 0.0; ///< Ts [s]; 0 = the file's
  double first_b_init = -1.0;  ///< b_init of the first solve; < 0 = the file's
  std::string solver;       ///< backend; "" = the file's (with its options)
  std::string objective;    ///< "" = the file's
  std::string purpose;      ///< one line for the report
};

/// The runs of a full or a quick reproduction.
std::vector<ClosedLoopRunSpec> closedLoopRunSpecs(bool quick);

/// Runs one in the calling (worker) process; writes folder/NAME/closed_loop.csv
/// and summary.json. The JSON text holds closedLoopSummaryJson's figures plus
/// "solver", "objective", "N", "sample_time", "first_b_init",
/// "first_qd_err5" (|qd5 error| of the first sample), "track_rms_qd_err5"
/// and "track_max_qd_err5" (over the tracking samples), "max_qd_err5",
/// "termination_start_s", and the per-solve times "solve_ms_median",
/// "solve_ms_p99", "solve_ms_max", "solves_within_ts". "status" is "optimal"
/// when every solve of the run returned a verified optimum, else
/// "failed_solves".
std::string runClosedLoopJob(const Context& context, const ClosedLoopRunSpec& spec, const fs::path& folder);

}  // namespace catchopt::reproduce
