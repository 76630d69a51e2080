// The `path:` section (path_config.hpp): every kind read and built, the
// cubic kind identical to the scenario's old cubic, bad sections refused with
// one line naming the key path, and the shipped examples of
// experiments/examples/ solved time- and energy-optimally.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/path/waypoint_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"

namespace catchopt::experiments {
namespace {

const std::filesystem::path kScratch = std::filesystem::temp_directory_path() / "catchopt_test_path_config";
const std::string kExamples = CATCHOPT_SOURCE_DIR "/experiments/examples";

const Model& robot() {
  static const Model model = loadUrdf(defaultRobotPath());
  return model;
}

PathConfig read(const std::string& section, const std::string& base_dir = kScratch.string()) {
  return readPathConfig(YamlReader::fromString("path:\n" + section, "test.yaml").child("path"), base_dir);
}

std::string writeScratch(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kScratch);
  std::ofstream(kScratch / name) << text;
  return (kScratch / name).string();
}

Eigen::VectorXd q(const GeometricPath& path, double s) {
  Eigen::VectorXd value(path.dof()), dq(path.dof()), ddq(path.dof());
  path.evaluate(s, value, dq, ddq);
  return value;
}

const std::string kWaypoints =
    "  waypoints:\n"
    "    - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n"
    "    - [0.4, 0.2, 0.1, 0.0, -0.3, 0.0]\n"
    "    - [0.7, 0.5, -0.1, 0.2, -0.6, 0.2]\n";

// The refusal of a bad section: InputError, one line, naming expected.
void expectRefused(const std::function<void()>& make, const std::string& expected) {
  try {
    make();
    ADD_FAILURE() << "accepted, expected a refusal naming: " << expected;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(PathConfig, CubicKindIsTheScenarioCubicBitForBit) {
  const Scenario scenario = loadScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  ASSERT_EQ(scenario.path.kind, "cubic");
  const Eigen::VectorXd d = scenario.q_catch - scenario.q_init;
  const CubicPath old_cubic(scenario.q_init, scenario.q_catch, 0.5 * d, 1.5 * d);
  const auto path = makeScenarioPath(scenario, robot());
  for (double s = 0.0; s <= 1.0; s += 1.0 / 64) EXPECT_EQ(q(*path, s), q(old_cubic, s)) << s;
}

TEST(PathConfig, QuarticKindIsTheReportsRegeneration) {
  const PathConfig config = read(
      "  kind: quartic\n  q_init: [0, 0, 0, 0, 0, 0]\n  q_catch_previous: [0, 1, -0.2, 0, -1.3, 0]\n"
      "  q_catch: [0.05, 1.0, -0.15, 0, -1.3, 0.05]\n  s_now: 0.3\n  num_samples: 40\n");
  EXPECT_FALSE(config.q_catch_previous->isApprox(*config.q_catch));
  const auto path = makePath(config, robot());
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), q1 = *config.q_catch_previous;
  const CubicPath cubic(q0, q1, 0.5 * q1, 1.5 * q1);
  const QuarticPath expected = QuarticPath::regenerate(cubic, 0.3, *config.q_catch, 40);
  for (double s : {0.0, 0.3, 0.8, 1.0}) EXPECT_LT((q(*path, s) - q(expected, s)).norm(), 1e-15);
  EXPECT_LT((q(*path, 1.0) - *config.q_catch).norm(), 1e-12);
}

TEST(PathConfig, WaypointsInlineAndFromCsvGiveTheSamePath) {
  const PathConfig inline_config = read("  kind: waypoints\n" + kWaypoints);
  writeScratch("w.csv", "# three waypoints\nq1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n\n0.4,0.2,0.1,0,-0.3,0\n0.7, 0.5, -0.1, 0.2, -0.6, 0.2\n");
  writeScratch("w_bare.csv", "0,0,0,0,0,0\n0.4,0.2,0.1,0,-0.3,0\n0.7,0.5,-0.1,0.2,-0.6,0.2\n");
  const PathConfig csv = read("  kind: waypoints\n  file: w.csv\n");
  const PathConfig bare = read("  kind: waypoints\n  file: w_bare.csv\n");
  EXPECT_EQ(csv.points, inline_config.points);
  EXPECT_EQ(bare.points, inline_config.points);
  EXPECT_EQ(csv.data_key, "path.file");
  EXPECT_EQ(inline_config.data_key, "path.waypoints");
  const auto a = makePath(inline_config, robot()), b = makePath(csv, robot());
  const WaypointPath reference(inline_config.points);
  for (double s : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    EXPECT_EQ(q(*a, s), q(*b, s));
    EXPECT_EQ(q(*a, s), q(reference, s));
  }
  EXPECT_FALSE(inline_config.needsCatch());
  EXPECT_EQ(inline_config.end(), inline_config.points.row(2).transpose());
}

TEST(PathConfig, WaypointKnotsAndTangentsAreHonoured) {
  const PathConfig config =
      read("  kind: waypoints\n" + kWaypoints + "  s: [0, 0.3, 1]\n  dq_end: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]\n");
  const auto path = makePath(config, robot());
  EXPECT_LT((q(*path, 0.3) - config.points.row(1).transpose()).norm(), 1e-14);
  Eigen::VectorXd value(6), dq(6), ddq(6);
  path->evaluate(1.0, value, dq, ddq);
  EXPECT_LT((dq - Eigen::VectorXd::Constant(6, 0.1)).norm(), 1e-12);
  path->evaluate(0.0, value, dq, ddq);
  EXPECT_LT(ddq.norm(), 1e-12);  // natural start
}

TEST(PathConfig, SamplesFromCsvReproduceTheTable) {
  std::string table = "s,q1,q2,q3,q4,q5,q6\n";
  for (int k = 0; k <= 20; ++k) {
    const double s = k / 20.0;
    table += std::to_string(s);
    for (int j = 0; j < 6; ++j) table.append(",").append(std::to_string(0.3 * std::sin(s + j)));
    table += "\n";
  }
  writeScratch("samples.csv", table);
  const PathConfig config = read("  kind: samples\n  file: samples.csv\n");
  ASSERT_EQ(config.points.rows(), 21);
  const auto path = makePath(config, robot());
  EXPECT_NEAR(q(*path, 0.5)(2), config.points(10, 2), 1e-14);
  // Between the samples: the function to the spline's O(h^4) (h = 0.05) and
  // the table's 6-digit rounding.
  EXPECT_NEAR(q(*path, 0.525)(2), 0.3 * std::sin(0.525 + 2), 2e-6);
}

TEST(PathConfig, SmoothKindSolvesTheSmoothingProblem) {
  const PathConfig config = read(
      "  kind: smooth\n  q_init: [0, 0, 0, 0, 0, 0]\n  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]\n  num_points: 12\n");
  EXPECT_EQ(config.smoothing.num_points, 12);
  EXPECT_EQ(config.smoothing_solver, "ceres");
  const auto path = makePath(config, robot());
  EXPECT_LT((q(*path, 1.0) - *config.q_catch).norm(), 1e-12);
  EXPECT_LT(q(*path, 0.0).norm(), 1e-12);
}

TEST(PathConfig, SmoothWaypointCountPassesThroughTheOptimumsPoints) {
  const std::string section =
      "  kind: smooth\n  q_init: [0, 0, 0, 0, 0, 0]\n  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]\n  num_points: 13\n";
  const auto spline = makePath(read(section), robot());  // through all 13 points, at s = i / 12
  const PathConfig config = read(section + "  waypoint_count: 4\n");
  EXPECT_EQ(config.waypoint_count, 4);
  const auto waypoints = makePath(config, robot());
  // Points 0, 4, 8, 12 of the optimum, at their chord-length knots.
  Eigen::MatrixXd points(4, 6);
  for (int k = 0; k < 4; ++k) points.row(k) = q(*spline, 4.0 * k / 12.0).transpose();
  const Eigen::VectorXd knots = WaypointPath::chordLengthKnots(points);
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT((q(*waypoints, knots[k]) - points.row(k).transpose()).norm(), 1e-9) << k;
  }
  // Between them it is not the spline through every point.
  EXPECT_GT((q(*waypoints, 0.5) - q(*spline, 0.5)).norm(), 1e-6);
  expectRefused([&] { read(section + "  waypoint_count: 1\n"); }, "path.waypoint_count");
  expectRefused([&] { read(section + "  waypoint_count: 14\n"); }, "path.waypoint_count");
}

TEST(PathConfig, BadSectionsAreRefusedWithOneLineNamingTheKey) {
  writeScratch("short.csv", "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0.4,0.2,0.1,0,-0.3\n");
  writeScratch("nan.csv", "0,0,0,0,0,0\n0.4,0.2,nan,0,-0.3,0\n");
  writeScratch("nan_first.csv", "q1,q2,q3,q4,q5,q6\nnan,0,0,0,0,0\n0.4,0.2,0.1,0,-0.3,0\n");
  writeScratch("text.csv", "0,0,0,0,0,0\n0.4,0.2,x,0,-0.3,0\n");
  writeScratch("unordered.csv", "0,0,0\n0.5,1,1\n0.4,2,2\n0.8,3,3\n1,4,4\n");
  writeScratch("repeated.csv", "0,0,0,0,0,0\n0,0,0,0,0,0\n1,0,0,0,0,0\n");
  const std::string cubic = "  q_init: [0, 0, 0, 0, 0, 0]\n  q_catch: [0, 1, 0, 0, 0, 0]\n";
  expectRefused([&] { read(cubic + "  colour: blue\n"); }, "test.yaml: path.colour: unknown key");
  expectRefused([&] { read("  kind: spiral\n" + cubic); }, "path.kind: expected cubic, quartic");
  expectRefused([&] { read("  type: cubic\n" + cubic); }, "path.type: renamed to 'kind'");
  expectRefused([&] { read("  kind: cubic\n" + cubic + "  s_now: 0.3\n"); }, "path.s_now: unknown key");
  expectRefused([&] { read(cubic + "  dq_start: [0, 0, 0, 0, 0, 0]\n"); }, "path.dq_end: give dq_start and dq_end together");
  expectRefused([&] { read("  q_init: [0, 0, 0]\n  q_catch: [0, 1, 0, 0, 0, 0]\n"); }, "path.q_catch: expected 3 numbers");
  expectRefused([&] { read("  kind: waypoints\n  file: short.csv\n"); }, "path.file: " + (kScratch / "short.csv").string() + ":3: expected 6 columns, got 5");
  expectRefused([&] { read("  kind: waypoints\n  file: nan.csv\n"); }, "nan.csv:2: expected 6 finite numbers");
  expectRefused([&] { read("  kind: waypoints\n  file: nan_first.csv\n"); }, "nan_first.csv:2: expected 6 finite numbers");
  expectRefused([&] { read("  kind: waypoints\n  file: text.csv\n"); }, "text.csv:2: expected 6 finite numbers");
  expectRefused([&] { read("  kind: waypoints\n  file: missing.csv\n"); }, "path.file: " + (kScratch / "missing.csv").string() + ": cannot read");
  expectRefused([&] { read("  kind: waypoints\n  file: repeated.csv\n"); }, "path.file: waypoints: waypoint 2 repeats waypoint 1");
  expectRefused([&] { read("  kind: waypoints\n" + kWaypoints + "  s: [0, 0.6, 0.5]\n"); }, "path.s: spline: knots must increase strictly");
  expectRefused([&] { read("  kind: waypoints\n" + kWaypoints + "  s: [0, 0.5]\n"); }, "path.s: expected 3 numbers");
  expectRefused([&] { read("  kind: waypoints\n" + kWaypoints + "  file: w.csv\n"); }, "path: give either waypoints");
  expectRefused([&] { read("  kind: waypoints\n  waypoints:\n    - [0, 0, 0]\n    - [1, .nan, 0]\n"); }, "path.waypoints[1][1]: expected a finite number");
  expectRefused([&] { read("  kind: waypoints\n  waypoints:\n    - [0, 0, 0]\n    - [1, 0]\n"); }, "path.waypoints[1]: expected 3 numbers");
  expectRefused([&] { read("  kind: samples\n  file: unordered.csv\n"); }, "path.file: spline: knots must increase strictly, knot 3 (s = 0.4) follows s = 0.5");
  expectRefused([&] { read("  kind: smooth\n" + cubic + "  num_points: 2\n"); }, "path");
  // Built for a robot of another joint count.
  expectRefused([&] { makePath(read("  kind: waypoints\n  waypoints: [[0, 0, 0], [1, 0, 0]]\n"), robot()); },
                "test.yaml: path.waypoints: 3 joints, the robot");
}

TEST(PathConfig, APathLeavingAJointRangeIsRefusedNamingSAndJoint) {
  // Joint 3's range is [-1.91986, 1.22173] rad: every waypoint is inside,
  // but the spline through joint 3's 0, 1.2, 1.2 arrives at the second one
  // still rising and overshoots it between the last two (q = 1.2247 at
  // s = 0.84).
  const PathConfig config = read(
      "  kind: waypoints\n  waypoints:\n    - [0, 0, 0, 0, 0, 0]\n    - [0.5, 0, 1.2, 0, 0, 0]\n    - [1, 0, 1.2, 0, 0, 0]\n");
  try {
    makePath(config, robot());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test.yaml: path.waypoints: the path leaves joint 3's range [-1.91986, 1.22173] rad at s = 0.8396"),
              std::string::npos)
        << message;
  }
  // The scenario reader refuses it the same way when the scenario is built.
  const std::string file = writeScratch(
      "leaving.yaml", "path:\n  kind: waypoints\n  waypoints: [[0, 0, 0, 0, 0, 0], [0.5, 0, 1.2, 0, 0, 0], [1, 0, 1.2, 0, 0, 0]]\n"
                      "problem:\n  b_init: 0\n  t_catch: none\n");
  expectRefused([&] { makeScenarioPath(loadScenario(file)); }, "path.waypoints: the path leaves joint 3's range");
}

// A ball beside a path that fixes its own end: the catch point is the tool
// at the last waypoint, T_catch the flight's nearest approach to it, and the
// problem's T <= T_catch follows (t_catch: ball by default).
TEST(PathConfig, KindsThatFixTheirEndTakeTheBallsPassAsTCatch) {
  const Eigen::Vector3d x0(2.0, 0.5, 0.0), v0(-2.3873528076383193, -0.029970594493496136, 3.93198266866028);
  const std::string file = writeScratch(
      "ball.yaml", "path:\n  kind: waypoints\n" + kWaypoints + "    - [1.0, 1.0, -0.4, 0.3, -1.0, 0.4]\n" +
                       "problem:\n  b_init: 0\nball:\n  position: [2.0, 0.5, 0.0]\n"
                       "  velocity: [-2.3873528076383193, -0.029970594493496136, 3.93198266866028]\n");
  const Scenario scenario = loadScenario(file);
  ASSERT_TRUE(scenario.ball);
  // The throw passes the tool point at the last waypoint at t = 0.7 s.
  EXPECT_NEAR(scenario.ball->t_catch, 0.7, 1e-6);
  const Eigen::Vector3d at_pass = x0 + 0.7 * v0 + 0.5 * 0.49 * Eigen::Vector3d(0.0, 0.0, -9.81);
  EXPECT_LT((scenario.ball->catch_point - at_pass).norm(), 1e-6);
  ASSERT_TRUE(scenario.settings.t_catch);
  EXPECT_DOUBLE_EQ(*scenario.settings.t_catch, scenario.ball->t_catch);
  EXPECT_LT((scenario.q_catch - (Eigen::VectorXd(6) << 1.0, 1.0, -0.4, 0.3, -1.0, 0.4).finished()).norm(), 1e-12);
}

TEST(PathConfig, EveryKeyHasOneDocumentedRow) {
  std::set<std::string> seen;
  for (const ConfigKey& key : pathConfigKeys()) {
    EXPECT_TRUE(key.path == "path" || key.path.rfind("path.", 0) == 0u) << key.path;
    EXPECT_TRUE(seen.insert(key.path).second) << "twice: " << key.path;
    EXPECT_FALSE(key.type.empty() || key.default_value.empty() || key.meaning.empty()) << key.path;
  }
  // Every key a kind accepts is a documented row: a file using each row's key
  // in a kind that does not take it is refused by name, and no key outside
  // the rows is accepted.
  const std::vector<std::string> names = keyNames(pathConfigKeys(), "path");
  EXPECT_EQ(names.size() + 1, pathConfigKeys().size());  // and the section's own row
  for (const char* key : {"kind", "q_init", "q_catch", "tangent_factors", "dq_start", "dq_end", "s_now",
                          "q_catch_previous", "num_samples", "num_points", "weight_gravity", "weight_velocity",
                          "weight_acceleration", "solver", "waypoints", "file", "s"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), key), names.end()) << key;
  }
}

TEST(Examples, EveryExampleSolvesTimeAndEnergyOptimally) {
  for (const char* name : {"irb120_waypoints.yaml", "irb120_waypoints_csv.yaml", "irb120_samples.yaml"}) {
    Scenario scenario = loadScenario(kExamples + "/" + name);
    EXPECT_TRUE(scenario.path.kind == "waypoints" || scenario.path.kind == "samples") << name;
    double time_optimum = 0.0;
    for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
      scenario.settings.objective = objective;
      const ScenarioSolve solve = solveScenario(scenario, {.with_oracle = false, .solver_options = {}, .trajectory = std::nullopt});
      ASSERT_EQ(solve.result.status, SolveStatus::kOptimal) << name << " " << toString(objective) << ": "
                                                           << solve.result.message;
      EXPECT_TRUE(solve.verification.passed) << name;
      const double duration = solve.verification.duration;
      if (objective == PathObjective::kTime) time_optimum = duration;
      EXPECT_GE(duration, time_optimum - 1e-7) << name << ": nothing is faster than the time optimum";
      EXPECT_GT(duration, 0.05) << name;
    }
  }
}

}  // namespace
}  // namespace catchopt::experiments
