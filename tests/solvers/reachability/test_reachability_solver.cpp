// The reachability backend on the IRB 120 reference problems, against Ipopt
// and the independent path verifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/solvers/reachability_solver.hpp"
#include "catchopt/test_support/irb120_reference.hpp"
#include "reachability_test_data.hpp"

namespace catchopt {
namespace {

// Ipopt stops at tol = 1e-8 (scaled) with constraint violation <= 1e-8; on
// these problems its T differs from the exact discrete optimum by < 1e-6
// relative, so 1e-5 relative leaves room without hiding a wrong answer
// (the optimum moves by ~1e-2 between N = 15 and N = 30).
constexpr double kTimeAgreement = 1e-5;

double durationOf(const PathParameterProblem& problem, const SolveResult& result) {
  Eigen::VectorXd a, b;
  problem.unpack(result.x, a, b);
  return verifyPathSolution(problem.data(), problem.objectiveSpec(), a, b).duration;
}

class ReferenceProblem : public ::testing::Test {
 protected:
  testing::Irb120Reference robot;
};

TEST_F(ReferenceProblem, TimeOptimumAgreesWithIpoptAndPassesTheVerifier) {
  for (const int n : {15, 30, 50}) {
    for (const double b_init : {0.0, 2.0}) {
      const PathParameterData data = robot.build(n, b_init);
      const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
      ReachabilitySolver reachability;
      const SolveResult exact = reachability.solve(*problem);
      ASSERT_EQ(exact.status, SolveStatus::kOptimal) << exact.message;
      Eigen::VectorXd a, b;
      problem->unpack(exact.x, a, b);
      const PathVerification check = verifyPathSolution(data, {PathObjective::kTime}, a, b);
      EXPECT_TRUE(check.passed) << check.failure;
      EXPECT_NEAR(b[0], b_init, 1e-12);  // b is s'^2 at s_begin, as given

      IpoptSolver ipopt;
      const SolveResult nlp = ipopt.solve(*problem);
      ASSERT_EQ(nlp.status, SolveStatus::kOptimal) << nlp.message;
      const double t_exact = check.duration;
      const double t_ipopt = durationOf(*problem, nlp);
      EXPECT_NEAR(t_exact, t_ipopt, kTimeAgreement * t_ipopt) << "N " << n << " b_init " << b_init;
      // The exact optimum is a lower bound up to Ipopt's constraint tolerance.
      EXPECT_LE(t_exact, t_ipopt * (1.0 + 1e-7)) << "N " << n;
      EXPECT_NEAR(exact.objective_value, t_exact, 1e-9 * t_exact);
    }
  }
}

TEST_F(ReferenceProblem, ShrunkHorizonWithCurvedPath) {
  // s_begin = 0.4 of the shrinking horizon, moving (b_init = 3), a path
  // with q'' != 0.
  const PathParameterData data = robot.build(30, 3.0, 0.4, 0.5);
  const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
  const SolveResult exact = ReachabilitySolver().solve(*problem);
  const SolveResult nlp = IpoptSolver().solve(*problem);
  ASSERT_EQ(exact.status, SolveStatus::kOptimal) << exact.message;
  ASSERT_EQ(nlp.status, SolveStatus::kOptimal) << nlp.message;
  EXPECT_NEAR(durationOf(*problem, exact), durationOf(*problem, nlp), kTimeAgreement * durationOf(*problem, nlp));
}

TEST_F(ReferenceProblem, BInitSweepVerdictsAgreeWithIpopt) {
  const int n = 20;
  const ReachabilityReport report = analyzeReachability(robot.build(n, 0.0));
  ASSERT_FALSE(report.b_init_interval.empty());
  const double upper = report.b_init_interval.upper;
  ASSERT_TRUE(std::isfinite(upper));
  int compared = 0;
  for (const double fraction : {0.0, 0.3, 0.7, 0.95, 1.05, 1.3, 2.0}) {
    const PathParameterData data = robot.build(n, fraction * upper);
    const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
    const bool oracle = analyzeReachability(data).feasible;
    EXPECT_EQ(oracle, fraction <= 1.0);
    SolveResult nlp = IpoptSolver().solve(*problem);
    verifyAndDowngrade(*problem, nlp);
    if (oracle) {
      // Where the oracle says feasible Ipopt should find the optimum.
      EXPECT_EQ(nlp.status, SolveStatus::kOptimal) << "b_init " << data.b_init << ": " << nlp.message;
    } else {
      // Where it says infeasible no backend may return a verified optimum.
      EXPECT_NE(nlp.status, SolveStatus::kOptimal) << "b_init " << data.b_init;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 7);
}

TEST_F(ReferenceProblem, BInitJustInsideAndJustOutsideTheInterval) {
  const int n = 50;
  const double upper = analyzeReachability(robot.build(n, 0.0)).b_init_interval.upper;
  {
    const PathParameterData data = robot.build(n, upper * (1.0 - 1e-6));
    const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
    SolveResult result = ReachabilitySolver().solve(*problem);
    ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
    const PathVerification check = verifyAndDowngrade(*problem, result);
    EXPECT_TRUE(check.passed) << check.failure;
  }
  {
    const PathParameterData data = robot.build(n, upper * (1.0 + 1e-6));
    const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
    const SolveResult result = ReachabilitySolver().solve(*problem);
    EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
    EXPECT_FALSE(result.hasSolution());
    const ReachabilityReport report = analyzeReachability(data);
    EXPECT_GE(report.first_empty_stage, 0);
    EXPECT_GE(report.limiting_joint, 0);
  }
}

TEST_F(ReferenceProblem, IpoptAcceptsJustInfeasibleBInitOnlyWithinItsTolerances) {
  // 1e-7 beyond K_0's upper end the discrete problem is infeasible, yet
  // within Ipopt's constraint tolerance and the verifier's 1e-6 torque
  // tolerance. Whatever Ipopt returns there must break some limit by a
  // positive amount: a solution without any violation would refute K_0.
  const int n = 30;
  const double upper = analyzeReachability(robot.build(n, 0.0)).b_init_interval.upper;
  const PathParameterData data = robot.build(n, upper * (1.0 + 1e-7));
  ASSERT_FALSE(analyzeReachability(data).feasible);
  const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
  const SolveResult nlp = IpoptSolver().solve(*problem);
  if (nlp.hasSolution()) {
    Eigen::VectorXd a, b;
    problem->unpack(nlp.x, a, b);
    const PathVerification check = verifyPathSolution(data, {PathObjective::kTime}, a, b);
    const double violation = std::max({check.max_torque_violation, check.max_dynamics_residual,
                                       check.boundary_residual, -std::min(check.min_b, 0.0)});
    EXPECT_GT(violation, 0.0) << toString(nlp.status);
  }
}

TEST_F(ReferenceProblem, FloorDeviceMissesATightTimeLimitTheOracleProvesFeasible) {
  // docs/reachability.md: with T_catch 1% above the least time the oracle
  // proves the energy problem feasible (the greedy profile meets T_catch),
  // but the floor device computes T with sqrt(b + eps) > sqrt(b), so its
  // optimum runs over T_catch in exact arithmetic and fails the verifier.
  PathParameterData data = robot.build(30);
  const double t_min = computeTimeOptimalProfile(data).duration;
  data.t_catch = 1.01 * t_min;
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  ASSERT_TRUE(profile.feasible && profile.optimality_certified) << profile.message;
  PathProblemOptions floor;
  floor.device = SqrtDevice::kFloor;
  const auto floored = makePathParameterProblem(data, {PathObjective::kEnergy}, floor);
  SolveResult nlp = IpoptSolver().solve(*floored);
  verifyAndDowngrade(*floored, nlp);
  EXPECT_EQ(nlp.status, SolveStatus::kVerificationFailed) << nlp.message;
  // The default device (speed variables) solves the same problem.
  const auto exact = makePathParameterProblem(data, {PathObjective::kEnergy});
  SolveResult good = IpoptSolver().solve(*exact);
  verifyAndDowngrade(*exact, good);
  EXPECT_EQ(good.status, SolveStatus::kOptimal) << good.message;
}

TEST_F(ReferenceProblem, TimeCatchConstraint) {
  PathParameterData data = robot.build(30);
  const double t_min = computeTimeOptimalProfile(data).duration;
  data.t_catch = 1.01 * t_min;
  auto problem = makePathParameterProblem(data, {PathObjective::kTime});
  SolveResult result = ReachabilitySolver().solve(*problem);
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(durationOf(*problem, result), t_min, 1e-12 * t_min);
  EXPECT_TRUE(verifyAndDowngrade(*problem, result).passed);

  data.t_catch = 0.99 * t_min;
  problem = makePathParameterProblem(data, {PathObjective::kTime});
  result = ReachabilitySolver().solve(*problem);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible);
  EXPECT_NE(result.message.find("T_catch"), std::string::npos) << result.message;
}

TEST_F(ReferenceProblem, OtherObjectivesAreRefused) {
  PathParameterData data = robot.build(15);
  for (const PathObjective objective : {PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    const auto problem = makePathParameterProblem(data, {objective});
    const SolveResult result = ReachabilitySolver().solve(*problem);
    EXPECT_EQ(result.status, SolveStatus::kUnsupported) << problem->name();
    EXPECT_FALSE(result.hasSolution());
    // Refused by capability (the problem's declared structure), with the reason.
    EXPECT_NE(result.message.find("with the time objective"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find(std::string(toString(objective))), std::string::npos) << result.message;
  }
}

TEST_F(ReferenceProblem, EveryProblemLayoutGetsTheSameAnswer) {
  // pack() of each layout: the same (a, b) whatever the variables are.
  const PathParameterData data = robot.build(25, 1.0);
  double reference = 0.0;
  for (const bool eliminate : {false, true}) {
    for (const SqrtDevice device : {SqrtDevice::kSpeedVariables, SqrtDevice::kFloor}) {
      PathProblemOptions options;
      options.device = device;
      options.eliminate_acceleration = eliminate;
      const auto problem = makePathParameterProblem(data, {PathObjective::kTime}, options);
      SolveResult result = ReachabilitySolver().solve(*problem);
      ASSERT_EQ(result.status, SolveStatus::kOptimal) << problem->name() << ": " << result.message;
      EXPECT_TRUE(verifyAndDowngrade(*problem, result).passed) << problem->name();
      const double t = durationOf(*problem, result);
      if (reference == 0.0) reference = t;
      EXPECT_NEAR(t, reference, 1e-12 * reference) << problem->name();
    }
  }
}

TEST(ReachabilitySolverOptions, SetOptionValidates) {
  ReachabilitySolver solver;
  solver.setOption("interval_tolerance", "1e-10");
  EXPECT_EQ(solver.options().at("interval_tolerance"), "1e-10");
  EXPECT_THROW(solver.setOption("interval_tolerance", "abc"), InputError);
  EXPECT_THROW(solver.setOption("interval_tolerance", "-1"), InputError);
  EXPECT_THROW(solver.setOption("no_such_option", "1"), InputError);
  EXPECT_THROW(solver.setOption("require_certificate", "maybe"), InputError);
  solver.setOption("require_certificate", "false");
  EXPECT_FALSE(solver.getOptions().require_certificate);
  EXPECT_EQ(solver.capabilities().problem_families, std::vector<ProblemFamily>{ProblemFamily::kPathParameter});
  EXPECT_EQ(solver.capabilities().path_objectives, std::vector<PathObjective>{PathObjective::kTime});
}

TEST(ReachabilitySolverCertificate, UncertifiedGreedyIsNotCalledOptimal) {
  // The constructed case of test_reachability_analysis (Certificate.*): the
  // greedy profile is feasible but slower than another one.
  const PathParameterData data = testing::greedyIsNotOptimalData();
  const auto problem = makePathParameterProblem(data, {PathObjective::kTime});
  ReachabilitySolver solver;
  const SolveResult strict = solver.solve(*problem);
  EXPECT_EQ(strict.status, SolveStatus::kSolverError);
  EXPECT_TRUE(strict.hasSolution());
  EXPECT_NE(strict.message.find("NOT certified"), std::string::npos) << strict.message;
  // Ipopt finds the faster profile b = (2, 1, 1).
  const SolveResult nlp = IpoptSolver().solve(*problem);
  ASSERT_EQ(nlp.status, SolveStatus::kOptimal) << nlp.message;
  EXPECT_LT(durationOf(*problem, nlp), durationOf(*problem, strict));
}

}  // namespace
}  // namespace catchopt
