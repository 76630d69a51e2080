// The conic view (problems/conic_program.hpp) against the NLP view: the same
// objective at the same profile, and the same optimum on the reference
// problems and on random paths.
#include <gtest/gtest.h>

#include <random>

#include "catchopt/problems/conic_program.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt {
namespace {

TEST(ConicView, ObjectiveAtAProfileIsTheNlpViews) {
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    const PathParameterData data = testing::referenceData(objective, 25);
    auto problem = makePathParameterProblem(data, {objective});
    const PathConicView view(*problem);
    Eigen::VectorXd b(25), a(24);
    for (int i = 0; i < 25; ++i) b[i] = 20.0 * std::sin(3.14159265358979 * i / 24.0);
    b[0] = b[24] = 0.0;
    for (int i = 0; i < 24; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
    const Eigen::VectorXd x = problem->pack(a, b);
    EXPECT_NEAR(view.objectiveAt(b), problem->objective(x), 1e-12 * problem->objective(x));
    // pack() puts dt and w on their cone's boundary: c^T x is the objective.
    Eigen::VectorXd xc(view.program().numVariables());
    view.pack(b, xc);
    EXPECT_NEAR(view.program().c.dot(xc), problem->objective(x), 1e-12 * problem->objective(x));
    Eigen::VectorXd a_back, b_back;
    view.unpack(xc, a_back, b_back);
    EXPECT_LT((b_back - b).norm(), 1e-12);
  }
}

TEST(ConicView, OptimumOnRandomPathsIsTheNlpViews) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> curvature(-0.6, 0.6);
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  for (int trial = 0; trial < 6; ++trial) {
    const PathObjective objective = trial % 2 == 0 ? PathObjective::kEnergy : PathObjective::kTimeEnergy;
    PathParameterSettings settings = testing::torqueOnlySettings();
    settings.num_points = 25;
    settings.discretization = trial % 3 == 0 ? Discretization::kMidpoint : Discretization::kSafe;
    auto problem = makePathParameterProblem(
        buildPathParameterData(model, data, testing::referencePath(curvature(rng)), settings), {objective});
    ConicSolver conic;
    InteriorPointSolver ipm;
    SolveResult ours = conic.solve(*problem);
    SolveResult theirs = ipm.solve(*problem);
    verifyAndDowngrade(*problem, ours);
    ASSERT_EQ(ours.status, SolveStatus::kOptimal) << ours.message;
    ASSERT_EQ(theirs.status, SolveStatus::kOptimal) << theirs.message;
    EXPECT_NEAR(ours.objective_value, theirs.objective_value, 1e-6 * theirs.objective_value) << "trial " << trial;
  }
}

TEST(ConicView, UpdateKeepsTheStructureAndRefusesAnother) {
  PathParameterSettings settings = testing::torqueOnlySettings();
  settings.t_catch = 0.2;
  PathConicView view(testing::referenceData(PathObjective::kEnergy, 20, settings), {PathObjective::kEnergy});
  const Eigen::SparseMatrix<double, Eigen::RowMajor> pattern = view.program().G;
  settings.s_begin = 0.2;
  settings.b_init = 3.0;
  const PathParameterData next = testing::referenceData(PathObjective::kEnergy, 20, settings);
  ASSERT_TRUE(view.update(next));
  EXPECT_EQ(view.program().G.nonZeros(), pattern.nonZeros());
  // The updated view keeps its row slots (a fresh one may drop more
  // redundant rows): the same program up to redundant rows, so the same optimum.
  const PathConicView fresh(next, {PathObjective::kEnergy});
  ConicInteriorPoint updated_method, fresh_method;
  const ConicSolution& updated = updated_method.solve(view.program());
  const ConicSolution& reference = fresh_method.solve(fresh.program());
  ASSERT_EQ(updated.status, ConicStatus::kOptimal);
  ASSERT_EQ(reference.status, ConicStatus::kOptimal);
  EXPECT_NEAR(updated.primal_objective, reference.primal_objective, 1e-9 * std::abs(reference.primal_objective));
  EXPECT_EQ(view.program().c, fresh.program().c);
  EXPECT_FALSE(view.update(testing::referenceData(PathObjective::kEnergy, 21, settings)));
}

}  // namespace
}  // namespace catchopt
