#pragma once
// Summary tables of a sweep, in the manner of the OSQP benchmarks
// (Stellato et al., "OSQP: an operator splitting solver for quadratic
// programs", 2020, sec. 6): per backend and objective, the success rate,
// the shifted geometric mean of the solve time, the objective gap to the
// best backend on the same instance, the largest constraint violation and
// the verdicts that the exact reachability oracle contradicts.

#include <string>
#include <vector>

#include "catchopt/experiments/result_store.hpp"

namespace catchopt::experiments {

struct SolverComparisonRow {
  std::string solver;
  std::string objective;
  int cells = 0;
  int optimal = 0;
  int infeasible = 0;
  int other = 0;  ///< iteration_limit, solver_error, verification_failed, ...
  /// Shifted geometric mean of solve_ms over all cells of the row:
  /// exp(mean(log(t + shift))) - shift, shift = 1 ms.
  double shifted_geomean_solve_ms = 0.0;
  /// Relative gap (f - f_best) / max(|f_best|, 1e-12) over the instances on
  /// which this row and at least one other row are optimal; NaN if none.
  double median_objective_gap = 0.0;
  double max_objective_gap = 0.0;
  /// Largest relative torque-limit violation of the verifier over optimal cells.
  double max_relative_violation = 0.0;
  /// Reported infeasible where the oracle proves the problem feasible.
  int false_infeasible = 0;
  /// Reported optimal where the oracle proves the problem infeasible.
  int false_feasible = 0;
  /// Cells with an oracle verdict.
  int oracle_cells = 0;
  /// Medians over the optimal cells of the duration T [s] and the
  /// normalized energy E [s]; NaN if none.
  double median_duration_s = 0.0;
  double median_energy_s = 0.0;
  /// Optimal cells with a T_catch constraint, and those where it is active
  /// (T >= (1 - 1e-4) T_catch).
  int t_catch_cells = 0;
  int t_catch_active = 0;
};

/// Shift of the shifted geometric mean [ms].
inline constexpr double kSolveTimeShiftMs = 1.0;

/// Rows sorted by objective, then solver. An instance is a cell's
/// parameters without "solver" and without backend options.
std::vector<SolverComparisonRow> compareSolvers(const ResultStore& store);

/// Writes the comparison as a markdown table (with a note on the columns).
void writeSolverComparison(const ResultStore& store, const std::string& markdown_path);

/// Writes one markdown row per cell (its parameters, status, T, E, objective,
/// iterations, solve time, oracle verdict), at most max_rows rows.
void writeCellTable(const ResultStore& store, const std::string& markdown_path, int max_rows = 500);

}  // namespace catchopt::experiments
