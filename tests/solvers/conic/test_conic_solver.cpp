// The conic backend on the path-parameter problems: known optima, agreement
// with Ipopt, ipm and the reachability backend, the cone-program identities
// at the returned point, Farkas certificates of infeasible instances, warm
// start and viscous friction by sequential convex programming.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/problems/conic_program.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/solvers/sequential_convex.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/test_support/small_problems.hpp"
#include "conic_internal.hpp"

namespace catchopt {
namespace {

SolveResult solveVerified(Solver& solver, const PathParameterProblem& problem) {
  SolveResult result = solver.solve(problem);
  verifyAndDowngrade(problem, result);
  return result;
}

// The reference problem's settings under test: torque only (the report's),
// or with speed and acceleration limits; either discretization.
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

TEST(ConicSolver, DoubleIntegratorTimeOptimumIsTheBangBangTime) {
  constexpr double kL = 0.8, kInertia = 0.5, kTauMax = 2.0;
  const double optimum = 2.0 * std::sqrt(kL * kInertia / kTauMax);
  auto problem = makePathParameterProblem(testing::doubleIntegratorData(21, kL, kInertia, kTauMax), {PathObjective::kTime});
  ConicSolver conic;
  const SolveResult result = solveVerified(conic, *problem);
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, optimum, 1e-9 * optimum);
}

TEST(ConicSolver, ReferenceProblemsAgreeWithIpoptAndIpm) {
  for (const bool limits : {false, true}) {
    for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
      for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
        for (const bool t_catch : {false, true}) {
          if (t_catch && objective == PathObjective::kTime) continue;
          SCOPED_TRACE(std::string(toString(objective)) + (limits ? " limits " : " torque ") +
                       std::string(toString(discretization)) + (t_catch ? " t_catch" : ""));
          PathParameterSettings settings = settingsOf(limits, discretization);
          // Active: 1.3 times the time optimum (0.11 s torque only, 0.31 s
          // with the limits), below the energy optimum's duration.
          if (t_catch) settings.t_catch = limits ? 0.4 : 0.15;
          auto problem = makePathParameterProblem(testing::referenceData(objective, 30, settings), {objective});
          ConicSolver conic;
          const SolveResult ours = solveVerified(conic, *problem);
          ASSERT_EQ(ours.status, SolveStatus::kOptimal) << ours.message;
          EXPECT_LE(ours.iterations, 30);
          IpoptSolver ipopt;
          ipopt.setOption("tol", "1e-12");
          ipopt.setOption("constr_viol_tol", "1e-12");  // an active T_catch overrun moves E by dE/dT times it
          const SolveResult theirs = solveVerified(ipopt, *problem);
          if (theirs.isOptimal()) {
            // Ipopt relaxes every bound by bound_relax_factor = 1e-8
            // (relative), T_catch included: an active T_catch is overrun by
            // 1e-8 T_catch, which lowers E by |dE/dT| times that, ~1.6e-7
            // relative here (E falls steeply with T at 1.3 T*).
            const double tolerance = t_catch ? 3e-7 : 1e-7;
            EXPECT_NEAR(ours.objective_value, theirs.objective_value, tolerance * theirs.objective_value)
                << ours.solver_status << ", " << ours.iterations << " iterations";
          }
          InteriorPointSolver ipm;
          const SolveResult third = solveVerified(ipm, *problem);
          ASSERT_EQ(third.status, SolveStatus::kOptimal) << third.message;
          EXPECT_NEAR(ours.objective_value, third.objective_value, 1e-6 * third.objective_value);
        }
      }
    }
  }
}

// At most 30 iterations cold at every N, on the default problem (speed
// limits, safe scheme, viscous friction's first convex step) and the
// report's torque-only midpoint problem.
TEST(ConicSolver, ColdIterationsStayBelowThirtyAtEveryN) {
  for (const int N : {5, 15, 50, 200, 1000}) {
    for (const bool report : {false, true}) {
      for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
        PathParameterSettings settings;
        if (report) {
          settings = testing::torqueOnlySettings();
          settings.discretization = Discretization::kMidpoint;
        }
        auto problem = makePathParameterProblem(testing::referenceData(objective, N, settings), {objective});
        ConicSolver conic;
        const SolveResult result = solveVerified(conic, *problem);
        ASSERT_EQ(result.status, SolveStatus::kOptimal) << "N " << N << ": " << result.message;
        EXPECT_LE(result.iterations, 30) << "N " << N << (report ? " report " : " default ") << toString(objective);
      }
    }
  }
}

TEST(ConicSolver, TimeOptimumEqualsTheReachabilityBackends) {
  for (const bool limits : {false, true}) {
    for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
      for (const double curvature : {0.0, 0.4, -0.3}) {
        PathParameterSettings settings = settingsOf(limits, discretization);
        settings.num_points = 40;
        const Model model = loadUrdf(defaultRobotPath());
        Data data(model);
        auto problem = makePathParameterProblem(
            buildPathParameterData(model, data, testing::referencePath(curvature), settings), {PathObjective::kTime});
        ConicSolver conic;
        const SolveResult ours = solveVerified(conic, *problem);
        auto reachability = makeSolver("reachability");
        const SolveResult exact = reachability->solve(*problem);
        ASSERT_EQ(ours.status, SolveStatus::kOptimal) << ours.message;
        ASSERT_EQ(exact.status, SolveStatus::kOptimal) << exact.message;
        EXPECT_NEAR(ours.objective_value, exact.objective_value, 1e-8 * exact.objective_value)
            << "curvature " << curvature;
      }
    }
  }
}

// The returned primal-dual point, recomputed: s = h - G x in K, z in K,
// G^T z + c = 0, and c^T x + h^T z = s^T z, small.
TEST(ConicSolver, TheOptimumSatisfiesTheConeProgramIdentities) {
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    PathParameterSettings settings = settingsOf(true, Discretization::kSafe);
    if (objective != PathObjective::kTime) settings.t_catch = 0.4;
    const PathConicView view(testing::referenceData(objective, 30, settings), {objective});
    const ConicProgram& p = view.program();
    ConicInteriorPoint method;
    const ConicSolution& solution = method.solve(p);
    ASSERT_EQ(solution.status, ConicStatus::kOptimal);
    const Eigen::VectorXd s = p.h - p.G * solution.x;
    detail::conic::ConeScaling cones;
    cones.setup(p);
    EXPECT_TRUE(cones.contains(s, 1e-9));
    EXPECT_TRUE(cones.contains(solution.z, 1e-9));
    const Eigen::VectorXd dual = p.G.transpose() * solution.z + p.c;
    EXPECT_LT(dual.norm(), 1e-8 * std::max(1.0, p.c.norm()));
    const double gap = p.c.dot(solution.x) + p.h.dot(solution.z);  // primal minus dual objective
    EXPECT_NEAR(gap, s.dot(solution.z), 1e-8);
    EXPECT_LT(std::abs(gap), 1e-8 * std::max(1.0, std::abs(p.c.dot(solution.x))));
    // Complementarity: s_i z_i <= gap on the orthant; on a cone (s^T z)_k
    // <= gap and the tail s0 z1 + z0 s1, which vanishes only as the square
    // root of the gap: ||tail||^2 <= 2 s0 z0 (s^T z)_k for s, z in the cone
    // (expand ||tail||^2 with s1^T z1 = (s^T z)_k - s0 z0, |s1| <= s0, |z1| <= z0).
    for (int i = 0; i < p.num_linear; ++i) EXPECT_LT(s[i] * solution.z[i], 1e-8);
    for (int k = 0; k < cones.numCones(); ++k) {
      const int b = cones.coneBegin(k), q = cones.coneDim(k);
      const double pair = std::max(s.segment(b, q).dot(solution.z.segment(b, q)), 0.0);
      EXPECT_LT(pair, 1e-8);
      const Eigen::VectorXd tail = s[b] * solution.z.segment(b + 1, q - 1) + solution.z[b] * s.segment(b + 1, q - 1);
      EXPECT_LT(tail.norm(), std::sqrt(2.0 * s[b] * solution.z[b] * pair) + 1e-9) << "cone " << k;
    }
  }
}

// A T_catch below the time optimum: infeasible, with a Farkas certificate
// checked here (z in K, G^T z = 0, h^T z < 0), never an optimum.
TEST(ConicSolver, InfeasibleInstancesComeWithAFarkasCertificate) {
  for (const PathObjective objective : {PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
      PathParameterSettings settings = settingsOf(false, discretization);
      settings.t_catch = 0.08;  // the time optimum is 0.11 s
      const PathParameterData data = testing::referenceData(objective, 30, settings);
      auto problem = makePathParameterProblem(data, {objective});
      auto reachability = makeSolver("reachability");
      auto time_problem = makePathParameterProblem(data, {PathObjective::kTime});
      EXPECT_EQ(reachability->solve(*time_problem).status, SolveStatus::kInfeasible);
      ConicSolver conic;
      const SolveResult result = conic.solve(*problem);
      ASSERT_EQ(result.status, SolveStatus::kInfeasible) << result.message;

      const PathConicView view(*problem);
      const ConicProgram& p = view.program();
      ConicInteriorPoint method;
      const ConicSolution& certificate = method.solve(p);
      ASSERT_EQ(certificate.status, ConicStatus::kPrimalInfeasible);
      detail::conic::ConeScaling cones;
      cones.setup(p);
      EXPECT_TRUE(cones.contains(certificate.z, 1e-10));
      EXPECT_NEAR(p.h.dot(certificate.z), -1.0, 1e-12);
      EXPECT_LT((p.G.transpose() * certificate.z).norm(), 1e-8);
    }
  }
}

TEST(ConicSolver, WarmStartOnTheShiftedGridGivesTheSameOptimumInFewerIterations) {
  for (const PathObjective objective : {PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    PathParameterSettings settings = testing::torqueOnlySettings();
    settings.t_catch = 0.2;
    auto problem = makePathParameterProblem(testing::referenceData(objective, 30, settings), {objective});
    ConicSolver conic;
    auto session = conic.prepare(*problem);
    const SolveResult first = session->solve();
    ASSERT_EQ(first.status, SolveStatus::kOptimal) << first.message;
    Eigen::VectorXd a, b;
    problem->unpack(first.x, a, b);
    // The next sample: s_begin moved by one tenth of an interval, b_init
    // from the previous profile.
    PathParameterSettings next = settings;
    next.s_begin = 0.1 / 29.0;
    next.b_init = 0.9 * b[0] + 0.1 * b[1];
    next.t_catch = 0.2 - 0.1 * (2.0 / 29.0) / (std::sqrt(b[0]) + std::sqrt(b[1]) + 1e-9);
    const PathParameterData data = testing::referenceData(objective, 30, next);
    ASSERT_TRUE(problem->update(data));
    session->setWarmStart(first);
    const SolveResult warm = session->solve();
    ASSERT_EQ(warm.status, SolveStatus::kOptimal) << warm.message;
    EXPECT_EQ(warm.diagnostics.at("conic.warm_start"), 1.0);
    auto fresh = makePathParameterProblem(data, {objective});
    const SolveResult cold = conic.solve(*fresh);
    ASSERT_EQ(cold.status, SolveStatus::kOptimal);
    EXPECT_NEAR(warm.objective_value, cold.objective_value, 1e-8 * cold.objective_value);
    EXPECT_LT(warm.iterations, cold.iterations);
  }
}

TEST(ConicSolver, LiftedWarmStartsAlongAShrinkingHorizonReachTheColdOptima) {
  // A closed loop's run of re-solves (s_begin advancing, b_init from the
  // last profile, the default problem): with the warm start's pairs lifted
  // (the default) and as they are, every re-solve is warm and optimal at the
  // cold solve's optimum. The option's range is checked too.
  for (const double centring : {0.0, 0.01}) {
    PathParameterSettings settings;
    auto problem = makePathParameterProblem(testing::referenceData(PathObjective::kEnergy, 20, settings),
                                            {PathObjective::kEnergy});
    ConicSolver conic;
    conic.setOption("warm_start_centring", std::to_string(centring));
    auto session = conic.prepare(*problem);
    SolveResult last = session->solve();
    ASSERT_EQ(last.status, SolveStatus::kOptimal) << last.message;
    for (int sample = 1; sample <= 12; ++sample) {
      Eigen::VectorXd a, b;
      problem->unpack(last.x, a, b);
      settings.s_begin += 0.3 / 19.0;
      settings.b_init = 0.7 * b[0] + 0.3 * b[1];
      const PathParameterData data = testing::referenceData(PathObjective::kEnergy, 20, settings);
      ASSERT_TRUE(problem->update(data));
      session->setWarmStart(last);
      last = session->solve();
      ASSERT_EQ(last.status, SolveStatus::kOptimal) << "sample " << sample << ": " << last.message;
      EXPECT_EQ(last.diagnostics.at("conic.warm_start"), 1.0) << "sample " << sample;
      auto fresh = makePathParameterProblem(data, {PathObjective::kEnergy});
      const SolveResult cold = conic.solve(*fresh);
      ASSERT_EQ(cold.status, SolveStatus::kOptimal);
      EXPECT_NEAR(last.objective_value, cold.objective_value, 1e-8 * cold.objective_value) << "sample " << sample;
    }
  }
  ConicSolver conic;
  EXPECT_THROW(conic.setOption("warm_start_centring", "1"), InputError);
  EXPECT_THROW(conic.setOption("warm_start_centring", "-0.01"), InputError);
}

TEST(ConicSolver, AWarmStartNoKeptIterateFitsIsTheColdSolve) {
  // The previous solve's iterates are candidates only while their residual
  // on the new numbers is at most warm_start_ratio times their own; with a
  // ratio no iterate can meet after a change, solveWarm is the cold solve,
  // to the bit, and says so.
  const int N = 30;
  PathParameterSettings settings = testing::torqueOnlySettings();
  PathConicView view(testing::referenceData(PathObjective::kEnergy, N, settings), {PathObjective::kEnergy});
  PathParameterSettings next = settings;
  next.s_begin = 0.1 / (N - 1);
  const PathParameterData next_data = testing::referenceData(PathObjective::kEnergy, N, next);
  for (const double ratio : {200.0, 1e-6}) {
    ConicOptions options;
    options.warm_start_ratio = ratio;
    ConicInteriorPoint method(options);
    ASSERT_TRUE(view.update(testing::referenceData(PathObjective::kEnergy, N, settings)));
    ASSERT_EQ(method.solve(view.program()).status, ConicStatus::kOptimal);
    ASSERT_TRUE(view.update(next_data));
    const ConicSolution warm = method.solveWarm(view.program());
    ASSERT_EQ(warm.status, ConicStatus::kOptimal);
    ConicInteriorPoint fresh(options);
    const ConicSolution cold = fresh.solve(view.program());
    ASSERT_EQ(cold.status, ConicStatus::kOptimal);
    EXPECT_FALSE(cold.warm_started);
    if (ratio > 1.0) {
      EXPECT_TRUE(warm.warm_started);
      EXPECT_LT(warm.iterations, cold.iterations);
    } else {
      EXPECT_FALSE(warm.warm_started);
      EXPECT_EQ(warm.iterations, cold.iterations);
      EXPECT_EQ(warm.x, cold.x);
    }
  }
}

TEST(ConicSolver, WithoutWarmStartsNoIterateIsKeptAndEverySolveIsCold) {
  // warm_start off (a one-off solve runs so): the iterates are not kept,
  // solveWarm is the cold solve to the bit, and the optimum is the one a
  // method that keeps them finds.
  const int N = 30;
  PathParameterSettings settings = testing::torqueOnlySettings();
  PathConicView view(testing::referenceData(PathObjective::kEnergy, N, settings), {PathObjective::kEnergy});
  ConicOptions off;
  off.warm_start = false;
  ConicInteriorPoint method(off), keeping;
  const ConicSolution first = method.solve(view.program());
  ASSERT_EQ(first.status, ConicStatus::kOptimal);
  EXPECT_FALSE(method.hasWarmPoint());
  const ConicSolution kept = keeping.solve(view.program());
  EXPECT_TRUE(keeping.hasWarmPoint());
  EXPECT_EQ(first.x, kept.x);
  EXPECT_EQ(first.iterations, kept.iterations);
  PathParameterSettings next = settings;
  next.s_begin = 0.1 / (N - 1);
  ASSERT_TRUE(view.update(testing::referenceData(PathObjective::kEnergy, N, next)));
  const ConicSolution again = method.solveWarm(view.program());
  EXPECT_FALSE(again.warm_started);
  ConicInteriorPoint fresh(off);
  const ConicSolution cold = fresh.solve(view.program());
  EXPECT_EQ(again.iterations, cold.iterations);
  EXPECT_EQ(again.x, cold.x);
}

TEST(ConicSolver, ViscousFrictionBySequentialConvexProgrammingAgreesWithIpm) {
  for (const PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    PathParameterSettings settings;  // the defaults: speed limits, safe, coulomb_viscous
    const PathParameterData data = testing::referenceData(objective, 30, settings);
    ASSERT_TRUE(data.hasViscousFriction());
    ConicSolver conic;
    InteriorPointSolver ipm;
    const SequentialConvexResult ours = solveSequentialConvex(data, {objective}, {}, conic);
    const SequentialConvexResult theirs = solveSequentialConvex(data, {objective}, {}, ipm);
    ASSERT_TRUE(ours.converged) << ours.result.message;
    ASSERT_TRUE(theirs.converged);
    EXPECT_NEAR(ours.result.objective_value, theirs.result.objective_value, 1e-6 * theirs.result.objective_value);
  }
}

TEST(ConicSolver, GeneralProgramsAreRefusedByCapability) {
  const testing::Hs071 problem;
  ConicSolver conic;
  const SolveResult result = conic.solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kUnsupported);
  EXPECT_NE(result.message.find("path_parameter"), std::string::npos) << result.message;
}

TEST(ConicView, FixedEndpointsAreConstantsAndTheBandIsNarrow) {
  const PathConicView view(testing::referenceData(PathObjective::kTimeEnergy, 20, settingsOf(true, Discretization::kSafe)),
                           {PathObjective::kTimeEnergy});
  const ConicProgram& p = view.program();
  EXPECT_EQ(view.bIndex(0), -1);
  EXPECT_EQ(view.bIndex(19), -1);
  EXPECT_TRUE(p.invalidReason().empty()) << p.invalidReason();
  EXPECT_TRUE(p.coupling_rows.empty());
  // Every row but the coupling ones spans at most the variables of two stages.
  for (int r = 0; r < p.numRows(); ++r) {
    const int begin = p.G.outerIndexPtr()[r], end = p.G.outerIndexPtr()[r + 1];
    if (end > begin) {
      EXPECT_LE(p.variable_stage[static_cast<std::size_t>(p.G.innerIndexPtr()[end - 1])] -
                    p.variable_stage[static_cast<std::size_t>(p.G.innerIndexPtr()[begin])],
                1);
    }
  }
}

}  // namespace
}  // namespace catchopt
