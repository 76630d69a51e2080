// The studies beyond the report, their quick variants through the library:
// path choice against energy (path_energy) and the sensitivity of the
// energy-optimal catch (sensitivity). Each checks figures that can be wrong:
// the cubic's stored E against a direct solve, the best path no dearer than
// the cubic, the +0 % plant equal to the nominal one bit for bit, a heavier
// forearm costing energy, an unreached torque limit changing nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/reproduce/reproduce.hpp"

namespace {

namespace fs = std::filesystem;
using catchopt::experiments::ResultStore;

fs::path scratch(const std::string& name) {
  const auto folder = fs::temp_directory_path() / ("catchopt_studies_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

catchopt::reproduce::Finding runQuick(const std::string& id, const fs::path& out) {
  catchopt::reproduce::ReproduceOptions options;
  options.quick = true;
  options.out_dir = out.string();
  options.only = {id};
  options.jobs = 2;
  const auto summary = catchopt::reproduce::runReproduce(options);
  EXPECT_EQ(summary.findings.size(), 1u);
  if (summary.findings.empty()) return {};
  return summary.findings.front();
}

std::string slurp(const fs::path& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

TEST(Studies, PathEnergyQuickAgreesWithADirectSolve) {
  const fs::path out = scratch("path_energy");
  const auto finding = runQuick("path_energy", out);
  ASSERT_NE(finding.verdict, catchopt::reproduce::Verdict::kFailed) << finding.failure;
  const fs::path folder = out / "path_energy";
  EXPECT_TRUE(fs::exists(folder / "README.md"));
  EXPECT_NE(slurp(folder / "README.md").find("**Verdict: "), std::string::npos);

  // The report's ball on the cubic [0.5, 1.5] is experiments/path_energy.yaml
  // as it stands: its stored E and T are those of a solve made here.
  const ResultStore store((folder / "results.sqlite").string(), catchopt::experiments::StoreMode::kReadOnly);
  std::map<std::string, std::map<std::string, double>> energy;  // ball -> path -> E
  for (const auto& record : store.all()) {
    const auto parameters = nlohmann::json::parse(record.parameters_json);
    const auto result = nlohmann::json::parse(record.result_json);
    if (record.status != "optimal") continue;
    energy[parameters["ball"].get<std::string>()][parameters["path"].get<std::string>()] = result["energy"].get<double>();
  }
  const std::string report_ball = "{position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}";
  const std::string cubic = "{kind: cubic, q_init: [0, 0, 0, 0, 0, 0], tangent_factors: [0.5, 1.5]}";
  ASSERT_TRUE(energy.count(report_ball) && energy[report_ball].count(cubic));
  const auto direct = catchopt::experiments::solveScenario(
      catchopt::experiments::loadScenario(CATCHOPT_SOURCE_DIR "/experiments/path_energy.yaml"));
  ASSERT_EQ(direct.summary["status"], "optimal");
  EXPECT_NEAR(energy[report_ball][cubic], direct.summary["energy"].get<double>(),
              1e-9 * direct.summary["energy"].get<double>());

  // per_throw.csv: each throw's best E is the least stored one, never above the cubic's.
  std::ifstream per_throw(folder / "per_throw.csv");
  std::string line;
  std::getline(per_throw, line);
  int rows = 0;
  while (std::getline(per_throw, line)) {
    const double ratio = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_LE(ratio, 1.0 + 1e-12) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  for (const auto& [ball, paths] : energy) {
    double least = INFINITY;
    for (const auto& [path, e] : paths) least = std::min(least, e);
    EXPECT_GT(least, 0.0) << ball;
  }
  if (!HasFailure()) fs::remove_all(out);
}

TEST(Studies, SensitivityQuickZeroPerturbationIsNominalAndMassCostsEnergy) {
  const fs::path out = scratch("sensitivity");
  const auto finding = runQuick("sensitivity", out);
  ASSERT_NE(finding.verdict, catchopt::reproduce::Verdict::kFailed) << finding.failure;
  const fs::path folder = out / "sensitivity";
  EXPECT_TRUE(fs::exists(folder / "README.md"));
  EXPECT_TRUE(fs::exists(folder / "tornado.dat"));

  const ResultStore store((folder / "mismatch" / "results.sqlite").string(), catchopt::experiments::StoreMode::kReadOnly);
  std::map<std::string, nlohmann::json> by_plant;
  for (const auto& record : store.all()) {
    by_plant[nlohmann::json::parse(record.parameters_json)["loop.plant"].get<std::string>()] =
        nlohmann::json::parse(record.result_json);
  }
  ASSERT_EQ(by_plant.size(), 6u);
  const nlohmann::json nominal = by_plant.at("{}");
  const auto energy = [](const nlohmann::json& run) { return run["energy_to_catch"].get<double>(); };
  ASSERT_TRUE(nominal["caught"].get<bool>()) << nominal.dump();
  // Every factor written out at 1 is the controller's model: the same run.
  const nlohmann::json zero = by_plant.at(
      "{link_mass_scales: [1, 1, 1, 1, 1, 1], torque_limit_scales: [1, 1, 1, 1, 1, 1], viscous_friction_scale: 1, "
      "coulomb_friction_scale: 1}");
  EXPECT_EQ(energy(zero), energy(nominal));
  EXPECT_EQ(zero["catch_position_error_m"], nominal["catch_position_error_m"]);
  // The forearm (link 3) is held out against gravity: heavier costs, lighter
  // saves (E from the start to the ball's arrival, one window for all).
  EXPECT_GT(energy(by_plant.at("{link_mass_scales: [1, 1, 1.1, 1, 1, 1]}")), energy(nominal) * 1.005);
  EXPECT_LT(energy(by_plant.at("{link_mass_scales: [1, 1, 0.9, 1, 1, 1]}")), energy(nominal) * 0.995);
  // A drive limit the motion never reaches changes nothing; one it reaches
  // can only clip the torque (and the run says it saturated).
  for (const char* plant : {"{torque_limit_scales: [1, 0.9, 1, 1, 1, 1]}", "{torque_limit_scales: [1, 1.1, 1, 1, 1, 1]}"}) {
    const nlohmann::json run = by_plant.at(plant);
    if (run["saturated_samples"].get<int>() == 0 && nominal["saturated_samples"].get<int>() == 0) {
      EXPECT_EQ(energy(run), energy(nominal)) << plant;
    } else {
      EXPECT_LE(run["peak_tau_over_limit"].get<double>(), nominal["peak_tau_over_limit"].get<double>() + 1e-12) << plant;
    }
  }
  EXPECT_LT(nominal["peak_tau_over_limit"].get<double>(), 1.0 + 1e-12);
  if (!HasFailure()) fs::remove_all(out);
}

}  // namespace
