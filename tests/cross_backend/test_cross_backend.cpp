// Cross-backend consistency (in the manner of Ceres' system tests): the same
// NonlinearProgram solved by every backend built into this binary; where they
// report optimal, their objectives (recomputed by the problem, never a
// backend's penalized cost) agree and the independent verifier passes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

/// Relative agreement of objectives between backends on the reference
/// problems: every backend stops at a relative tolerance <= 1e-7 in its own
/// measure (Ipopt tol 1e-8, NLopt xtol_rel 1e-8, Ceres constraint tolerance
/// 1e-7), which bounds the objective error well below this.
constexpr double kAgreement = 1e-5;

struct BackendCase {
  std::string label;
  /// Must report optimal on the reference problems (MMA is only held to
  /// "never a wrong optimum": it ends slightly infeasible on them).
  bool required;
  std::string solver;
  std::vector<std::pair<std::string, std::string>> options;
  PathProblemOptions layout;
};

/// One configuration per backend and algorithm family that can take the
/// path problems; MMA needs the inequality-only layout.
std::vector<BackendCase> backendCases(bool with_mma, bool with_slsqp) {
  std::vector<BackendCase> cases;
  const std::vector<std::string> built = availableSolvers();
  auto has = [&](const std::string& name) { return std::find(built.begin(), built.end(), name) != built.end(); };
  PathProblemOptions eliminated;
  eliminated.eliminate_acceleration = true;
  if (has("ipopt")) cases.push_back({"ipopt", true, "ipopt", {}, {}});
  if (has("nlopt")) {
    if (with_slsqp) cases.push_back({"nlopt/slsqp", true, "nlopt", {{"algorithm", "slsqp"}}, {}});
    if (with_mma) {
      cases.push_back({"nlopt/mma/eliminated", false, "nlopt", {{"algorithm", "mma"}, {"max_evaluations", "500"}},
                       eliminated});
    }
  }
  if (has("ceres")) cases.push_back({"ceres", true, "ceres", {}, {}});
  return cases;
}

struct Outcome {
  std::string label;
  bool required;
  SolveResult result;
  PathVerification verification;
};

std::vector<Outcome> solveWithEveryBackend(const PathParameterData& data, bool with_mma = true,
                                           bool with_slsqp = true) {
  std::vector<Outcome> outcomes;
  for (const BackendCase& backend : backendCases(with_mma, with_slsqp)) {
    std::unique_ptr<Solver> solver = makeSolver(backend.solver);
    for (const auto& [key, value] : backend.options) solver->setOption(key, value);
    const auto problem = makePathParameterProblem(data, backend.layout);
    Outcome outcome{backend.label, backend.required, solver->solve(*problem), {}};
    outcome.verification = verifyAndDowngrade(*problem, outcome.result);
    outcomes.push_back(std::move(outcome));
  }
  return outcomes;
}

TEST(CrossBackend, AllBackendsAreRegistered) {
  const std::vector<std::string> built = availableSolvers();
  for (const std::string name : {"nlopt", "ceres"}) {
    EXPECT_NE(std::find(built.begin(), built.end(), name), built.end()) << name;
    EXPECT_EQ(makeSolver(name)->name(), name);
  }
}

class ReferenceProblems : public ::testing::TestWithParam<std::tuple<PathObjective, int>> {};

TEST_P(ReferenceProblems, BackendsAgreeAndPassTheVerifier) {
  const auto [objective, num_points] = GetParam();
  const PathParameterData data = referenceData(objective, num_points);
  // MMA only at the smallest N (it takes thousands of evaluations), SLSQP
  // up to N = 20 (dense O(n^3) steps: about 10 s at N = 40).
  const std::vector<Outcome> outcomes = solveWithEveryBackend(data, num_points <= 10, num_points <= 20);
  ASSERT_GE(outcomes.size(), 2u);
  const Outcome* first_optimal = nullptr;
  for (const Outcome& outcome : outcomes) {
    SCOPED_TRACE(outcome.label);
    // The required backends must solve these (convex) problems; a failure
    // is a regression, not a tolerated difference. Any backend that claims
    // an optimum must agree and pass the verifier.
    EXPECT_NE(outcome.result.status, SolveStatus::kVerificationFailed) << outcome.result.message;
    if (outcome.required) {
      EXPECT_EQ(outcome.result.status, SolveStatus::kOptimal)
          << toString(outcome.result.status) << ": " << outcome.result.message;
    }
    if (outcome.result.status != SolveStatus::kOptimal) continue;
    EXPECT_TRUE(outcome.verification.passed) << outcome.verification.failure;
    EXPECT_TRUE(std::isfinite(outcome.result.objective_value));
    if (first_optimal == nullptr) {
      first_optimal = &outcome;
      continue;
    }
    EXPECT_NEAR(outcome.result.objective_value, first_optimal->result.objective_value,
                kAgreement * std::abs(first_optimal->result.objective_value))
        << outcome.label << " vs " << first_optimal->label;
  }
}

INSTANTIATE_TEST_SUITE_P(TimeAndEnergy, ReferenceProblems,
                         ::testing::Combine(::testing::Values(PathObjective::kTime, PathObjective::kEnergy),
                                            ::testing::Values(10, 20, 40)));

TEST(CrossBackend, DoubleIntegratorReachesTheBangBangTime) {
  const double length = 0.8, inertia = 0.5, tau_max = 2.0;
  const double expected = 2.0 * std::sqrt(length / (tau_max / inertia));
  const PathParameterData data = doubleIntegratorData(21, length, inertia, tau_max);
  for (const Outcome& outcome : solveWithEveryBackend(data)) {
    SCOPED_TRACE(outcome.label);
    EXPECT_NE(outcome.result.status, SolveStatus::kVerificationFailed) << outcome.result.message;
    if (!outcome.required && outcome.result.status != SolveStatus::kOptimal) continue;
    ASSERT_EQ(outcome.result.status, SolveStatus::kOptimal) << outcome.result.message;
    EXPECT_NEAR(outcome.result.objective_value, expected, 1e-5 * expected);
    EXPECT_NEAR(outcome.verification.duration, expected, 1e-5 * expected);
  }
}

TEST(CrossBackend, TorqueLimitBelowGravityIsNeverOptimal) {
  // One joint on a line, gravity torque 5 Nm, |tau| <= 1 Nm: tau = m a + g
  // <= 1 forces a <= -4 / m < 0 on every interval, so b_1 = b_0 + 2 a_0 ds < 0
  // from rest: provably infeasible.
  PathParameterData data = doubleIntegratorData(11, 0.8, 0.5, 1.0);
  data.g_mid.setConstant(5.0);
  data.g_grid.setConstant(5.0);
  for (const Outcome& outcome : solveWithEveryBackend(data)) {
    SCOPED_TRACE(outcome.label);
    std::cout << "[ infeasible ] " << outcome.label << ": " << toString(outcome.result.status) << " ("
              << outcome.result.message << ")\n";
    EXPECT_NE(outcome.result.status, SolveStatus::kOptimal) << outcome.result.message;
    EXPECT_NE(outcome.result.status, SolveStatus::kVerificationFailed) << outcome.result.message;
    EXPECT_FALSE(outcome.result.message.empty());
  }
}

TEST(CrossBackend, RefusalsAreStatusesWithReasons) {
  // HS071 has a general objective: Ceres refuses; MMA refuses its equality.
  const Hs071 hs071;
  const SolveResult ceres = makeSolver("ceres")->solve(hs071);
  EXPECT_EQ(ceres.status, SolveStatus::kUnsupported);
  EXPECT_NE(ceres.message.find("least-squares"), std::string::npos);
  auto mma = makeSolver("nlopt");
  mma->setOption("algorithm", "mma");
  const SolveResult refused = mma->solve(hs071);
  EXPECT_EQ(refused.status, SolveStatus::kUnsupported);
  // The default path layout has the dynamics equalities: MMA refuses it too,
  // and takes the eliminated layout (checked in ReferenceProblems).
  const PathParameterData data = referenceData(PathObjective::kTime, 10);
  EXPECT_EQ(mma->solve(*makePathParameterProblem(data)).status, SolveStatus::kUnsupported);
}

TEST(CrossBackend, Hs071AgreesBetweenGeneralBackends) {
  const Hs071 hs071;
  for (const std::string name : {"ipopt", "nlopt"}) {
    const std::vector<std::string> built = availableSolvers();
    if (std::find(built.begin(), built.end(), name) == built.end()) continue;
    const SolveResult result = makeSolver(name)->solve(hs071);
    ASSERT_EQ(result.status, SolveStatus::kOptimal) << name << ": " << result.message;
    EXPECT_NEAR(result.objective_value, Hs071::kOptimum, 1e-6) << name;
  }
}

}  // namespace
}  // namespace catchopt::testing
