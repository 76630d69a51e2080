// `catchopt solve --trajectory-out FILE.csv [--sample-rate HZ]` and
// `--json-trajectory`, run as a user would: the CSV has the documented
// columns and loads back, the JSON holds the same numbers, bad rates are bad
// input (exit 2), and a solve that is not optimal writes no trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "program_run.hpp"

namespace catchopt {
namespace {

const std::string kReference = "solve --config " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml";

std::string outputFile(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(CATCHOPT_BINARY_DIR) / "tests" / "cli" / "trajectory_out";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::filesystem::remove(file);
  return file.string();
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

// Every field must parse as a whole number text (strtod to its end).
Csv loadCsv(const std::string& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream stream(text);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    return fields;
  };
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : split(line)) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      EXPECT_TRUE(end != field.c_str() && *end == '\0') << "not a number: '" << field << "'";
      row.push_back(value);
    }
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(CliTrajectory, CsvHasTheDocumentedColumnsAndMatchesTheJson) {
  const std::string file = outputFile("reference.csv");
  const ProgramRun run = runCatchopt(kReference + " --trajectory-out " + file + " --sample-rate 500 --json-trajectory");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  ASSERT_EQ(out.at("status"), "optimal");
  const nlohmann::json& trajectory = out.at("trajectory");
  EXPECT_EQ(trajectory.at("status"), "sampled");
  EXPECT_EQ(trajectory.at("file"), file);

  const Csv csv = loadCsv(file);
  std::vector<std::string> expected = {"t", "s", "sdot", "sddot"};
  for (const char* name : {"q", "qd", "qdd", "tau"}) {
    for (int j = 1; j <= 6; ++j) expected.push_back(name + std::to_string(j));
  }
  EXPECT_EQ(csv.header, expected);
  EXPECT_EQ(trajectory.at("columns").get<std::vector<std::string>>(), expected);
  const int K = trajectory.at("num_samples").get<int>();
  ASSERT_EQ(static_cast<int>(csv.rows.size()), K);
  const double T = out.at("duration_s").get<double>();
  EXPECT_EQ(csv.rows.back()[0], T);  // the last sample at T exactly
  EXPECT_EQ(csv.rows.back()[1], 1.0);
  for (int k = 0; k < K; ++k) {
    const std::vector<double>& row = csv.rows[static_cast<std::size_t>(k)];
    ASSERT_EQ(row.size(), expected.size()) << "row " << k;
    if (k + 1 < K) {
      EXPECT_DOUBLE_EQ(row[0], k / 500.0);
    }
    // Full precision: the CSV's numbers are the JSON's to the last bit.
    EXPECT_EQ(row[0], trajectory.at("t")[k].get<double>());
    EXPECT_EQ(row[1], trajectory.at("s")[k].get<double>());
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(row[4 + j], trajectory.at("q")[k][j].get<double>());
      EXPECT_EQ(row[22 + j], trajectory.at("tau")[k][j].get<double>());
    }
  }
  // The end of the path: the scenario's q_catch, at rest.
  const std::vector<double> q_catch = out.at("q_catch").get<std::vector<double>>();
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(csv.rows.back()[4 + j], q_catch[static_cast<std::size_t>(j)], 1e-15);
    EXPECT_NEAR(csv.rows.back()[10 + j], 0.0, 1e-7);
  }
}

TEST(CliTrajectory, DefaultRateIs1000HzAndTheSummarySaysWhereItWent) {
  const std::string file = outputFile("default_rate.csv");
  const ProgramRun run = runCatchopt(kReference + " --trajectory-out " + file);
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("samples at 1000 Hz"), std::string::npos) << run.out;
  const Csv csv = loadCsv(file);
  ASSERT_GT(csv.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(csv.rows[1][0], 0.001);
  EXPECT_DOUBLE_EQ(csv.rows[2][0], 0.002);
}

TEST(CliTrajectory, BadSampleRatesAreBadInput) {
  const std::string file = outputFile("refused.csv");
  for (const std::string rate : {"0", "-100", "nan", "inf", "fast", "1e12"}) {
    const ProgramRun run = runCatchopt(kReference + " --trajectory-out " + file + " --sample-rate " + rate, true);
    EXPECT_EQ(run.status, 2) << rate << ": " << run.out;
    EXPECT_NE(run.out.find("sample"), std::string::npos) << rate << ": " << run.out;
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << rate << ": " << run.out;
    EXPECT_FALSE(std::filesystem::exists(file)) << rate;
  }
  // A rate with nowhere to go is refused, not ignored.
  EXPECT_EQ(runCatchopt(kReference + " --sample-rate 100", true).status, 2);
}

TEST(CliTrajectory, AnInfeasibleSolveWritesNoTrajectoryAndSaysSo) {
  // T_catch = 0.05 s is below the time-optimal 0.11 s: infeasible.
  const std::string file = outputFile("infeasible.csv");
  const ProgramRun run = runCatchopt(kReference + " --t-catch 0.05 --json --trajectory-out " + file);
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_NE(out.at("status"), "optimal");
  EXPECT_EQ(out.at("trajectory").at("status"), "none");
  EXPECT_NE(out.at("trajectory").at("message").get<std::string>().find(out.at("status").get<std::string>()),
            std::string::npos);
  EXPECT_FALSE(out.at("trajectory").contains("t"));
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace catchopt
