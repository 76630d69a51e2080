// The ipm session (SolverSession): prepared once, solved after in-place
// updates of the problem, it gives bit for bit what Solver::solve() gives on
// a problem built afresh, warm start included; a structure change is
// noticed rather than answered wrongly.
#include <gtest/gtest.h>

#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/solver_session.hpp"

namespace catchopt {
namespace {

// The reference problem on the shrinking grid from s_begin with b_init.
PathParameterData shrunk(PathObjective objective, int num_points, double s_begin, double b_init) {
  PathParameterSettings settings;
  settings.s_begin = s_begin;
  settings.b_init = b_init;
  return testing::referenceData(objective, num_points, settings);
}

void expectSameResult(const SolveResult& a, const SolveResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective_value, b.objective_value);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_TRUE(a.x == b.x);
  EXPECT_TRUE(a.multipliers == b.multipliers);
  EXPECT_TRUE(a.lower_bound_multipliers == b.lower_bound_multipliers);
  EXPECT_TRUE(a.upper_bound_multipliers == b.upper_bound_multipliers);
  EXPECT_EQ(a.diagnostics, b.diagnostics);
}

TEST(IpmSession, UpdatedProblemSolvesAsAFreshOne) {
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    SCOPED_TRACE(std::string(toString(objective)));
    InteriorPointSolver solver;
    auto problem = makePathParameterProblem(shrunk(objective, 15, 0.0, 0.0), {objective});
    auto session = solver.prepare(*problem);
    SolveResult previous;
    for (int step = 0; step < 6; ++step) {
      const double s_begin = 0.05 * step, b_init = 0.2 * step;
      const PathParameterData data = shrunk(objective, 15, s_begin, b_init);
      ASSERT_TRUE(problem->update(data));
      auto fresh = makePathParameterProblem(data, {objective});
      InteriorPointSolver reference;
      if (step > 0) {
        session->setWarmStart(previous);
        reference.setWarmStart(previous);
      }
      const SolveResult& ours = session->solve();
      const SolveResult theirs = reference.solve(*fresh);
      ASSERT_EQ(theirs.status, SolveStatus::kOptimal) << theirs.message;
      EXPECT_EQ(ours.diagnostics.at("ipm.warm_start"), step > 0 ? 1.0 : 0.0);
      expectSameResult(ours, theirs);
      previous = ours;
    }
  }
}

TEST(IpmSession, StructureChangeIsRefusedByTheProblem) {
  auto problem = makePathParameterProblem(shrunk(PathObjective::kEnergy, 15, 0.0, 0.0), {PathObjective::kEnergy});
  const PathParameterData before = problem->data();
  EXPECT_FALSE(problem->update(shrunk(PathObjective::kEnergy, 16, 0.0, 0.0)));  // N
  EXPECT_EQ(problem->data().num_points, before.num_points);
  EXPECT_TRUE(problem->data().m_mid == before.m_mid);
}

// A change of which variables are fixed (b_init = 0 fixes e_0 too) keeps
// the slack layout: the session goes on, and still matches a fresh solve.
TEST(IpmSession, FixedVariablesMayChangeBetweenSolves) {
  InteriorPointSolver solver;
  auto problem = makePathParameterProblem(shrunk(PathObjective::kEnergy, 20, 0.1, 0.5), {PathObjective::kEnergy});
  auto session = solver.prepare(*problem);
  SolveResult previous;
  for (double b_init : {0.5, 0.0, 0.7}) {
    const PathParameterData data = shrunk(PathObjective::kEnergy, 20, 0.1, b_init);
    ASSERT_TRUE(problem->update(data));
    InteriorPointSolver reference;
    // The session starts from its previous optimum by itself.
    if (previous.hasSolution()) reference.setWarmStart(previous);
    auto fresh = makePathParameterProblem(data, {PathObjective::kEnergy});
    const SolveResult& ours = session->solve();
    expectSameResult(ours, reference.solve(*fresh));
    previous = ours;
  }
}

// OSQP's warm start: the same numbers again start from the optimum and
// take fewer iterations; clearWarmStart() gives the cold solve back.
TEST(IpmSession, AnOptimumWarmStartsTheNextSolve) {
  InteriorPointSolver solver;
  auto problem = makePathParameterProblem(shrunk(PathObjective::kTimeEnergy, 30, 0.2, 1.0), {PathObjective::kTimeEnergy});
  auto session = solver.prepare(*problem);
  const SolveResult cold = session->solve();
  ASSERT_EQ(cold.status, SolveStatus::kOptimal) << cold.message;
  EXPECT_EQ(cold.diagnostics.at("ipm.warm_start"), 0.0);
  const SolveResult& warm = session->solve();
  ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
  EXPECT_EQ(warm.diagnostics.at("ipm.warm_start"), 1.0);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.objective_value, cold.objective_value, 1e-8 * cold.objective_value);
  session->clearWarmStart();
  expectSameResult(session->solve(), cold);
}

TEST(IpmSession, BadStartPointIsAnInvalidProblem) {
  InteriorPointSolver solver;
  auto problem = makePathParameterProblem(shrunk(PathObjective::kEnergy, 15, 0.0, 0.0), {PathObjective::kEnergy});
  auto session = solver.prepare(*problem);
  const SolveResult& result = session->solve(Eigen::VectorXd::Zero(3));
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_FALSE(result.hasSolution());
  EXPECT_EQ(session->solve().status, SolveStatus::kOptimal);
}

}  // namespace
}  // namespace catchopt
