// The reduced session allocates nothing after prepare() and its first solve:
// updated numbers, cold and warm solves (a shrinking horizon's samples), on
// the report's torque-only problem with T_catch and on the default problem
// (speed limits, safe scheme, viscous friction's first convex step).
#include <gtest/gtest.h>

#include "catchopt/solvers/reduced_solver.hpp"
#include "catchopt/test_support/session_allocations.hpp"

namespace catchopt {
namespace {

TEST(ReducedAllocations, SessionSolvesAllocateNothing) {
  for (const bool report_problem : {true, false}) {
    ReducedSolver reduced;
    EXPECT_EQ(testing::sessionSolveAllocations(reduced, report_problem), 0) << (report_problem ? "report's problem" : "default problem");
  }
}

}  // namespace
}  // namespace catchopt
