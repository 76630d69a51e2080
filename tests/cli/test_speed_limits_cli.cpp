// An infeasible speed limit through the program: `catchopt solve` with a
// b_init above the joint speed limit prints status infeasible and exits 0
// (not bad input), and a sweep stores such a cell as infeasible.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "catchopt/experiments/result_store.hpp"
#include "program_run.hpp"

namespace catchopt {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto folder =
      std::filesystem::temp_directory_path() / ("catchopt_speed_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// experiments/reference.yaml: the joint speed limits are on (the default).
std::filesystem::path speedLimitedReference(const std::filesystem::path&) {
  return CATCHOPT_SOURCE_DIR "/experiments/reference.yaml";
}

TEST(SpeedLimitsCli, SolveWithBInitAboveTheSpeedLimitIsInfeasibleWithExitZero) {
  const auto folder = scratch("solve");
  const auto config = speedLimitedReference(folder);
  for (const std::string solver : {"ipopt", "reachability"}) {
    const ProgramRun run = runCatchopt("solve --config " + config.string() +
                                       " --objective time --b-init 10000 --oracle --json --solver " + solver);
    ASSERT_EQ(run.status, 0) << solver << ": " << run.out;
    const auto result = nlohmann::json::parse(run.out);
    EXPECT_EQ(result["status"], "infeasible") << run.out;
    EXPECT_NE(result["message"].get<std::string>().find("velocity limit of joint"), std::string::npos) << run.out;
    // The oracle agrees, and says where: point 0, a velocity limit.
    EXPECT_EQ(result["oracle_feasible"], false) << run.out;
    EXPECT_EQ(result["oracle_first_empty_stage"], 0) << run.out;
    EXPECT_NE(result["oracle_message"].get<std::string>().find("velocity of joint"), std::string::npos) << run.out;
  }
  // Within the limit the same file solves, and the speed holds densely.
  const ProgramRun ok = runCatchopt("solve --config " + config.string() + " --objective time --solver reachability --json");
  ASSERT_EQ(ok.status, 0) << ok.out;
  const auto result = nlohmann::json::parse(ok.out);
  EXPECT_EQ(result["status"], "optimal") << ok.out;
  EXPECT_LE(result["max_velocity_violation_dense"].get<double>(), 1e-6) << ok.out;
  EXPECT_LE(result["verification"]["max_velocity_violation_dense"].get<double>(), 1e-6) << ok.out;
}

TEST(SpeedLimitsCli, ASweepStoresAnInfeasibleSpeedLimitCellAsInfeasible) {
  const auto folder = scratch("sweep");
  const auto config = speedLimitedReference(folder);
  const auto spec = folder / "spec.yaml";
  std::ofstream(spec) << "sweep:\n  scenario: " << config.string()
                      << "\n  parameters:\n    solver: [ipopt, reachability]\n    objective: [time]\n    N: [10]\n"
                         "    b_init: [1, 1e4]\n";
  const ProgramRun run = runCatchopt("sweep " + spec.string() + " --out " + (folder / "out").string() +
                                     " --jobs 1 --progress none");
  ASSERT_EQ(run.status, 0) << run.out;
  experiments::ResultStore store((folder / "out" / "results.sqlite").string());
  const auto records = store.all();
  ASSERT_EQ(records.size(), 4u);
  for (const auto& record : records) {
    const auto result = nlohmann::json::parse(record.result_json);
    const bool fast = result["b_init"].get<double>() > 100.0;
    EXPECT_EQ(record.status, fast ? "infeasible" : "optimal") << record.key << ": " << record.result_json;
    if (!fast) {
      EXPECT_LE(result["max_velocity_violation_dense"].get<double>(), 1e-6) << record.result_json;
    }
  }
}

}  // namespace
}  // namespace catchopt
