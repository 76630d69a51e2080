#pragma once
// The checks the backend tests share on the small problems of
// small_problems.hpp (their known optima) and on option refusals. GoogleTest
// assertions: for test programs only.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {

/// HS071 solved: optimal, f* to objective_tolerance and the optimal point
/// (1, 4.74299963, 3.82114998, 1.37940829) to x_tolerance.
inline void expectHs071Optimum(const SolveResult& result, double objective_tolerance, double x_tolerance) {
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, Hs071::kOptimum, objective_tolerance);
  EXPECT_NEAR(result.x[1], 4.74299963, x_tolerance);
  EXPECT_NEAR(result.x[2], 3.82114998, x_tolerance);
  EXPECT_NEAR(result.x[3], 1.37940829, x_tolerance);
  EXPECT_GT(result.iterations, 0);
}

/// The simplex projection solved: optimal, f* to 1e-7, x = (0.75, 0.25, 0)
/// to 1e-6 with the active bound x2 = 0 to zero_tolerance.
inline void expectSimplexProjectionOptimum(const SolveResult& result, double zero_tolerance) {
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, SimplexProjection::kOptimum, 1e-7);
  EXPECT_NEAR(result.x[0], 0.75, 1e-6);
  EXPECT_NEAR(result.x[1], 0.25, 1e-6);
  EXPECT_NEAR(result.x[2], 0.0, zero_tolerance);
}

/// Every (key, value) is refused by setOption with an InputError.
inline void expectOptionsRefused(Solver& solver, const std::vector<std::pair<std::string, std::string>>& settings) {
  for (const auto& [key, value] : settings) {
    EXPECT_THROW(solver.setOption(key, value), InputError) << key << " = " << value;
  }
}

}  // namespace catchopt::testing
