// `catchopt solvers` and backend option sections of a scenario, run as a user would.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "program_run.hpp"

namespace catchopt {
namespace {

TEST(CliSolvers, JsonListsEveryBackendWithItsOptions) {
  const ProgramRun run = runCatchopt("solvers --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json listing = nlohmann::json::parse(run.out);
  std::set<std::string> names;
  for (const nlohmann::json& backend : listing.at("solvers")) {
    names.insert(backend.at("name").get<std::string>());
    EXPECT_FALSE(backend.at("summary").get<std::string>().empty());
    ASSERT_FALSE(backend.at("options").empty()) << backend.at("name");
    for (const nlohmann::json& option : backend.at("options")) {
      EXPECT_FALSE(option.at("default").get<std::string>().empty()) << option;
      EXPECT_FALSE(option.at("doc").get<std::string>().empty()) << option;
      EXPECT_TRUE(option.contains("type") && option.contains("range")) << option;
    }
  }
  EXPECT_EQ(names, (std::set<std::string>{"ipopt", "nlopt", "ceres", "reachability", "ipm", "conic", "reduced"}));
  // The typed capability of the reachability backend is in the listing.
  for (const nlohmann::json& backend : listing.at("solvers")) {
    if (backend.at("name") != "reachability") continue;
    EXPECT_EQ(backend.at("capabilities").at("problem_families"), nlohmann::json::array({"path_parameter"}));
    EXPECT_EQ(backend.at("capabilities").at("path_objectives"), nlohmann::json::array({"time"}));
  }
}

TEST(CliSolvers, TextListsOptionsWithDefaults) {
  const ProgramRun run = runCatchopt("solvers");
  ASSERT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("ipm: "), std::string::npos);
  EXPECT_NE(run.out.find("max_iter (int, default 500, >= 0)"), std::string::npos) << run.out;
}

// A scenario's ipm: section is read (the section names come from the
// registry) and the solve records the value it set.
TEST(CliSolvers, ScenarioIpmSectionSetsTheOptions) {
  std::ifstream reference(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  ASSERT_TRUE(reference.good());
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "catchopt_ipm_section.yaml";
  {
    std::ofstream scenario(path);
    scenario << reference.rdbuf() << "\nipm:\n  max_iter: 300\n  mu_init: 0.2\n";
  }
  const ProgramRun run = runCatchopt("solve --config " + path.string() + " --solver ipm --N 20 --json");
  std::filesystem::remove(path);
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result.at("status"), "optimal");
  EXPECT_EQ(result.at("solver"), "ipm");
  EXPECT_EQ(result.at("options").at("max_iter"), "300");
  EXPECT_EQ(result.at("options").at("mu_init"), "0.20000000000000001");
}

TEST(CliSolvers, BadBackendOptionIsOneLineAndExitTwo) {
  const ProgramRun run =
      runCatchopt("solve --config " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml --solver ipm --solver-option "
                  "bound_push=0.7",
                  true);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("ipm option 'bound_push': bad value '0.7' (expected in (0, 0.5))"), std::string::npos)
      << run.out;
}

}  // namespace
}  // namespace catchopt
