// Viscous friction in the optimizer (problems/viscous_friction.hpp,
// solvers/sequential_convex.hpp): the linear bound on the side each limit
// needs, the sequential convex programme on the reference scenario, and the
// Fv = 0 case equal to the Coulomb-only optimum.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/problems/viscous_friction.hpp"
#include "catchopt/test_support/report_problem.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "exact_viscous_nlp.hpp"

namespace catchopt::testing {
namespace {

TEST(ViscousBound, BoundsTheExactTermOnTheSideEachLimitNeedsAndIsExactAtTheReference) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double f = 6.0 * unit(random) - 3.0;
    const double x_ref = 100.0 * unit(random) + 1e-3;
    const double x_hi = x_ref * (1.0 + 5.0 * unit(random));
    for (const bool upper : {true, false}) {
      const ViscousBound bound = viscousBound(f, upper, x_ref, x_hi);
      // The rows need every piece within the limit: the effective bound is
      // the largest piece (upper) or the smallest (lower).
      const auto effective = [&](double x) {
        double value = bound.pieces[0](x);
        for (int k = 1; k < bound.count; ++k) {
          value = upper ? std::max(value, bound.pieces[static_cast<std::size_t>(k)](x))
                        : std::min(value, bound.pieces[static_cast<std::size_t>(k)](x));
        }
        return value;
      };
      EXPECT_NEAR(effective(x_ref), f * std::sqrt(x_ref), 1e-10 * (1.0 + std::abs(f) * std::sqrt(x_ref)));
      for (int k = 0; k <= 100; ++k) {
        const double x = x_hi * k / 100.0;
        const double exact = f * std::sqrt(x);
        if (upper) {
          EXPECT_GE(effective(x), exact - 1e-10) << "f " << f << " x " << x;
        } else {
          EXPECT_LE(effective(x), exact + 1e-10) << "f " << f << " x " << x;
        }
      }
    }
  }
}

// The reference scenario's report problem with viscous friction put back:
// no speed limits and no armature, so that friction is the one difference
// from the Coulomb-only optimum and from the exact non-convex NLP.
experiments::Scenario viscousReference(PathObjective objective, Discretization scheme) {
  experiments::Scenario scenario = loadReportProblemScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  scenario.settings.friction = Friction::kCoulombViscous;
  scenario.settings.objective = objective;
  scenario.settings.discretization = scheme;
  scenario.solver = "ipopt";
  return scenario;
}

void expectConvergedAndExact(PathObjective objective, Discretization scheme) {
  const experiments::ScenarioSolve solve = experiments::solveScenario(viscousReference(objective, scheme));
  ASSERT_TRUE(solve.result.isOptimal()) << solve.result.message;
  EXPECT_TRUE(solve.summary.at("scp_converged").get<bool>());
  EXPECT_GE(solve.summary.at("scp_iterations").get<int>(), 1);
  // The verifier's torques carry the exact Fv q' sqrt(b).
  EXPECT_TRUE(solve.verification.passed) << solve.verification.failure;
  EXPECT_LE(solve.verification.max_relative_torque_violation, 1e-7);
  if (scheme == Discretization::kSafe) {
    EXPECT_LE(solve.verification.max_torque_violation_dense, 1e-6);
  }
  // The converged problem is exact at its solution: its objective is the verifier's.
  EXPECT_NEAR(solve.result.objective_value, solve.verification.objective, 1e-7 * solve.verification.objective);
  // Viscous friction costs time or energy against the Coulomb-only optimum.
  experiments::Scenario coulomb = viscousReference(objective, scheme);
  coulomb.settings.friction = Friction::kCoulomb;
  const experiments::ScenarioSolve reference = experiments::solveScenario(coulomb);
  ASSERT_TRUE(reference.result.isOptimal());
  EXPECT_GT(solve.verification.objective, reference.verification.objective * (1.0 + 1e-4));
}

TEST(SequentialConvex, TimeOptimalSafeConvergesWithinTheExactTorqueLimits) {
  expectConvergedAndExact(PathObjective::kTime, Discretization::kSafe);
}

TEST(SequentialConvex, EnergyOptimalMidpointConvergesWithinTheExactTorqueLimits) {
  expectConvergedAndExact(PathObjective::kEnergy, Discretization::kMidpoint);
}

TEST(SequentialConvex, TimeOptimalMidpointRidesAnExactTorqueLimit) {
  // Not merely feasible: the time optimum has a torque at its limit with
  // the exact viscous term (the bound is exact at the converged reference).
  const experiments::ScenarioSolve solve =
      experiments::solveScenario(viscousReference(PathObjective::kTime, Discretization::kMidpoint));
  ASSERT_TRUE(solve.result.isOptimal()) << solve.result.message;
  const PathParameterData& data = solve.problem->data();
  double largest = 0.0;
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int j = 0; j < data.numJoints(); ++j) {
      const double tau = solve.verification.tau_mid(j, i);
      largest = std::max(largest, tau > 0.0 ? tau / data.tau_max[j] : tau / data.tau_min[j]);
    }
  }
  EXPECT_NEAR(largest, 1.0, 1e-6);
}

// The exact non-convex problem (speed variables with e = sqrt(b) and
// w = sqrt(b_mid) as equalities), solved by Ipopt from a generic start,
// against the programme's optimum: the programme's motion is feasible for
// it, so the exact optimum is at most the programme's; the difference is
// what the conservative chords give away at convergence.
void expectCloseToTheExactOptimum(PathObjective objective, double tolerance) {
  const experiments::ScenarioSolve solve =
      experiments::solveScenario(viscousReference(objective, Discretization::kMidpoint));
  ASSERT_TRUE(solve.result.isOptimal()) << solve.result.message;
  const PathParameterData& data = solve.problem->data();
  const ExactViscousNlp exact(data, objective == PathObjective::kEnergy);
  std::unique_ptr<Solver> ipopt = makeSolver("ipopt");
  ipopt->setOption("tol", "1e-10");
  const SolveResult result = ipopt->solve(exact);
  ASSERT_TRUE(result.isOptimal()) << result.message;
  // The exact optimum, verified by the library's verifier with the exact torque.
  const Eigen::VectorXd b = exact.profile(result.x);
  Eigen::VectorXd a(data.numIntervals());
  for (int i = 0; i < data.numIntervals(); ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
  const PathVerification check = verifyPathSolution(data, {objective}, a, b);
  EXPECT_LE(check.max_relative_torque_violation, 1e-7);
  const double programme = solve.verification.objective, optimum = check.objective;
  std::cout << std::setprecision(10) << toString(objective) << ": programme " << programme << ", exact " << optimum << ", relative gap "
            << (programme - optimum) / optimum << "\n";
  EXPECT_LE(optimum, programme * (1.0 + 1e-7));
  EXPECT_LE(programme - optimum, tolerance * optimum);
}

TEST(SequentialConvex, TimeOptimumAgreesWithTheExactNonConvexProblem) {
  expectCloseToTheExactOptimum(PathObjective::kTime, 1e-5);
}

TEST(SequentialConvex, EnergyOptimumAgreesWithTheExactNonConvexProblem) {
  expectCloseToTheExactOptimum(PathObjective::kEnergy, 1e-5);
}

TEST(SequentialConvex, WithoutViscousFrictionTheResultIsTheCoulombOptimum) {
  experiments::Scenario scenario = viscousReference(PathObjective::kEnergy, Discretization::kMidpoint);
  experiments::Scenario coulomb = scenario;
  coulomb.settings.friction = Friction::kCoulomb;
  const experiments::ScenarioSolve a = experiments::solveScenario(coulomb);
  // The planar arm with zero damping: scenario data built with Fv = 0 is
  // Coulomb data, so the two friction settings give the same numbers.
  const std::string dir = ::testing::TempDir();
  const std::string urdf = dir + "/zero_damping.urdf";
  {
    std::ifstream in(scenario.robot_path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(urdf);
    std::size_t from = 0;
    for (std::size_t at = text.find("damping=\""); at != std::string::npos; at = text.find("damping=\"", from)) {
      out << text.substr(from, at + 9 - from) << "0";
      from = text.find('"', at + 9);
    }
    out << text.substr(from);
  }
  scenario.robot_path = urdf;
  scenario.robot.urdf_path = urdf;
  coulomb.robot_path = urdf;
  coulomb.robot.urdf_path = urdf;
  const experiments::ScenarioSolve viscous = experiments::solveScenario(scenario);
  const experiments::ScenarioSolve plain = experiments::solveScenario(coulomb);
  ASSERT_TRUE(plain.result.isOptimal());
  EXPECT_EQ(viscous.problem->data().friction, Friction::kCoulomb);
  EXPECT_EQ(viscous.result.x, plain.result.x);
  EXPECT_EQ(viscous.result.objective_value, plain.result.objective_value);
  // And the URDF's Coulomb-only problem is the same problem as the zero-damping one.
  EXPECT_EQ(a.result.objective_value, plain.result.objective_value);
}

// The oracle re-linearized at its own greedy profile proves the viscous
// time optimum feasible and finds its duration (the programme's optimum).
TEST(RelinearizedOracle, ProvesTheViscousTimeOptimumFeasibleAtItsDuration) {
  for (const Discretization scheme : {Discretization::kMidpoint, Discretization::kSafe}) {
    const experiments::ScenarioSolve solve = experiments::solveScenario(viscousReference(PathObjective::kTime, scheme));
    ASSERT_TRUE(solve.result.isOptimal()) << solve.result.message;
    EXPECT_TRUE(solve.summary.at("oracle_feasible").get<bool>()) << solve.summary.at("oracle_message");
    EXPECT_GE(solve.summary.at("oracle_viscous_linearizations").get<int>(), 1);
    const double duration = solve.verification.duration;
    // The programme stops when b moves by 1e-7 relative, on Ipopt's tol 1e-8.
    EXPECT_NEAR(solve.summary.at("oracle_min_duration_s").get<double>(), duration, 1e-5 * duration)
        << toString(scheme);
  }
}

TEST(RelinearizedOracle, CoulombDataIsThePlainAnalysis) {
  experiments::Scenario scenario = viscousReference(PathObjective::kTime, Discretization::kSafe);
  scenario.settings.friction = Friction::kCoulomb;
  const Model model = scenario.robot.loadModel();
  Data data(model);
  const auto path = experiments::makeScenarioPath(scenario, model);
  const PathParameterData problem_data = buildPathParameterData(model, data, *path, scenario.settings);
  const TimeOptimalProfile plain = computeTimeOptimalProfile(problem_data);
  const TimeOptimalProfile relinearized = computeRelinearizedTimeOptimalProfile(problem_data);
  EXPECT_EQ(relinearized.viscous_linearizations, 0);
  EXPECT_EQ(relinearized.b, plain.b);
  EXPECT_EQ(relinearized.duration, plain.duration);
}

TEST(SequentialConvex, ABadFrictionNameIsRefusedWithOneLine) {
  const std::string path = ::testing::TempDir() + "/bad_friction.yaml";
  std::ifstream in(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("problem:\n");
  ASSERT_NE(at, std::string::npos);
  {
    std::ofstream out(path);
    out << text.substr(0, at) << "problem:\n  friction: dry\n" << text.substr(at + 9);
  }
  try {
    (void)experiments::loadScenario(path);  // robot: irb120, by name
    FAIL() << "a bad friction name was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("friction"), std::string::npos) << message;
    EXPECT_NE(message.find("dry"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace catchopt::testing
