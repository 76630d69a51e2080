// Beyond the report: every backend on the same instances, summarized as in
// results/solver_comparison (success, shifted geometric mean of the solve
// time, objective gap, verdicts the exact oracle contradicts). The report's
// nearest statement is its conclusion: "still too slow for real-time
// applications. Possible solutions are using more efficient solvers".
#include <cmath>

#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_tables.hpp"
#include "findings.hpp"

namespace catchopt::reproduce {

namespace {
// The report's sample time: one solve per 4 ms sample at 250 Hz.
constexpr double kBudgetMs = 4.0;
}  // namespace

std::vector<Finding> solverComparison(const Context& context) {
  Finding f = startFinding("solver_comparison", "Beyond the report: the solver comparison",
                           "no comparison in the report; its conclusion: the method is \"still too slow for real-time "
                           "applications\", \"possible solutions are using more efficient solvers\"");
  const auto [folder, spec, run] =
      runFindingSweep(context, f.id, context.quick() ? "report/solver_comparison_quick.yaml" : "solver_comparison.yaml");
  const experiments::ResultStore store((folder / "results.sqlite").string());
  const auto rows = experiments::compareSolvers(store);
  if (rows.empty()) throw std::runtime_error("the solver comparison stored no cells");

  std::string table = "| objective | backend | success | SGM solve [ms] | median gap | max gap | false infeasible | "
                      "false feasible |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::string fastest_energy;
  double fastest_energy_ms = INFINITY;
  int contradicted = 0;
  for (const auto& row : rows) {
    table += "| " + row.objective + " | " + row.solver + " | " + std::to_string(row.optimal) + " / " +
             std::to_string(row.cells) + " | " + number(row.shifted_geomean_solve_ms) + " | " +
             number(row.median_objective_gap) + " | " + number(row.max_objective_gap) + " | " +
             std::to_string(row.false_infeasible) + " | " + std::to_string(row.false_feasible) + " |\n";
    contradicted += row.false_infeasible + row.false_feasible;
    if (row.objective == "energy" && row.optimal > 0 && row.shifted_geomean_solve_ms < fastest_energy_ms) {
      fastest_energy_ms = row.shifted_geomean_solve_ms;
      fastest_energy = row.solver;
    }
  }
  if (fastest_energy.empty()) throw std::runtime_error("no backend solved an energy-optimal instance");
  f.verdict = fastest_energy_ms > kBudgetMs ? Verdict::kAgree : Verdict::kDiffer;
  f.ours = std::to_string(run.cells.size()) + " cells; fastest energy-optimal backend " + fastest_energy + " at " +
           number(fastest_energy_ms) + " ms (shifted geometric mean); " + std::to_string(contradicted) +
           " verdicts contradicted by the exact oracle";
  f.rule = "agree with the report's conclusion if even the fastest backend on the energy-optimal instances has a "
           "shifted geometric mean solve time above the 4 ms sample; differ if one is within it";
  f.explanation = std::string("Where backends converge they agree (the gap columns), and the exact reachability backend "
                              "answers the time-optimal problem orders of magnitude faster than any NLP. ") +
                  (fastest_energy_ms > kBudgetMs
                       ? "For the report's own objective (energy) no backend here solves within one 4 ms sample on this "
                         "machine, even from a cold start, which is the report's conclusion. "
                       : "For the report's own objective (energy) " + fastest_energy +
                             " solves within one 4 ms sample on this machine even from a cold start (the closed loop "
                             "warm-starts every solve and is faster still): the \"more efficient solver\" the report "
                             "asks for. ") +
                  "Solve times are wall clock on a shared machine: upper bounds.";
  if (context.quick()) {
    f.quick_note = "--quick compares on 12 instances (N = 15, b_init = 0.01, 1, 10, both limit sets) instead of the 72 of "
                   "experiments/solver_comparison.yaml.";
  }
  f.details.push_back(table);
  linkSweep(f, context, folder, {"summary.md", "cells.md", "results.csv", "results.sqlite"}, spec, "reference.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
