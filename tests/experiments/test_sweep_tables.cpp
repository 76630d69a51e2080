#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_tables.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

void add(ResultStore& store, int index, const std::string& solver, int n, const std::string& status, double f,
         double solve_ms, const char* oracle) {
  CellRecord record;
  record.index = index;
  record.key = "N=" + std::to_string(n) + ";solver=" + solver;
  record.parameters_json = "{\"solver\":\"" + solver + "\",\"N\":" + std::to_string(n) + "}";
  record.status = status;
  record.result_json = "{\"status\":\"" + status + "\",\"solver\":\"" + solver +
                       "\",\"objective\":\"time\",\"objective_value\":" + std::to_string(f) +
                       ",\"solve_ms\":" + std::to_string(solve_ms) + ",\"oracle_feasible\":" + oracle +
                       ",\"duration_s\":" + std::to_string(f) + ",\"t_catch_active\":false}";
  store.insert(record);
}

TEST(SolverComparison, CountsGapsShiftedMeansAndOracleContradictions) {
  const auto folder = testing::scratchFolder("tables");
  ResultStore store((folder / "r.sqlite").string());
  // Two instances (N = 10, 20); "a" is best on both, "b" is 1 % worse on N = 10
  // and calls the feasible N = 20 infeasible; "c" claims an infeasible one optimal.
  add(store, 0, "a", 10, "optimal", 2.0, 1.0, "true");
  add(store, 1, "b", 10, "optimal", 2.02, 3.0, "true");
  add(store, 2, "a", 20, "optimal", 4.0, 7.0, "true");
  add(store, 3, "b", 20, "infeasible", 0.0, 15.0, "true");
  add(store, 4, "c", 30, "optimal", 1.0, 1.0, "false");
  const auto rows = compareSolvers(store);
  ASSERT_EQ(rows.size(), 3u);
  const SolverComparisonRow& a = rows[0];
  const SolverComparisonRow& b = rows[1];
  const SolverComparisonRow& c = rows[2];
  EXPECT_EQ(a.solver, "a");
  EXPECT_EQ(a.optimal, 2);
  EXPECT_DOUBLE_EQ(a.max_objective_gap, 0.0);
  // SGM with shift 1 ms: exp(mean(log(t + 1))) - 1 over 1 and 7 ms = sqrt(2 * 8) - 1 = 3.
  EXPECT_NEAR(a.shifted_geomean_solve_ms, 3.0, 1e-12);
  EXPECT_EQ(b.optimal, 1);
  EXPECT_EQ(b.infeasible, 1);
  EXPECT_NEAR(b.max_objective_gap, 0.01, 1e-9);
  EXPECT_NEAR(b.median_objective_gap, 0.01, 1e-9);
  EXPECT_EQ(b.false_infeasible, 1);
  EXPECT_EQ(b.false_feasible, 0);
  EXPECT_EQ(b.oracle_cells, 2);
  EXPECT_EQ(c.false_feasible, 1);
  EXPECT_DOUBLE_EQ(a.median_duration_s, 3.0);  // median of T = 2 and 4
  EXPECT_EQ(a.t_catch_cells, 2);
  EXPECT_EQ(a.t_catch_active, 0);
}

}  // namespace
}  // namespace catchopt::experiments
