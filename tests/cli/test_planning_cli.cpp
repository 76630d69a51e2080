// catch-point and path commands end to end, through the built program.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/urdf.hpp"

namespace {

struct CommandRun {
  int status = -1;
  std::string out, err;
};

const std::filesystem::path kScratch =
    std::filesystem::temp_directory_path() / ("catchopt_planning_cli_" + std::to_string(::getpid()));

CommandRun run(const std::string& arguments) {
  std::filesystem::create_directories(kScratch);
  const std::string out = (kScratch / "out.txt").string(), err = (kScratch / "err.txt").string();
  const int raw = std::system((CATCHOPT_BINARY_DIR "/cli/catchopt " + arguments + " >" + out + " 2>" + err).c_str());
  auto slurp = [](const std::string& path) {
    std::ifstream file(path);
    return std::string(std::istreambuf_iterator<char>(file), {});
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

TEST(CatchPointCommand, ReportBallIsCatchableAndTheFlangeReachesTheCatchPoint) {
  const CommandRun result = run("catch-point --ball-pos 2,0,0 --ball-vel -3.15,0,2.86 --json");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  ASSERT_TRUE(json["catchable"].get<bool>());
  const double t_catch = json["t_catch"].get<double>();
  EXPECT_GT(t_catch, 0.3);
  EXPECT_LT(t_catch, 0.6);
  const auto q = json["q_catch"].get<std::vector<double>>();
  const auto point = json["catch_point"].get<std::vector<double>>();
  const catchopt::Model model = catchopt::loadUrdf(catchopt::defaultRobotPath());
  catchopt::Data data(model);
  catchopt::forwardKinematics(model, data, Eigen::Map<const Eigen::VectorXd>(q.data(), 6));
  const Eigen::Vector3d flange = catchopt::flangePlacement(model, data).translation();
  EXPECT_LT((flange - Eigen::Vector3d(point[0], point[1], point[2])).norm(), 1e-9);
  // The ball is at the catch point at t_catch.
  const Eigen::Vector3d ball = Eigen::Vector3d(2, 0, 0) + Eigen::Vector3d(-3.15, 0, 2.86) * t_catch +
                               0.5 * Eigen::Vector3d(0, 0, -9.81) * t_catch * t_catch;
  EXPECT_LT((ball - Eigen::Vector3d(point[0], point[1], point[2])).norm(), 1e-9);
  EXPECT_GE(json["ik_solutions"].size(), 1u);
}

TEST(CatchPointCommand, AThrowAwayIsNotCatchableWithAReason) {
  const CommandRun result = run("catch-point --ball-pos 2,0,0 --ball-vel 3,0,2 --json");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_FALSE(json["catchable"].get<bool>());
  EXPECT_FALSE(json["reason"].get<std::string>().empty());
}

TEST(CatchPointCommand, BadInputsExitWithOneLine) {
  for (const char* arguments : {"catch-point --ball-pos 2,0,nan --ball-vel -3,0,2", "catch-point --ball-pos 2,0 --ball-vel -3,0,2",
                                "catch-point --ball-pos 2,0,0 --ball-vel 0,0,0", "catch-point --ball-vel -3,0,2"}) {
    const CommandRun result = run(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << arguments << ": " << result.err;
  }
}

TEST(PathCommand, WritesSamplesOfEveryKindThatStartAndEndWhereTheConfigSays) {
  std::filesystem::create_directories(kScratch);
  const auto smooth = kScratch / "smooth.yaml";
  std::ofstream(smooth) << "robot: irb120\npath:\n  kind: smooth\n  q_init: [0, 0, 0, 0, 0, 0]\n"
                           "  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]\n  num_points: 20\n";
  // Each file's q(1) (joint 2): path.yaml's moved catch point, the reference
  // scenario's q_catch, the smoothed path's q_catch, the examples' last rows.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {CATCHOPT_SOURCE_DIR "/experiments/path.yaml", "1"},
      {CATCHOPT_SOURCE_DIR "/experiments/reference.yaml", "0.6"},
      {smooth.string(), "0.6"},
      {CATCHOPT_SOURCE_DIR "/experiments/examples/irb120_waypoints.yaml", "1"},
      {CATCHOPT_SOURCE_DIR "/experiments/examples/irb120_waypoints_csv.yaml", "1"},
      {CATCHOPT_SOURCE_DIR "/experiments/examples/irb120_samples.yaml", "0.7"}};
  for (const auto& [config, q2_end] : cases) {
    const std::string out = (kScratch / "path.csv").string();
    const CommandRun result = run("path --config " + config + " --samples 11 --out " + out);
    ASSERT_EQ(result.status, 0) << config << ": " << result.err;
    std::ifstream csv(out);
    std::string header, first, line, last;
    std::getline(csv, header);
    std::getline(csv, first);
    int rows = 1;
    for (; std::getline(csv, line); ++rows) last = line;
    EXPECT_EQ(rows, 11) << config;
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 18) << header;  // s + 3 x 6 joints
    EXPECT_EQ(first.substr(0, 2), "0,") << config;
    EXPECT_EQ(last.substr(0, 2), "1,") << config << ": " << last;
    // q2 is the third field.
    const auto second_comma = last.find(',', 2);
    EXPECT_EQ(last.substr(second_comma + 1, last.find(',', second_comma + 1) - second_comma - 1), q2_end) << config;
  }
}

TEST(PathCommand, BadConfigsAreRefused) {
  const auto bad = kScratch / "bad.yaml";
  const auto spiral = kScratch / "spiral.yaml";
  std::filesystem::create_directories(kScratch);
  std::ofstream(bad) << "path:\n  q_init: [0, 0, 0, 0, 0, 0]\n  q_catch: [0, 1, 0, 0, 0, 0]\n  colour: blue\n";
  std::ofstream(spiral) << "path:\n  kind: spiral\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"path --config " + bad.string(), "path.colour: unknown key"},
      {"path --config " + spiral.string(), "path.kind: expected cubic"},
      {"path --config /nonexistent.yaml", "/nonexistent.yaml"}};
  for (const auto& [arguments, expected] : cases) {
    const CommandRun result = run(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << arguments << ": " << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
  }
}

}  // namespace
