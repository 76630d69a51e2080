// Cross-backend consistency (in the manner of Ceres' system tests and
// TOPP-RA's test_solver.cpp): every problem below is solved by every
// registered backend that accepts it (asked of the registry with
// backendsAccepting(), so a backend registered later is tested here the day
// it registers). Where a backend reports optimal, its objective (recomputed
// by the problem, never a backend's penalized cost) agrees with the known
// optimum or with the reference backend's, and its point passes the
// independent checks: the path verifier for path-parameter problems, the
// bound and row violations for the others.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

/// Relative agreement of objectives between backends: every backend stops at
/// a relative tolerance <= 1e-7 in its own measure (Ipopt and ipm tol 1e-8,
/// NLopt xtol_rel 1e-12, Ceres constraint tolerance 1e-7), which bounds the
/// objective error well below this.
constexpr double kAgreement = 1e-5;
/// Largest bound or row violation of a claimed optimum, relative to max(1, |bound|).
constexpr double kFeasibility = 1e-6;
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct ProblemCase {
  std::string label;
  std::function<std::unique_ptr<NonlinearProgram>()> make;
  /// The optimum where known in closed form; NaN: the reference backend's.
  double optimum = kUnknown;
  bool feasible = true;
};

template <class Problem>
std::function<std::unique_ptr<NonlinearProgram>()> small() {
  return [] { return std::make_unique<Problem>(); };
}

std::function<std::unique_ptr<NonlinearProgram>()> path(std::function<PathParameterData()> data,
                                                        PathObjective objective) {
  return [data, objective] { return makePathParameterProblem(data(), {objective}); };
}

PathParameterData gravityAboveTorqueLimit() {
  // One joint on a line, gravity torque 5 Nm, |tau| <= 1 Nm: tau = m a + g
  // <= 1 forces a <= -4 / m < 0 on every interval, so b_1 = b_0 + 2 a_0 ds < 0
  // from rest: provably infeasible.
  PathParameterData data = doubleIntegratorData(11, 0.8, 0.5, 1.0);
  data.g_mid.setConstant(5.0);
  data.g_grid.setConstant(5.0);
  return data;
}

const std::vector<ProblemCase>& problemCases() {
  // Double integrator: length 0.8, inertia 0.5, |tau| <= 2: bang-bang time
  // T = 2 sqrt(L / (tau_max / m)).
  static const double bang_bang = 2.0 * std::sqrt(0.8 / (2.0 / 0.5));
  static const std::vector<ProblemCase> cases = {
      {"reference_time_N10", path([] { return referenceData(PathObjective::kTime, 10); }, PathObjective::kTime)},
      {"reference_time_N20", path([] { return referenceData(PathObjective::kTime, 20); }, PathObjective::kTime)},
      {"reference_energy_N10", path([] { return referenceData(PathObjective::kEnergy, 10); }, PathObjective::kEnergy)},
      {"reference_energy_N20", path([] { return referenceData(PathObjective::kEnergy, 20); }, PathObjective::kEnergy)},
      {"double_integrator_time", path([] { return doubleIntegratorData(21, 0.8, 0.5, 2.0); }, PathObjective::kTime), bang_bang},
      {"gravity_above_torque_limit", path(gravityAboveTorqueLimit, PathObjective::kTime), kUnknown, false},
      {"hs071", small<Hs071>(), Hs071::kOptimum},
      {"disc_least_squares", small<DiscLeastSquares>(), DiscLeastSquares::optimum()},
      {"simplex_projection", small<SimplexProjection>(), SimplexProjection::kOptimum},
      {"infeasible_disc", small<InfeasibleDisc>(), kUnknown, false},
  };
  return cases;
}

struct CrossCase {
  std::size_t problem;  ///< index into problemCases()
  std::string backend;
};

/// Every (problem, backend) pair the registry offers: the listing the TEST_P
/// is instantiated from.
std::vector<CrossCase> crossCases() {
  std::vector<CrossCase> cases;
  for (std::size_t p = 0; p < problemCases().size(); ++p) {
    for (const std::string& backend : backendsAccepting(*problemCases()[p].make())) cases.push_back({p, backend});
  }
  return cases;
}

/// Largest bound or row violation of x, each relative to max(1, |bound|).
double maxViolation(const NonlinearProgram& problem, const Eigen::VectorXd& x) {
  const int n = problem.numVariables(), m = problem.numConstraints();
  Eigen::VectorXd x_lower(n), x_upper(n), g_lower(m), g_upper(m), g(m);
  problem.variableBounds(x_lower, x_upper);
  problem.constraintBounds(g_lower, g_upper);
  problem.constraints(x, g);
  auto violation = [](double value, double lower, double upper) {
    double worst = 0.0;
    if (lower > -kInfinity) worst = std::max(worst, (lower - value) / std::max(1.0, std::abs(lower)));
    if (upper < kInfinity) worst = std::max(worst, (value - upper) / std::max(1.0, std::abs(upper)));
    return worst;
  };
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, violation(x[i], x_lower[i], x_upper[i]));
  for (int k = 0; k < m; ++k) worst = std::max(worst, violation(g[k], g_lower[k], g_upper[k]));
  return worst;
}

/// Solves and checks the point independently: the path verifier (which
/// downgrades a failed optimum) or the violation of bounds and rows.
SolveResult solveAndVerify(const std::string& backend, const NonlinearProgram& problem) {
  SolveResult result = makeSolver(backend)->solve(problem);
  if (const PathParameterProblem* path_problem = problem.structure().path_parameter; path_problem != nullptr) {
    verifyAndDowngrade(*path_problem, result);
  } else if (result.status == SolveStatus::kOptimal) {
    EXPECT_LE(maxViolation(problem, result.x), kFeasibility) << backend;
  }
  return result;
}

/// The optimum the backends must agree with: the closed form, or else the
/// verified optimum of the first registered backend that reaches one.
double referenceOptimum(const ProblemCase& problem_case) {
  if (!std::isnan(problem_case.optimum)) return problem_case.optimum;
  static std::map<std::string, double> cache;
  if (const auto found = cache.find(problem_case.label); found != cache.end()) return found->second;
  const std::unique_ptr<NonlinearProgram> problem = problem_case.make();
  double optimum = kUnknown;
  for (const std::string& backend : backendsAccepting(*problem)) {
    const SolveResult result = solveAndVerify(backend, *problem);
    if (result.status == SolveStatus::kOptimal) {
      optimum = result.objective_value;
      break;
    }
  }
  return cache[problem_case.label] = optimum;
}

class EveryBackend : public ::testing::TestWithParam<CrossCase> {};

TEST_P(EveryBackend, AgreesOnTheOptimumAndPassesTheChecks) {
  const ProblemCase& problem_case = problemCases()[GetParam().problem];
  const std::unique_ptr<NonlinearProgram> problem = problem_case.make();
  const SolveResult result = solveAndVerify(GetParam().backend, *problem);
  // A claimed optimum that fails the verifier is a defect in every case.
  EXPECT_NE(result.status, SolveStatus::kVerificationFailed) << result.message;
  if (!problem_case.feasible) {
    std::cout << "[ infeasible ] " << GetParam().backend << ": " << toString(result.status) << " (" << result.message
              << ")\n";
    EXPECT_NE(result.status, SolveStatus::kOptimal) << result.message;
    EXPECT_FALSE(result.message.empty());
    return;
  }
  // These problems are well posed with a unique optimum: a backend that
  // accepts one and does not solve it has regressed.
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << toString(result.status) << ": " << result.message;
  const double expected = referenceOptimum(problem_case);
  ASSERT_TRUE(std::isfinite(expected));
  EXPECT_NEAR(result.objective_value, expected, kAgreement * std::max(1.0, std::abs(expected)));
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryBackend, ::testing::ValuesIn(crossCases()),
                         [](const ::testing::TestParamInfo<CrossCase>& info) {
                           return problemCases()[info.param.problem].label + "_" + info.param.backend;
                         });

TEST(CrossBackend, EveryBackendTakesPartSomewhere) {
  // A built-in backend that accepts none of the problems above would go
  // untested here.
  const std::vector<CrossCase> cases = crossCases();
  for (const std::string& backend : availableSolvers()) {
    const bool listed = std::any_of(cases.begin(), cases.end(), [&](const CrossCase& c) { return c.backend == backend; });
    EXPECT_TRUE(listed) << backend;
  }
}

TEST(CrossBackend, RefusalsAreStatusesWithReasons) {
  // HS071 has a general objective: Ceres refuses; MMA refuses its equality;
  // the reachability backend refuses anything but a time-optimal path problem.
  const Hs071 hs071;
  const SolveResult ceres = makeSolver("ceres")->solve(hs071);
  EXPECT_EQ(ceres.status, SolveStatus::kUnsupported);
  EXPECT_NE(ceres.message.find("least-squares"), std::string::npos);
  const SolveResult reachability = makeSolver("reachability")->solve(hs071);
  EXPECT_EQ(reachability.status, SolveStatus::kUnsupported);
  EXPECT_NE(reachability.message.find("only solves path_parameter problems"), std::string::npos)
      << reachability.message;
  auto mma = makeSolver("nlopt");
  mma->setOption("algorithm", "mma");
  EXPECT_EQ(mma->solve(hs071).status, SolveStatus::kUnsupported);
  // The default path layout has the dynamics equalities: MMA refuses it too,
  // and takes the eliminated layout (NloptMmaOnTheEliminatedLayout).
  const PathParameterData data = referenceData(PathObjective::kTime, 10);
  EXPECT_EQ(mma->solve(*makePathParameterProblem(data, {PathObjective::kTime})).status, SolveStatus::kUnsupported);
}

TEST(CrossBackend, NloptMmaOnTheEliminatedLayoutIsNeverAWrongOptimum) {
  // MMA ends slightly infeasible on the path problems, so it is only held to
  // "never a wrong optimum"; where it claims one, it agrees.
  PathProblemOptions eliminated;
  eliminated.eliminate_acceleration = true;
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    const auto problem = makePathParameterProblem(referenceData(objective, 10), {objective}, eliminated);
    auto mma = makeSolver("nlopt");
    mma->setOption("algorithm", "mma");
    mma->setOption("max_evaluations", "500");
    SolveResult result = mma->solve(*problem);
    verifyAndDowngrade(*problem, result);
    EXPECT_NE(result.status, SolveStatus::kVerificationFailed) << result.message;
    if (result.status != SolveStatus::kOptimal) continue;
    const SolveResult reference = makeSolver("ipopt")->solve(*makePathParameterProblem(referenceData(objective, 10), {objective}));
    ASSERT_EQ(reference.status, SolveStatus::kOptimal);
    EXPECT_NEAR(result.objective_value, reference.objective_value, kAgreement * std::abs(reference.objective_value));
  }
}

}  // namespace
}  // namespace catchopt::testing
