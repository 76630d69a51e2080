// The sweep command end to end, through the built catchopt program.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "catchopt/experiments/result_store.hpp"

namespace {

const std::string kProgram = CATCHOPT_BINARY_DIR "/cli/catchopt";

struct CommandRun {
  int status = -1;
  std::string out, err;
};

CommandRun run(const std::string& arguments, const std::filesystem::path& folder) {
  const std::string out = (folder / "stdout.txt").string(), err = (folder / "stderr.txt").string();
  const std::string command = kProgram + " " + arguments + " >" + out + " 2>" + err;
  CommandRun result;
  const int raw = std::system(command.c_str());
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const std::string& path) {
    std::ifstream file(path);
    return std::string(std::istreambuf_iterator<char>(file), {});
  };
  result.out = slurp(out);
  result.err = slurp(err);
  return result;
}

std::filesystem::path scratch(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / ("catchopt_sweep_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::filesystem::path writeSpec(const std::filesystem::path& folder, const std::string& parameters) {
  const auto path = folder / "spec.yaml";
  std::ofstream(path) << "sweep:\n  scenario: " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml\n  parameters:\n"
                      << parameters;
  return path;
}

TEST(SweepCommand, RunsASmallSweepAndAgreesWithTheOracle) {
  const auto folder = scratch("small");
  // b_init far above the feasible interval makes some cells infeasible.
  const auto spec = writeSpec(folder, "    solver: [ipopt, reachability]\n    objective: [time]\n    N: [8, 16]\n"
                                      "    b_init: [1, 1e4]\n");
  const CommandRun first = run("sweep " + spec.string() + " --out " + (folder / "out").string() + " --jobs 2 --progress none", folder);
  ASSERT_EQ(first.status, 0) << first.err;
  catchopt::experiments::ResultStore store((folder / "out" / "results.sqlite").string());
  const auto records = store.all();
  ASSERT_EQ(records.size(), 8u);
  for (const auto& record : records) {
    const auto result = nlohmann::json::parse(record.result_json);
    ASSERT_TRUE(result.contains("oracle_feasible")) << record.result_json;
    ASSERT_TRUE(result["oracle_feasible"].is_boolean()) << record.result_json;
    const bool feasible = result["oracle_feasible"].get<bool>();
    // Every backend's verdict must match the exact one on these easy cells.
    EXPECT_EQ(record.status, feasible ? "optimal" : "infeasible") << record.key << ": " << record.result_json;
    if (feasible) {
      EXPECT_NEAR(result["duration_s"].get<double>(), result["oracle_min_duration_s"].get<double>(),
                  1e-4 * result["oracle_min_duration_s"].get<double>())
          << record.key;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(folder / "out" / "results.csv"));
  EXPECT_TRUE(std::filesystem::exists(folder / "out" / "summary.md"));

  const CommandRun again = run("sweep " + spec.string() + " --out " + (folder / "out").string() + " --progress none", folder);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  const CommandRun resumed = run("sweep " + spec.string() + " --out " + (folder / "out").string() + " --resume --progress none", folder);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("8 already stored, 0 run"), std::string::npos) << resumed.out;
}

TEST(SweepCommand, RefusesBadSpecsWithOneLine) {
  const auto folder = scratch("bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"    solver: [ipopt, simplex]\n", "unknown solver 'simplex'"},
      {"    N: [1]\n", "N"},
      {"    b_init: [-1]\n", "b_init"},
      {"    objective: [fastest]\n", "objective"},
      {"    Nn: [10]\n", "Nn"},
      {"    N: []\n", "empty list"},
  };
  for (const auto& [parameters, expected] : cases) {
    const auto spec = writeSpec(folder, parameters);
    const CommandRun result = run("sweep " + spec.string() + " --out " + (folder / "out").string() + " --progress none", folder);
    EXPECT_EQ(result.status, 2) << parameters;
    EXPECT_NE(result.err.find(expected), std::string::npos) << parameters << " -> " << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  const CommandRun missing = run("sweep " + (folder / "nothing.yaml").string(), folder);
  EXPECT_EQ(missing.status, 2);
  const CommandRun shard = run("sweep " + writeSpec(folder, "    N: [10]\n").string() + " --shard 3/2", folder);
  EXPECT_EQ(shard.status, 2);
  EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
}

}  // namespace
