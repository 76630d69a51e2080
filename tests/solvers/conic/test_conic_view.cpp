// The conic view (problems/conic_program.hpp) against the NLP view: the same
// objective at the same profile, and the same optimum on the reference
// problems and on random paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/conic_program.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt {
namespace {

// Both programs solved to optimal, at one optimum (to 1e-9 relative).
void expectOneOptimum(const ConicProgram& first, const ConicProgram& second) {
  ConicInteriorPoint first_method, second_method;
  const ConicSolution& a = first_method.solve(first);
  const ConicSolution& b = second_method.solve(second);
  ASSERT_EQ(a.status, ConicStatus::kOptimal);
  ASSERT_EQ(b.status, ConicStatus::kOptimal);
  EXPECT_NEAR(a.primal_objective, b.primal_objective, 1e-9 * std::abs(b.primal_objective));
}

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

TEST(ConicView, EnergyConeStatesTheTorqueNormInAtMostThreeTailRows) {
  // The energy cone's tail 2 sqrt(2 ds) tau_i / tau_max (six rows for the
  // IRB 120) is stated by the triangular factor of its affine map, at most
  // three rows (the free b's and the constant): at pack()'s point, where w_i
  // lies on its cone's boundary, u0 = ||u1|| must hold on every energy cone,
  // which it does only if the rows reproduce ||tau_i / tau_max|| (before and
  // after an update of the numbers).
  PathParameterSettings settings;  // the defaults: speed limits, safe scheme, viscous tangent
  const int N = 20;
  PathConicView view(testing::referenceData(PathObjective::kEnergy, N, settings), {PathObjective::kEnergy});
  const auto check = [&](const char* when) {
    const ConicProgram& p = view.program();
    Eigen::VectorXd b(N);
    for (int i = 0; i < N; ++i) b[i] = 0.5 + 4.0 * std::sin(3.14159265358979 * i / (N - 1.0));
    b[0] = view.data().b_init;
    if (view.data().b_end) b[N - 1] = *view.data().b_end;
    Eigen::VectorXd x(p.numVariables());
    view.pack(b, x);
    const Eigen::VectorXd s = p.h - p.G * x;
    int row = p.num_linear, energy_cones = 0;
    for (const int dim : p.cone_dims) {
      if (dim > 3) {  // the speed and time cones are Q^3
        ++energy_cones;
        EXPECT_LE(dim, 5) << when;
        EXPECT_NEAR(s[row], s.segment(row + 1, dim - 1).norm(), 1e-12 * s[row]) << when << ", row " << row;
      }
      row += dim;
    }
    EXPECT_EQ(energy_cones, N - 1) << when;
    EXPECT_EQ(row, p.numRows());
  };
  check("as built");
  settings.s_begin = 0.05;
  settings.b_init = 1.5;
  ASSERT_TRUE(view.update(testing::referenceData(PathObjective::kEnergy, N, settings)));
  check("updated");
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
  expectOneOptimum(view.program(), fresh.program());
  EXPECT_EQ(view.program().c, fresh.program().c);
  EXPECT_FALSE(view.update(testing::referenceData(PathObjective::kEnergy, 21, settings)));
}

TEST(ConicView, UpdateFromTheProblemIsUpdateFromItsData) {
  // A session updates its view from the problem, whose data the problem
  // has validated: the same program to the bit as update(data), and the
  // same refusal of another structure.
  PathParameterSettings settings;  // the defaults: speed limits, safe scheme
  auto problem = makePathParameterProblem(testing::referenceData(PathObjective::kEnergy, 20, settings),
                                          {PathObjective::kEnergy});
  PathConicView from_problem(*problem), from_data(*problem);
  settings.s_begin = 0.05;
  settings.b_init = 1.5;
  ASSERT_TRUE(problem->update(testing::referenceData(PathObjective::kEnergy, 20, settings)));
  ASSERT_TRUE(from_problem.update(*problem));
  ASSERT_TRUE(from_data.update(problem->data()));
  EXPECT_EQ(from_problem.program().h, from_data.program().h);
  EXPECT_EQ(from_problem.program().c, from_data.program().c);
  const auto& g = from_problem.program().G;
  const auto& other = from_data.program().G;
  ASSERT_EQ(g.nonZeros(), other.nonZeros());
  EXPECT_TRUE(std::equal(g.valuePtr(), g.valuePtr() + g.nonZeros(), other.valuePtr()));
  auto longer = makePathParameterProblem(testing::referenceData(PathObjective::kEnergy, 21, settings),
                                         {PathObjective::kEnergy});
  EXPECT_FALSE(from_problem.update(*longer));
}

TEST(ConicView, SpareRowSlotsRepeatKeptRowsAndLeaveTheOptimum) {
  // A view solved once has no spare slots; one that is updated has
  // spare_row_slots per interval (or every row of the interval, if fewer),
  // each a repeat of a kept row: the same feasible set, so the same optimum.
  for (const Discretization scheme : {Discretization::kSafe, Discretization::kMidpoint}) {
    PathParameterSettings settings;
    settings.discretization = scheme;
    const PathParameterData data = testing::referenceData(PathObjective::kEnergy, 30, settings);
    const PathConicView tight(data, {PathObjective::kEnergy}, defaultPathConstraints(), 0);
    const PathConicView spare(data, {PathObjective::kEnergy});
    ASSERT_EQ(spare.spareRowSlots(), PathConicView::kDefaultSpareRowSlots);
    const int intervals = data.numIntervals();
    EXPECT_GT(spare.program().num_linear, tight.program().num_linear);
    EXPECT_LE(spare.program().num_linear - tight.program().num_linear,
              PathConicView::kDefaultSpareRowSlots * intervals);
    EXPECT_EQ(spare.program().numRows() - spare.program().num_linear,
              tight.program().numRows() - tight.program().num_linear);  // the cones are the same
    expectOneOptimum(tight.program(), spare.program());
    // Every linear row of the spare view is one of the tight view's (as a
    // set of half-planes, compared row by row on the dense rows).
    const Eigen::MatrixXd tight_rows = Eigen::MatrixXd(tight.program().G).topRows(tight.program().num_linear);
    const Eigen::MatrixXd spare_rows = Eigen::MatrixXd(spare.program().G).topRows(spare.program().num_linear);
    for (int r = 0; r < spare.program().num_linear; ++r) {
      bool found = false;
      for (int t = 0; t < tight.program().num_linear && !found; ++t) {
        found = (spare_rows.row(r) - tight_rows.row(t)).norm() == 0.0 &&
                spare.program().h[r] == tight.program().h[t];
      }
      EXPECT_TRUE(found) << "spare view row " << r << " is not a row of the tight view";
    }
  }
  const PathParameterData data = testing::referenceData(PathObjective::kEnergy, 10);
  EXPECT_THROW(PathConicView(data, {PathObjective::kEnergy}, defaultPathConstraints(), -1), InputError);
}

TEST(ConicView, AOneOffSolveAndASessionEndAtOneOptimum) {
  // Solver::solve states the view without spare slots, a session with them.
  const PathParameterData data = testing::referenceData(PathObjective::kEnergy, 40);
  auto problem = makePathParameterProblem(data, {PathObjective::kEnergy});
  ConicSolver conic;
  const SolveResult one_off = conic.solve(*problem);
  auto session = conic.prepare(*problem);
  const SolveResult& in_session = session->solve();
  ASSERT_EQ(one_off.status, SolveStatus::kOptimal) << one_off.message;
  ASSERT_EQ(in_session.status, SolveStatus::kOptimal) << in_session.message;
  EXPECT_NEAR(one_off.objective_value, in_session.objective_value, 1e-9 * in_session.objective_value);
  EXPECT_LT((one_off.x - in_session.x).lpNorm<Eigen::Infinity>(), 1e-5 * in_session.x.lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace catchopt
