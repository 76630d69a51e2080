#pragma once
// A solve's trajectory in time (problems/time_trajectory.hpp) as CSV and as
// JSON: what `catchopt solve --trajectory-out FILE.csv` writes and what
// `--json-trajectory` adds to the JSON object under "trajectory".
//
// CSV: one header line, then one row per sample, every number in full
// precision: the shortest text that reads back as the same double:
//   t,s,sdot,sddot,q1..qn,qd1..qdn,qdd1..qddn,tau1..taun
// in s, 1, 1/s, 1/s^2, rad, rad/s, rad/s^2, Nm.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "catchopt/problems/time_trajectory.hpp"

namespace catchopt::experiments {

/// The CSV header's column names, in order (4 + 4 nq).
std::vector<std::string> trajectoryColumns(int num_joints);

/// Writes the CSV described above to out.
void writeTrajectoryCsv(std::ostream& out, const TimeTrajectory& trajectory);
/// The same into file (created or replaced). Throws InputError if it cannot write.
void writeTrajectoryCsv(const std::string& file, const TimeTrajectory& trajectory);

/// {"sample_rate_hz", "num_samples", "duration_s", "columns"} and, with
/// samples, "t", "s", "sdot", "sddot" (lists of K numbers) and "q", "qd",
/// "qdd", "tau" (lists of K rows of nq numbers, row k at t[k]).
nlohmann::json trajectoryJson(const TimeTrajectory& trajectory, bool with_samples);

}  // namespace catchopt::experiments
