#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <thread>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

SweepOptions quietOptions(const std::filesystem::path& out, int jobs = 2) {
  SweepOptions options;
  options.out_dir = out.string();
  options.jobs = jobs;
  options.progress = ProgressMode::kNone;
  return options;
}

std::map<std::string, std::string> contents(const std::filesystem::path& out) {
  ResultStore store((out / "results.sqlite").string());
  std::map<std::string, std::string> rows;
  for (const auto& record : store.all()) rows[record.key] = record.status + " " + record.result_json;
  return rows;
}

TEST(SweepRunner, RunsEveryCellAndStoresItsResult) {
  const auto folder = testing::scratchFolder("run");
  const SweepSpec spec = testing::syntheticSpec(8, 3);
  const auto summary = runSweep(spec, quietOptions(folder), [](const Cell& c) { return testing::syntheticResult(c); });
  EXPECT_EQ(summary.total, 24);
  EXPECT_EQ(summary.ran, 24);
  EXPECT_EQ(summary.failed, 3);  // a = 7
  const auto rows = contents(folder);
  ASSERT_EQ(rows.size(), 24u);
  EXPECT_EQ(rows.at("a=7;b=2").substr(0, 10), "infeasible");
  EXPECT_NE(rows.at("a=2;b=3").find("\"objective_value\":2003"), std::string::npos) << rows.at("a=2;b=3");
}

TEST(SweepRunner, ResumeOfAFinishedSweepDoesNothingAndRerunWithoutResumeIsRefused) {
  const auto folder = testing::scratchFolder("resume_done");
  const SweepSpec spec = testing::syntheticSpec(3, 3);
  auto run = [](const Cell& c) { return testing::syntheticResult(c); };
  runSweep(spec, quietOptions(folder), run);
  SweepOptions resume = quietOptions(folder);
  resume.resume = true;
  const auto again = runSweep(spec, resume, run);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 9);
  EXPECT_THROW(runSweep(spec, quietOptions(folder), run), InputError);
  const SweepSpec other = testing::syntheticSpec(4, 3);
  EXPECT_THROW(runSweep(other, resume, run), InputError);  // a different spec cannot resume here
}

TEST(SweepRunner, ACrashingOrHangingCellIsRecordedAndTheSweepGoesOn) {
  const auto folder = testing::scratchFolder("crash");
  const SweepSpec spec = testing::syntheticSpec(4, 3);
  SweepOptions options = quietOptions(folder);
  options.cell_timeout_s = 0.5;
  const auto summary = runSweep(spec, options, [](const Cell& cell) -> std::string {
    const double a = testing::numberOf(cell, "a"), b = testing::numberOf(cell, "b");
    if (a == 2 && b == 2) std::abort();
    if (a == 3 && b == 1) std::this_thread::sleep_for(std::chrono::seconds(5));
    if (a == 4 && b == 3) throw std::runtime_error("bad cell");
    return testing::syntheticResult(cell);
  });
  EXPECT_EQ(summary.ran, 12);
  EXPECT_EQ(summary.worker_deaths, 2);
  const auto rows = contents(folder);
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_NE(rows.at("a=2;b=2").find("signal 6"), std::string::npos) << rows.at("a=2;b=2");
  EXPECT_NE(rows.at("a=3;b=1").find("timeout"), std::string::npos) << rows.at("a=3;b=1");
  EXPECT_NE(rows.at("a=4;b=3").find("cell threw: bad cell"), std::string::npos) << rows.at("a=4;b=3");
  EXPECT_EQ(rows.at("a=4;b=2").substr(0, 7), "optimal");
}

TEST(SweepRunner, SigkillMidSweepThenResumeGivesTheUninterruptedDatabase) {
  const auto folder = testing::scratchFolder("sigkill");
  const SweepSpec spec = testing::syntheticSpec(10, 4);
  auto slow = [](const Cell& c) { return testing::syntheticResult(c, 25); };

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    runSweep(spec, quietOptions(folder / "killed"), slow);
    _exit(0);
  }
  // Kill the sweep once some, but not all, cells are stored.
  long long stored = 0;
  for (int attempt = 0; attempt < 2000 && stored < 8; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (std::filesystem::exists(folder / "killed" / "results.sqlite")) {
      try {
        stored = ResultStore((folder / "killed" / "results.sqlite").string()).count();
      } catch (const InputError&) {
        // the database is being created
      }
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const long long before = ResultStore((folder / "killed" / "results.sqlite").string()).count();
  EXPECT_GE(before, 8);
  EXPECT_LT(before, 40);

  SweepOptions resume = quietOptions(folder / "killed");
  resume.resume = true;
  const auto summary = runSweep(spec, resume, slow);
  EXPECT_EQ(summary.skipped, before);
  EXPECT_EQ(summary.ran, 40 - before);

  runSweep(spec, quietOptions(folder / "whole"), slow);
  EXPECT_EQ(contents(folder / "killed"), contents(folder / "whole"));
}

TEST(SweepRunner, ShardsMergeIntoTheWholeSweep) {
  const auto folder = testing::scratchFolder("shards");
  const SweepSpec spec = testing::syntheticSpec(5, 5);
  auto run = [](const Cell& c) { return testing::syntheticResult(c); };
  ResultStore merged((folder / "merged.sqlite").string());
  long long total = 0;
  for (int i = 1; i <= 3; ++i) {
    SweepOptions options = quietOptions(folder / ("shard" + std::to_string(i)));
    options.shard = {i, 3};
    total += runSweep(spec, options, run).ran;
    merged.mergeFrom((folder / ("shard" + std::to_string(i)) / "results.sqlite").string());
  }
  EXPECT_EQ(total, 25);
  runSweep(spec, quietOptions(folder / "whole"), run);
  std::map<std::string, std::string> merged_rows;
  for (const auto& record : merged.all()) merged_rows[record.key] = record.status + " " + record.result_json;
  EXPECT_EQ(merged_rows, contents(folder / "whole"));
}

TEST(SweepRunner, RefusesInvalidOptions) {
  const SweepSpec spec = testing::syntheticSpec(2, 2);
  SweepOptions options;
  EXPECT_THROW(runSweep(spec, options, [](const Cell&) { return std::string("{}"); }), InputError);  // no out_dir
  options.out_dir = testing::scratchFolder("badopts").string();
  options.jobs = -1;
  EXPECT_THROW(runSweep(spec, options, [](const Cell&) { return std::string("{}"); }), InputError);
}

}  // namespace
}  // namespace catchopt::experiments
