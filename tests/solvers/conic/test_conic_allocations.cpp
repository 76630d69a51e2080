// The conic session allocates nothing after prepare() and its first solve:
// updated numbers, cold and warm solves (a shrinking horizon's samples).
#include <gtest/gtest.h>

#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/test_support/session_allocations.hpp"

namespace catchopt {
namespace {

TEST(ConicAllocations, SessionSolvesAllocateNothing) {
  ConicSolver conic;
  EXPECT_EQ(testing::sessionSolveAllocations(conic, /*report_problem=*/true), 0);
}

}  // namespace
}  // namespace catchopt
