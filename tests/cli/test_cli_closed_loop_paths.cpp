// `catchopt simulate` on a waypoint path, run as a user would: the shipped
// example is caught where the path ends; a ball that never passes there is
// a result (exit 0, "caught": false and a message), not an error; a first
// path leaving a joint range is bad input (exit 2, one line).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "program_run.hpp"

namespace catchopt {
namespace {

const std::string kExample = CATCHOPT_SOURCE_DIR "/experiments/examples/closed_loop_waypoints.yaml";

std::string scratchFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(CATCHOPT_BINARY_DIR) / "tests" / "cli" / "closed_loop_paths";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

// The example's path and loop with another ball (and the CSV named absolutely).
std::string withBall(const std::string& ball) {
  return "robot: irb120\n"
         "path: {kind: waypoints, file: " CATCHOPT_SOURCE_DIR "/experiments/examples/irb120_waypoints.csv}\n"
         "problem: {N: 15, objective: energy, friction: coulomb}\n" +
         ball +
         "loop: {termination_tolerance: 0.25, plant: {viscous_friction_scale: 0.0}}\n"
         "solver: ipm\n";
}

TEST(CliClosedLoopPaths, WaypointExampleIsCaughtAtThePathsEnd) {
  const ProgramRun run = runCatchopt("simulate --config " + kExample + " --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_TRUE(summary["caught"].get<bool>()) << run.out;
  EXPECT_EQ(summary["failed_solves"].get<int>(), 0);
  EXPECT_NEAR(summary["t_catch"].get<double>(), 0.7, 1e-6);
  EXPECT_LT(summary["catch_position_error_m"].get<double>(), 0.02);
  EXPECT_FALSE(summary.contains("message")) << run.out;
}

TEST(CliClosedLoopPaths, ABallThatMissesThePathsEndIsANotCaughtResult) {
  // The example's throw from 1 m further left: it passes 1 m beside the tool point.
  const std::string file = scratchFile(
      "missed.yaml",
      withBall("ball: {position: [2.0, 1.5, 0.0], velocity: [-2.3873528076383193, -0.029970594493496136, 3.93198266866028]}\n"));
  const ProgramRun run = runCatchopt("simulate --config " + file + " --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_FALSE(summary["caught"].get<bool>());
  ASSERT_TRUE(summary.contains("message")) << run.out;
  const std::string message = summary["message"].get<std::string>();
  EXPECT_NE(message.find("not catchable on this path: the ball passes 1 m"), std::string::npos) << message;
  EXPECT_GT(summary["solves"].get<int>(), 0);  // the run happened
}

TEST(CliClosedLoopPaths, AFirstPathLeavingAJointRangeIsBadInput) {
  const std::string file = scratchFile(
      "leaving.yaml", "robot: irb120\n"
                      "path: {kind: waypoints, waypoints: [[0, 0, 0, 0, 0, 0], [0.5, 0, 1.2, 0, 0, 0], [1, 0, 1.2, 0, 0, 0]]}\n"
                      "problem: {N: 15}\n"
                      "ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}\n"
                      "loop: {}\n");
  const ProgramRun run = runCatchopt("simulate --config " + file, true);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("path.waypoints: the path leaves joint 3's range"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << run.out;  // one line
}

}  // namespace
}  // namespace catchopt
