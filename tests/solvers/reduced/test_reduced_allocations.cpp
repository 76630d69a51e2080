// The reduced session allocates nothing after prepare() and its first solve:
// updated numbers, cold and warm solves (a shrinking horizon's samples), on
// the report's torque-only problem with T_catch and on the default problem
// (speed limits, safe scheme, viscous friction's first convex step).
#include <gtest/gtest.h>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/reduced_solver.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "catchopt/test_support/allocation_counter.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt {
namespace {

TEST(ReducedAllocations, SessionSolvesAllocateNothing) {
  for (const bool report : {true, false}) {
    for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
      SCOPED_TRACE(std::string(toString(objective)) + (report ? " report" : " default"));
      PathParameterSettings settings = report ? testing::torqueOnlySettings() : PathParameterSettings{};
      if (report && objective != PathObjective::kTime) settings.t_catch = 0.2;
      auto problem = makePathParameterProblem(testing::referenceData(objective, 30, settings), {objective});
      std::vector<PathParameterData> samples;
      for (int k = 1; k <= 3; ++k) {
        PathParameterSettings next = settings;
        next.s_begin = 0.01 * k;
        next.b_init = 0.5 * k;
        if (next.t_catch) *next.t_catch -= 0.003 * k;
        samples.push_back(testing::referenceData(objective, 30, next));
      }
      ReducedSolver reduced;
      auto session = reduced.prepare(*problem);
      SolveResult previous = session->solve();  // sizes the result
      ASSERT_EQ(previous.status, SolveStatus::kOptimal) << previous.message;
      for (const PathParameterData& data : samples) {
        const long before = test::allocationCount();
        ASSERT_TRUE(problem->update(data));
        session->setWarmStart(previous);
        const SolveResult& result = session->solve();
        const long allocations = test::allocationCount() - before;
        ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
        EXPECT_EQ(allocations, 0);
        session->clearWarmStart();
        const long before_cold = test::allocationCount();
        const SolveResult& cold = session->solve();
        EXPECT_EQ(test::allocationCount() - before_cold, 0);
        ASSERT_EQ(cold.status, SolveStatus::kOptimal);
        previous = cold;
      }
    }
  }
}

}  // namespace
}  // namespace catchopt
