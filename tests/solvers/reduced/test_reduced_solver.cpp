// The reduced backend: exact derivatives of its interval terms, known
// optima, agreement with the conic backend and Ipopt on the reference
// problems and on random paths, infeasibility where the exact oracle says
// so, warm start, and viscous friction by sequential convex programming.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/solvers/reduced_solver.hpp"
#include "catchopt/solvers/sequential_convex.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/test_support/small_problems.hpp"
#include "reduced_internal.hpp"

namespace catchopt {
namespace {

using detail::reduced::Interval;
using detail::reduced::intervalTerm;
using detail::reduced::TermDerivatives;

// Solved and verified (a point the verifier rejects is no optimum), with
// the problem's objective, the one minimized: the verifier recomputes E
// with the exact viscous term fv sqrt(b), which on viscous data differs
// from the convex step's tangent and so is first-order in the tolerance.
SolveResult solveVerified(Solver& solver, const PathParameterProblem& problem) {
  SolveResult result = solver.solve(problem);
  const double objective = result.objective_value;
  verifyAndDowngrade(problem, result);
  result.objective_value = objective;
  return result;
}

// Optimal by the reduced iteration itself, not by the conic fallback.
void expectOwnOptimum(const SolveResult& result) {
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_EQ(result.diagnostics.at("reduced.conic_fallback"), 0.0) << result.message;
}

PathParameterSettings settingsOf(bool limits, Discretization discretization) {
  PathParameterSettings settings = testing::torqueOnlySettings();
  settings.discretization = discretization;
  if (limits) {
    settings.velocity_limits = true;
    settings.acceleration_limits = true;
    settings.acceleration_limit = Eigen::VectorXd::Constant(6, 25.0);
  }
  return settings;
}

// Gradient and Hessian of intervalTerm against central differences of its
// value and gradient, with both ends free and with one end a constant.
TEST(ReducedTerms, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0), positive(0.2, 3.0);
  for (int trial = 0; trial < 40; ++trial) {
    Interval interval;
    interval.var[0] = trial % 3 == 0 ? -1 : 0;
    interval.var[1] = trial % 3 == 1 ? -1 : 1;
    // q = ||o + G u||^2 with random o, G (nq = 3): a valid quadratic.
    double o[3], g[3][2];
    for (int j = 0; j < 3; ++j) {
      o[j] = uniform(rng);
      for (int k = 0; k < 2; ++k) g[j][k] = interval.var[k] >= 0 ? uniform(rng) : 0.0;
      interval.q0 += o[j] * o[j];
      interval.l[0] += o[j] * g[j][0];
      interval.l[1] += o[j] * g[j][1];
      interval.Q[0] += g[j][0] * g[j][0];
      interval.Q[1] += g[j][0] * g[j][1];
      interval.Q[2] += g[j][1] * g[j][1];
    }
    const double u[2] = {positive(rng), positive(rng)};
    const double ds = 0.03, alpha = trial % 2, beta = positive(rng);
    const TermDerivatives exact = intervalTerm(interval, u, ds, alpha, beta);
    double direct = 0.0;  // the value from its definition
    for (int j = 0; j < 3; ++j) {
      const double v = o[j] + g[j][0] * u[0] + g[j][1] * u[1];
      direct += v * v;
    }
    EXPECT_NEAR(exact.value, 2.0 * ds * (alpha + beta * direct) / (std::sqrt(u[0]) + std::sqrt(u[1])),
                1e-13 * std::abs(exact.value));
    for (int k = 0; k < 2; ++k) {
      if (interval.var[k] < 0) continue;
      const double h = 1e-5 * u[k];
      double plus[2] = {u[0], u[1]}, minus[2] = {u[0], u[1]};
      plus[k] += h;
      minus[k] -= h;
      const TermDerivatives up = intervalTerm(interval, plus, ds, alpha, beta);
      const TermDerivatives down = intervalTerm(interval, minus, ds, alpha, beta);
      EXPECT_NEAR(exact.g[k], (up.value - down.value) / (2 * h), 1e-7 * (std::abs(exact.g[k]) + exact.value));
      for (int l = 0; l < 2; ++l) {
        if (interval.var[l] < 0) continue;
        const double fd = (up.g[l] - down.g[l]) / (2 * h);
        const double hessian = exact.h[k + l];  // (h00, h01, h11)
        EXPECT_NEAR(hessian, fd, 1e-6 * (std::abs(hessian) + std::abs(exact.g[l]) + exact.value))
            << "trial " << trial << " entry " << k << l;
      }
    }
  }
}

TEST(ReducedSolver, DoubleIntegratorTimeOptimumIsTheBangBangTime) {
  constexpr double kL = 0.8, kInertia = 0.5, kTauMax = 2.0;
  const double optimum = 2.0 * std::sqrt(kL * kInertia / kTauMax);
  for (const int N : {21, 101}) {
    auto problem = makePathParameterProblem(testing::doubleIntegratorData(N, kL, kInertia, kTauMax), {PathObjective::kTime});
    ReducedSolver reduced;
    const SolveResult result = solveVerified(reduced, *problem);
    expectOwnOptimum(result);
    EXPECT_NEAR(result.objective_value, optimum, 1e-9 * optimum) << "N " << N;
  }
}

TEST(ReducedSolver, ReferenceProblemsAgreeWithConicAndIpopt) {
  for (const bool limits : {false, true}) {
    for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
      for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
        for (const bool t_catch : {false, true}) {
          if (t_catch && objective == PathObjective::kTime) continue;
          SCOPED_TRACE(std::string(toString(objective)) + (limits ? " limits " : " torque ") +
                       std::string(toString(discretization)) + (t_catch ? " t_catch" : ""));
          PathParameterSettings settings = settingsOf(limits, discretization);
          if (t_catch) settings.t_catch = limits ? 0.4 : 0.15;  // active: 1.3 times the time optimum
          auto problem = makePathParameterProblem(testing::referenceData(objective, 30, settings), {objective});
          ReducedSolver reduced;
          const SolveResult ours = solveVerified(reduced, *problem);
          expectOwnOptimum(ours);
          EXPECT_LE(ours.iterations, 30);
          ConicSolver conic;
          const SolveResult conic_result = solveVerified(conic, *problem);
          ASSERT_EQ(conic_result.status, SolveStatus::kOptimal);
          EXPECT_NEAR(ours.objective_value, conic_result.objective_value, 1e-7 * conic_result.objective_value);
          IpoptSolver ipopt;
          ipopt.setOption("tol", "1e-12");
          ipopt.setOption("constr_viol_tol", "1e-12");
          const SolveResult theirs = solveVerified(ipopt, *problem);
          if (theirs.isOptimal()) {
            // Ipopt relaxes an active T_catch by bound_relax_factor = 1e-8
            // (test_conic_solver.cpp says why that moves E by ~1.6e-7).
            const double tolerance = t_catch ? 3e-7 : 1e-7;
            EXPECT_NEAR(ours.objective_value, theirs.objective_value, tolerance * theirs.objective_value);
          }
        }
      }
    }
  }
}

TEST(ReducedSolver, RandomPathsAgreeWithTheConicBackend) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> curvature(-0.6, 0.6);
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  for (int trial = 0; trial < 8; ++trial) {
    const PathObjective objective = trial % 3 == 0   ? PathObjective::kTime
                                    : trial % 3 == 1 ? PathObjective::kEnergy
                                                     : PathObjective::kTimeEnergy;
    PathParameterSettings settings = settingsOf(trial % 2 == 1, trial % 4 < 2 ? Discretization::kMidpoint
                                                                              : Discretization::kSafe);
    settings.num_points = 25 + 5 * trial;
    auto problem = makePathParameterProblem(
        buildPathParameterData(model, data, testing::referencePath(curvature(rng)), settings), {objective});
    ReducedSolver reduced;
    ConicSolver conic;
    const SolveResult ours = solveVerified(reduced, *problem);
    const SolveResult theirs = solveVerified(conic, *problem);
    expectOwnOptimum(ours);
    ASSERT_EQ(theirs.status, SolveStatus::kOptimal);
    EXPECT_NEAR(ours.objective_value, theirs.objective_value, 1e-7 * theirs.objective_value) << "trial " << trial;
  }
}

// The default problem (speed limits, safe scheme, viscous friction's first
// convex step) at several N: the optimum does not move when the tolerances
// are tightened a hundredfold, agrees with the conic backend's, and the
// time optimum with the reachability backend's.
TEST(ReducedSolver, DefaultProblemAgreesWithConicAtEveryN) {
  for (const int N : {5, 15, 50, 200}) {
    for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
      auto problem = makePathParameterProblem(testing::referenceData(objective, N, PathParameterSettings{}), {objective});
      ReducedSolver reduced;
      const SolveResult ours = solveVerified(reduced, *problem);
      expectOwnOptimum(ours);
      EXPECT_LE(ours.iterations, 30) << "N " << N;
      ReducedSolver tight;
      tight.setOption("feastol", "1e-11");
      tight.setOption("reltol", "1e-13");
      const SolveResult tighter = solveVerified(tight, *problem);
      expectOwnOptimum(tighter);
      EXPECT_NEAR(ours.objective_value, tighter.objective_value, 1e-9 * tighter.objective_value) << "N " << N;
      ConicSolver conic;
      const SolveResult theirs = solveVerified(conic, *problem);
      ASSERT_EQ(theirs.status, SolveStatus::kOptimal);
      EXPECT_NEAR(ours.objective_value, theirs.objective_value, 1e-7 * theirs.objective_value) << "N " << N;
      if (objective == PathObjective::kTime) {  // the exact oracle
        const SolveResult exact = makeSolver("reachability")->solve(*problem);
        ASSERT_EQ(exact.status, SolveStatus::kOptimal);
        EXPECT_NEAR(ours.objective_value, exact.objective_value, 1e-9 * exact.objective_value) << "N " << N;
      }
    }
  }
}

// A T_catch below the time optimum (the reachability oracle says
// infeasible): never optimal; the conic fallback returns infeasible with
// its certificate.
TEST(ReducedSolver, InfeasibleWhereTheOracleSaysSo) {
  for (const PathObjective objective : {PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
      PathParameterSettings settings = settingsOf(false, discretization);
      settings.t_catch = 0.08;  // the time optimum is 0.11 s
      const PathParameterData data = testing::referenceData(objective, 30, settings);
      auto reachability = makeSolver("reachability");
      EXPECT_EQ(reachability->solve(*makePathParameterProblem(data, {PathObjective::kTime})).status,
                SolveStatus::kInfeasible);
      auto problem = makePathParameterProblem(data, {objective});
      ReducedSolver reduced;
      const SolveResult result = reduced.solve(*problem);
      ASSERT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
      EXPECT_EQ(result.diagnostics.at("reduced.conic_fallback"), 1.0);
      EXPECT_LT(result.diagnostics.at("conic.certificate_residual"), 1e-8);
      // Without the fallback the iteration never claims an optimum.
      reduced.setOption("conic_fallback", "false");
      EXPECT_NE(reduced.solve(*problem).status, SolveStatus::kOptimal);
    }
  }
}

// An initial speed the robot cannot brake from (no speed limit, so no point
// bound rejects it beforehand): infeasible as the reachability oracle says,
// never optimal, at every objective; the rows of b_1 alone contradict each
// other here, the crossed-bounds certificate, with no iteration.
TEST(ReducedSolver, UnbrakeableInitialSpeedIsInfeasible) {
  for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
    PathParameterSettings settings = settingsOf(false, discretization);
    settings.b_init = 1e4;
    for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
      const PathParameterData data = testing::referenceData(objective, 20, settings);
      auto reachability = makeSolver("reachability");
      ASSERT_EQ(reachability->solve(*makePathParameterProblem(data, {PathObjective::kTime})).status,
                SolveStatus::kInfeasible);
      auto problem = makePathParameterProblem(data, {objective});
      ReducedSolver reduced;
      const SolveResult result = reduced.solve(*problem);
      EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
      EXPECT_EQ(result.solver_status, "crossed_bounds");
      reduced.setOption("conic_fallback", "false");
      EXPECT_NE(reduced.solve(*problem).status, SolveStatus::kOptimal);
    }
  }
}

TEST(ReducedSolver, WarmStartOnTheShiftedGridGivesTheSameOptimumInFewerIterations) {
  for (const bool report : {true, false}) {
    for (const PathObjective objective : {PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
      PathParameterSettings settings = report ? testing::torqueOnlySettings() : PathParameterSettings{};
      if (report) settings.t_catch = 0.2;
      auto problem = makePathParameterProblem(testing::referenceData(objective, 30, settings), {objective});
      ReducedSolver reduced;
      auto session = reduced.prepare(*problem);
      const SolveResult first = session->solve();
      expectOwnOptimum(first);
      Eigen::VectorXd a, b;
      problem->unpack(first.x, a, b);
      PathParameterSettings next = settings;
      next.s_begin = 0.1 / 29.0;
      next.b_init = 0.9 * b[0] + 0.1 * b[1];
      if (report) next.t_catch = 0.2 - 0.1 * (2.0 / 29.0) / (std::sqrt(b[0]) + std::sqrt(b[1]) + 1e-9);
      const PathParameterData data = testing::referenceData(objective, 30, next);
      ASSERT_TRUE(problem->update(data));
      session->setWarmStart(first);
      const SolveResult warm = session->solve();
      expectOwnOptimum(warm);
      EXPECT_EQ(warm.diagnostics.at("reduced.warm_start"), 1.0);
      EXPECT_EQ(warm.diagnostics.at("reduced.cold_retry"), 0.0);
      const SolveResult cold = reduced.solve(*makePathParameterProblem(data, {objective}));
      expectOwnOptimum(cold);
      EXPECT_NEAR(warm.objective_value, cold.objective_value, 1e-8 * cold.objective_value);
      EXPECT_LT(warm.iterations, cold.iterations) << (report ? "report " : "default ") << toString(objective);
    }
  }
}

TEST(ReducedSolver, AFailedWarmStartIsRetriedCold) {
  // A warm start far off (b a thousandth of the optimum's) with its
  // complementarity pushed to almost nothing needs more iterations than a
  // cold start; with the iteration limit two above the cold start's count
  // it ends without the optimum, and the cold start it is retried with
  // finds the cold optimum; the result counts both iterations.
  const PathObjective energy = PathObjective::kEnergy;
  auto problem = makePathParameterProblem(testing::referenceData(energy, 30, {}), {energy});
  ReducedSolver reduced;
  const SolveResult cold = reduced.solve(*problem);
  expectOwnOptimum(cold);
  reduced.setOption("warm_start_push", "1e-14");
  reduced.setOption("max_iter", std::to_string(cold.iterations + 2));
  auto session = reduced.prepare(*problem);
  expectOwnOptimum(session->solve());
  Eigen::VectorXd a, b;
  problem->unpack(cold.x, a, b);
  Eigen::VectorXd far(problem->numVariables());
  problem->packInto(1e-3 * a, 1e-3 * b, far);
  session->setWarmStart(far, cold);
  const SolveResult retried = session->solve();
  expectOwnOptimum(retried);
  EXPECT_EQ(retried.diagnostics.at("reduced.warm_start"), 1.0);
  EXPECT_EQ(retried.diagnostics.at("reduced.cold_retry"), 1.0);
  EXPECT_NEAR(retried.objective_value, cold.objective_value, 1e-9 * cold.objective_value);
  EXPECT_EQ(retried.iterations, cold.iterations + 2 + cold.iterations);
}

TEST(ReducedSolver, ViscousFrictionBySequentialConvexProgrammingAgreesWithConic) {
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    const PathParameterData data = testing::referenceData(objective, 30, PathParameterSettings{});
    ASSERT_TRUE(data.hasViscousFriction());
    ReducedSolver reduced;
    ConicSolver conic;
    const SequentialConvexResult ours = solveSequentialConvex(data, {objective}, {}, reduced);
    const SequentialConvexResult theirs = solveSequentialConvex(data, {objective}, {}, conic);
    ASSERT_TRUE(ours.converged) << ours.result.message;
    ASSERT_TRUE(theirs.converged);
    EXPECT_NEAR(ours.result.objective_value, theirs.result.objective_value, 1e-7 * theirs.result.objective_value);
  }
}

TEST(ReducedSolver, GeneralProgramsAreRefusedByCapability) {
  const testing::Hs071 problem;
  ReducedSolver reduced;
  const SolveResult result = reduced.solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kUnsupported);
  EXPECT_NE(result.message.find("path_parameter"), std::string::npos) << result.message;
}

TEST(ReducedSolver, OptionsAreCheckedAndListed) {
  ReducedSolver reduced;
  EXPECT_THROW(reduced.setOption("step_fraction", "1.5"), InputError);
  EXPECT_THROW(reduced.setOption("no_such_key", "1"), InputError);
  EXPECT_EQ(reduced.options().at("conic_fallback"), "true");
  EXPECT_EQ(makeSolver("reduced")->name(), "reduced");
}

}  // namespace
}  // namespace catchopt
