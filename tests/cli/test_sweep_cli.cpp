// The sweep command end to end, through the built catchopt program.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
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

// store: profiles on real solves: the arrays describe the stored result
// (the time law of b gives its duration, s spans the grid, tau is nq x N),
// and export --profiles gives them back exactly.
TEST(SweepCommand, StoresProfilesAndTrajectoriesAndExportsThemExactly) {
  const auto folder = scratch("profiles");
  const auto spec = folder / "spec.yaml";
  std::ofstream(spec) << "sweep:\n  scenario: " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml\n  parameters:\n"
                      << "    objective: [time]\n    solver: [reachability, ipopt]\n    N: [50]\n  store: trajectory\n  sample_rate: 500\n";
  const CommandRun sweep =
      run("sweep " + spec.string() + " --out " + (folder / "out").string() + " --jobs 2 --no-oracle --progress none", folder);
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const CommandRun exported = run("export " + (folder / "out").string() + " --profiles --format json", folder);
  ASSERT_EQ(exported.status, 0) << exported.err;
  const auto cells = nlohmann::json::parse(exported.out);
  ASSERT_EQ(cells.size(), 2u);
  catchopt::experiments::ResultStore store((folder / "out" / "results.sqlite").string(),
                                           catchopt::experiments::StoreMode::kReadOnly);
  const auto records = store.all();
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto result = nlohmann::json::parse(records[k].result_json);
    ASSERT_EQ(records[k].status, "optimal") << records[k].result_json;
    const auto& profiles = cells[k]["profiles"];
    for (const char* name : {"s", "b", "a", "tau", "trajectory.t", "trajectory.q", "trajectory.tau"}) {
      ASSERT_TRUE(profiles.contains(name)) << name;
    }
    const auto s = profiles["s"]["values"].get<std::vector<double>>();
    const auto b = profiles["b"]["values"].get<std::vector<double>>();
    ASSERT_EQ(s.size(), 50u);
    ASSERT_EQ(b.size(), 50u);
    EXPECT_EQ(profiles["a"]["cols"].get<int>(), 49);
    EXPECT_EQ(profiles["tau"]["rows"].get<int>(), 6);
    EXPECT_EQ(profiles["tau"]["cols"].get<int>(), 50);
    EXPECT_DOUBLE_EQ(s.front(), 0.0);
    EXPECT_NEAR(s.back(), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(b.front(), result["b_init"].get<double>());
    // T = sum 2 ds / (sqrt(b_i) + sqrt(b_{i+1})) (Verscheure et al. 2009), the verifier's duration.
    double duration = 0.0;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) duration += 2.0 * (s[i + 1] - s[i]) / (std::sqrt(b[i]) + std::sqrt(b[i + 1]));
    EXPECT_NEAR(duration, result["duration_s"].get<double>(), 1e-9 * duration);
    const auto t = profiles["trajectory.t"]["values"].get<std::vector<double>>();
    EXPECT_NEAR(t.back(), result["duration_s"].get<double>(), 1e-9);
    EXPECT_NEAR(t[1] - t[0], 1.0 / 500.0, 1e-15);
    // The exported text is the stored doubles exactly.
    for (const auto& array : store.profiles(records[k].key)) {
      EXPECT_EQ(profiles[array.name]["values"].get<std::vector<double>>(), array.values) << array.name;
    }
  }
  // A sweep that stores figures only has no profiles, and its cell keys are
  // not those of the profile-storing sweep.
  const auto plain = folder / "plain.yaml";
  std::ofstream(plain) << "sweep:\n  scenario: " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml\n  parameters:\n"
                       << "    objective: [time]\n    solver: [reachability]\n    N: [50]\n";
  ASSERT_EQ(run("sweep " + plain.string() + " --out " + (folder / "plain").string() + " --no-oracle --progress none", folder).status, 0);
  const CommandRun none = run("export " + (folder / "plain").string() + " --profiles --format json", folder);
  ASSERT_EQ(none.status, 0) << none.err;
  const auto plain_cells = nlohmann::json::parse(none.out);
  ASSERT_EQ(plain_cells.size(), 1u);
  EXPECT_TRUE(plain_cells[0]["profiles"].empty());
  EXPECT_NE(plain_cells[0]["cell_key"], cells[0]["cell_key"]);
}

}  // namespace
