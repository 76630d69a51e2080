#pragma once
// Whether a backend's session allocates nothing after prepare() and its first solve:
// updated numbers, warm and cold solves of a shrinking horizon's samples
// (s_begin, b_init and T_catch moved), for the three objectives. Shared by
// the allocation tests of the path-parameter backends (conic, reduced).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "catchopt/test_support/allocation_counter.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt::testing {

/// The allocations made by the updates and solves after each objective's
/// first solve, summed (a failed solve is a test failure of its own).
/// report_problem: the report's torque-only problem with T_catch = 0.2 s for
/// energy and time-energy; otherwise the default problem (speed limits, the
/// safe scheme, the first convex step of viscous friction), no T_catch.
inline long sessionSolveAllocations(Solver& solver, bool report_problem) {
  long total = 0;
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    SCOPED_TRACE(std::string(toString(objective)) + (report_problem ? ", report's problem" : ", default problem"));
    PathParameterSettings settings = report_problem ? torqueOnlySettings() : PathParameterSettings{};
    if (report_problem && objective != PathObjective::kTime) settings.t_catch = 0.2;
    auto problem = makePathParameterProblem(referenceData(objective, 30, settings), {objective});
    std::vector<PathParameterData> samples;
    for (int k = 1; k <= 3; ++k) {
      PathParameterSettings next = settings;
      next.s_begin = 0.01 * k;
      next.b_init = 0.5 * k;
      if (next.t_catch) *next.t_catch -= 0.003 * k;
      samples.push_back(referenceData(objective, 30, next));
    }
    auto session = solver.prepare(*problem);
    SolveResult previous = session->solve();  // sizes the result
    EXPECT_EQ(previous.status, SolveStatus::kOptimal) << previous.message;
    for (const PathParameterData& data : samples) {
      const long before = test::allocationCount();
      EXPECT_TRUE(problem->update(data));
      session->setWarmStart(previous);
      const SolveResult& result = session->solve();
      total += test::allocationCount() - before;
      EXPECT_EQ(result.status, SolveStatus::kOptimal) << result.message;
      session->clearWarmStart();
      const long before_cold = test::allocationCount();
      const SolveResult& cold = session->solve();
      total += test::allocationCount() - before_cold;
      EXPECT_EQ(cold.status, SolveStatus::kOptimal) << cold.message;
      previous = cold;
    }
  }
  return total;
}

}  // namespace catchopt::testing
