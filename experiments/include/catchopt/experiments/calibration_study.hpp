#pragma once
// A calibrated reading of the report's numbers (experiments/studies/
// calibration.yaml, results/calibration). The report's torque limits are not
// public. For one torque-limit set (holding or peak) and one problem model
// (the defaults, or the report's problem: reportProblemOverrides()), find
// the single scale alpha on the set for which the time-optimal duration on
// the report's ball path, T_catch left out, equals the report's 0.376 s;
// then, with alpha fixed and nothing else tuned, predict the report's other
// numbers: the energy-optimal duration and energy (T_catch free), the time
// optimum's energy, and the exact feasibility verdicts at N = 15 and 50 and
// for b_init = 1e-6 and 10 (T_catch the ball's flight time, as the report's
// feasibility slides have it).
//
// T(alpha) is non-increasing in alpha (a larger torque box contains the
// smaller one) and the feasible alphas are an interval [alpha_min, inf), so
// the root is bracketed on a doubling ladder of alpha and found by Brent's
// method (root_finding.hpp); the energy normalization tau_j / tau_max_j
// uses the scaled limits, as the report's uses its own.

#include <map>
#include <string>
#include <vector>

#include "catchopt/experiments/root_finding.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/study_records.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

/// The report's figures the calibration reads (its table "Comparison of two
/// optimal control" and its feasibility slides).
struct ReportFigures {
  double time_optimal_duration = 0.376;   ///< s, the calibration target
  double time_optimal_energy = 0.8216;    ///< s
  double energy_optimal_duration = 0.575; ///< s
  double energy_optimal_energy = 0.5589;  ///< s
};

/// The study file's `calibration:` section.
struct CalibrationSpec {
  std::string source;
  std::string description;
  std::string scenario;  ///< the ball scenario file (absolute), report_ball.yaml
  std::vector<std::string> torque_limits = {"holding", "peak"};
  /// "defaults" and/or "report" (the report's problem, reportProblemOverrides()).
  std::vector<std::string> problems = {"defaults", "report"};
  ReportFigures report;
  std::string solver = "reachability";  ///< T(alpha): exact time optimum of the discrete problem
  std::string check_solver = "conic";   ///< the re-solve at alpha and the energy optima
  double duration_tolerance = 1e-7;     ///< s: |T(alpha) - target| that ends the root search
  /// The doubling ladder alpha = 2^k, k = ladder_min .. ladder_max, brackets the root.
  int ladder_min = -6, ladder_max = 10;
  /// T(alpha) on this many log-spaced scales over [alpha / 2, 4 alpha] after
  /// the root is found, for the plot (0: none).
  int curve_points = 0;
  std::vector<int> feasibility_grids = {15, 50};       ///< report: 15 infeasible, 50 feasible
  std::vector<double> feasibility_b_init = {1e-6, 10};  ///< report: 1e-6 infeasible, 10 feasible

  bool IsValid(std::string* error) const;
};

/// Reads a study file (calibration: section, strict keys). Throws InputError.
CalibrationSpec loadCalibrationSpec(const std::string& path);

struct CalibrationCase {
  std::string problem;        ///< "defaults" or "report"
  std::string torque_limits;  ///< "holding" or "peak"
  std::vector<double> base_tau_max;  ///< the unscaled set [Nm]
  bool found = false;
  std::string message;  ///< why no alpha was found ("" when found)
  double alpha = 0.0;
  double bracket_low = 0.0, bracket_high = 0.0;
  int evaluations = 0;          ///< solves of T(alpha): ladder, boundary, Brent and curve
  double duration = 0.0;        ///< T(alpha) by spec.solver
  std::string resolve_status;   ///< spec.check_solver's time optimum at alpha
  double resolve_duration = 0.0, time_energy = 0.0;
  std::string energy_status;    ///< the energy optimum at alpha, T_catch free
  double energy_duration = 0.0, energy_energy = 0.0;
  double ball_t_catch = 0.0;
  /// The exact verdicts at alpha, T_catch = the ball's: "feasible",
  /// "infeasible" or "undecided", keyed "N=15", "N=50", "b_init=1e-06", "b_init=10".
  std::map<std::string, std::string> verdicts;
  std::map<std::string, double> least_durations;  ///< the oracle's T_min per verdict key

  std::string label() const { return problem + ";" + torque_limits; }
};

/// One calibration: base is the ball scenario as loaded for the problem and
/// limit set. Each solve is appended to records.
CalibrationCase calibrateTorqueScale(const Scenario& base, const std::string& problem, const CalibrationSpec& spec,
                                     std::vector<StudyRecord>& records);

/// Every case of the spec: problems x torque_limits.
std::vector<CalibrationCase> runCalibrationStudy(const CalibrationSpec& spec, std::vector<StudyRecord>& records);

/// The key of a verdict in CalibrationCase::verdicts.
std::string feasibilityKey(const std::string& name, double value);

}  // namespace catchopt::experiments
