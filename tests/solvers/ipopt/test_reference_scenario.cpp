// The reference scenario end to end: strict scenario loading, the builder's
// coefficients against inverse dynamics, a verified Ipopt optimum, and the
// `catchopt solve` command's handling of bad configs and flags.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

const std::string kReference = CATCHOPT_SOURCE_DIR "/experiments/reference.yaml";

std::string readFile(const std::string& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

TEST(ReferenceScenario, LoadsWithTheDocumentedPath) {
  const experiments::Scenario s = experiments::loadScenario(kReference);
  ASSERT_EQ(s.q_catch.size(), 6);
  const Eigen::VectorXd d = s.q_catch - s.q_init;
  EXPECT_LE((s.dq_start - 0.5 * d).norm(), 1e-15);
  EXPECT_LE((s.dq_end - 1.5 * d).norm(), 1e-15);
  EXPECT_EQ(s.settings.num_points, 50);
  EXPECT_EQ(s.settings.b_init, 2.5);
  EXPECT_EQ(s.solver, "ipopt");
  EXPECT_EQ(s.solver_options.at("ipopt").at("mu_strategy"), "adaptive");
}

TEST(ReferenceScenario, UnknownKeysAndBadValuesAreRefusedWithTheirPath) {
  const std::string text = readFile(kReference);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& expected) {
    std::string changed = text;
    const auto at = changed.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    changed.replace(at, from.size(), to);
    try {
      experiments::parseScenario(changed, "reference.yaml", CATCHOPT_SOURCE_DIR "/experiments");
      ADD_FAILURE() << "accepted: " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("  N: 50", "  Nn: 50", "problem.Nn");
  refused("  N: 50", "  N: 1", "N = 1");
  refused("  b_init: 2.5", "  b_init: -1", "b_init");
  refused("  b_init: 2.5", "  b_init: .nan", "problem.b_init");
  refused("  objective: energy", "  objective: fast", "problem.objective");
  refused("  torque_limits: peak", "  torque_limits: strong", "problem.torque_limits");
  refused("solver: ipopt", "solvr: ipopt", "solvr");
}

TEST(ReferenceScenario, CoefficientsReproduceInverseDynamics) {
  // tau = m a + c b + g must equal rnea(q, q' s', q' a + q'' b) + Fs sgn(q')
  // at every midpoint, for any (a, b).
  const experiments::Scenario s = experiments::loadScenario(kReference);
  const Model model = s.robot.loadModel();  // armature on diag(M): rnea has it too
  Data data(model);
  const auto path = experiments::makeScenarioPath(s);
  PathParameterSettings settings = s.settings;
  settings.num_points = 12;
  const PathParameterData d = buildPathParameterData(model, data, *path, settings);
  EXPECT_NEAR(d.ds, 1.0 / 11.0, 1e-15);
  EXPECT_EQ(d.tau_max, model.effort_limit);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  Eigen::VectorXd q(6), dq(6), ddq(6);
  for (int i = 0; i < d.numIntervals(); ++i) {
    const double a = u(rng) - 1.5, b = u(rng);
    path->evaluate(d.gridPoint(i) + 0.5 * d.ds, q, dq, ddq);
    rnea(model, data, q, dq * std::sqrt(b), dq * a + ddq * b);
    const Eigen::VectorXd expected =
        data.tau + model.coulomb_friction.cwiseProduct(dq.unaryExpr([](double v) { return v > 0 ? 1.0 : -1.0; }));
    const Eigen::VectorXd tau = d.m_mid.col(i) * a + d.c_mid.col(i) * b + d.g_mid.col(i);
    EXPECT_LE((tau - expected).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + expected.norm())) << "interval " << i;
  }
}

TEST(ReferenceScenario, EveryObjectiveSolvesToAVerifiedOptimum) {
  // The shipped file's problem (speed limits, safe discretization, viscous
  // friction by sequential convex steps, the robot's armature) through the
  // same pipeline as `catchopt solve`.
  experiments::Scenario s = experiments::loadScenario(kReference);
  ASSERT_TRUE(s.robot.armature.has_value());
  double time_optimum = 0.0;
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
    s.settings.objective = objective;
    const experiments::ScenarioSolve solve = experiments::solveScenario(s, experiments::ScenarioRunOptions{});
    ASSERT_EQ(solve.result.status, SolveStatus::kOptimal) << toString(objective) << ": " << solve.result.message;
    const PathVerification& v = solve.verification;
    EXPECT_TRUE(v.passed) << toString(objective);
    EXPECT_LE(v.duration, *s.settings.t_catch + 1e-9);
    EXPECT_LE(v.max_torque_violation_dense, 1e-6) << toString(objective);
    EXPECT_LE(v.max_velocity_violation_dense, 1e-6) << toString(objective);
    if (objective == PathObjective::kTime) time_optimum = v.duration;
    // Nothing is faster than the time optimum.
    EXPECT_GE(v.duration, time_optimum - 1e-7) << toString(objective);
  }
}

struct CommandResult {
  int status;
  std::string output;
};

CommandResult runCatchopt(const std::string& arguments) {
  const std::string command = std::string(CATCHOPT_BINARY_DIR) + "/cli/catchopt " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

TEST(SolveCommand, BadInputGivesOneLineAndExitStatusTwo) {
  const std::string config = "--config " + kReference;
  for (const std::string& args : std::vector<std::string>{config + " --N 1", config + " --b-init -1", config + " --b-init nan", config + " --objective fast",
        config + " --solver nosuch", std::string("--config /nonexistent.yaml"), config + " --solver-option nosuch=1",
        config + " --t-catch 0"}) {
    const CommandResult r = runCatchopt("solve " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  }
}

TEST(SolveCommand, JsonCarriesTheVerifiedFigures) {
  const CommandResult r = runCatchopt("solve --config " + kReference + " --objective time --N 20 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* key : {"\"status\":\"optimal\"", "\"solver\":\"ipopt\"", "\"solver_status\"", "\"objective\":\"time\"",
                          "\"N\":20", "\"b_init\"", "\"duration_s\"", "\"energy\"", "\"objective_value\"",
                          "\"iterations\"", "\"solve_ms\"", "\"max_torque_violation\"", "\"min_b\"",
                          "\"verification\"", "\"options\""}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace catchopt
