// catch-point and path commands end to end, through the built program.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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
  for (const char* kind : {"cubic", "quartic", "smooth"}) {
    const std::string out = (kScratch / (std::string(kind) + ".csv")).string();
    const CommandRun result = run("path --config " CATCHOPT_SOURCE_DIR "/experiments/path.yaml --kind " +
                                  std::string(kind) + " --out " + out);
    ASSERT_EQ(result.status, 0) << kind << ": " << result.err;
    std::ifstream csv(out);
    std::string header, first, line, last;
    std::getline(csv, header);
    std::getline(csv, first);
    while (std::getline(csv, line)) last = line;
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 18) << header;  // s + 3 x 6 joints
    EXPECT_EQ(first.substr(0, 2), "0,") << kind;
    EXPECT_EQ(last.substr(0, 2), "1,") << kind << ": " << last;
  }
}

TEST(PathCommand, BadConfigsAreRefused) {
  const auto bad = kScratch / "bad.yaml";
  std::filesystem::create_directories(kScratch);
  std::ofstream(bad) << "path: {q_init: [0, 0, 0, 0, 0, 0], q_catch: [0, 1, 0, 0, 0, 0]}\ncolour: blue\n";
  const std::vector<std::string> cases = {"path --config " + bad.string() + " --kind cubic",
                                         "path --config " CATCHOPT_SOURCE_DIR "/experiments/path.yaml --kind spiral",
                                         "path --config /nonexistent.yaml --kind cubic"};
  for (const std::string& arguments : cases) {
    const CommandRun result = run(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << arguments << ": " << result.err;
  }
}

}  // namespace
