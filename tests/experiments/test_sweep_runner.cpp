#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <thread>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/folder_lock.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_merge.hpp"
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
  for (const auto& record : store.all()) rows[record.label] = record.status + " " + record.result_json;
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

TEST(SweepRunner, TheStatusesThatAreResultsAreNotCountedAsFailures) {
  // A study whose cells end in statuses of their own (a catch study's
  // caught / missed) names them: only the others count as failed.
  const auto folder = testing::scratchFolder("result_statuses");
  SweepOptions options = quietOptions(folder);
  options.result_statuses = {"optimal", "infeasible"};
  const auto summary =
      runSweep(testing::syntheticSpec(8, 3), options, [](const Cell& c) { return testing::syntheticResult(c); });
  EXPECT_EQ(summary.ran, 24);
  EXPECT_EQ(summary.failed, 0);
  options.result_statuses.clear();
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("result_statuses"), std::string::npos) << error;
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
}

TEST(SweepRunner, AGrownSweepRunsOnlyItsNewCells) {
  const auto folder = testing::scratchFolder("grow");
  auto run = [](const Cell& c) { return testing::syntheticResult(c); };
  runSweep(testing::syntheticSpec(3, 3), quietOptions(folder), run);
  SweepOptions resume = quietOptions(folder);
  resume.resume = true;
  // One more value of a: the old 9 cells keep their keys, though every
  // cell index after the first row moved.
  const auto grown = runSweep(testing::syntheticSpec(4, 3), resume, run);
  EXPECT_EQ(grown.skipped, 9);
  EXPECT_EQ(grown.ran, 3);
  EXPECT_EQ(grown.stale, 0);
  runSweep(testing::syntheticSpec(4, 3), quietOptions(folder / "whole"), run);
  EXPECT_EQ(contents(folder), contents(folder / "whole"));
  const auto records = ResultStore((folder / "results.sqlite").string()).all();
  ASSERT_EQ(records.size(), 12u);
  for (std::size_t k = 0; k < records.size(); ++k) EXPECT_EQ(records[k].index, static_cast<int>(k));
}

TEST(SweepRunner, CellsLeftOutOfTheSweepAreReportedStaleAndPrunedOnlyWhenAsked) {
  const auto folder = testing::scratchFolder("stale");
  auto run = [](const Cell& c) { return testing::syntheticResult(c); };
  runSweep(testing::syntheticSpec(4, 3), quietOptions(folder), run);
  SweepOptions resume = quietOptions(folder);
  resume.resume = true;
  const auto shrunk = runSweep(testing::syntheticSpec(3, 3), resume, run);
  EXPECT_EQ(shrunk.ran, 0);
  EXPECT_EQ(shrunk.stale, 3);
  {
    ResultStore store((folder / "results.sqlite").string());
    EXPECT_EQ(store.count(), 12);       // kept
    EXPECT_EQ(store.all().size(), 9u);  // not exported
    EXPECT_EQ(sweepStatus(testing::syntheticSpec(3, 3), folder.string()).stale, 3);
  }
  resume.prune = true;
  EXPECT_EQ(runSweep(testing::syntheticSpec(3, 3), resume, run).pruned, 3);
  EXPECT_EQ(ResultStore((folder / "results.sqlite").string()).count(), 9);
}

TEST(SweepRunner, ASecondWriterIsRefusedNamingTheHolder) {
  const auto folder = testing::scratchFolder("lock");
  const FolderLock held(folder.string());
  try {
    runSweep(testing::syntheticSpec(2, 2), quietOptions(folder), [](const Cell& c) { return testing::syntheticResult(c); });
    FAIL() << "a locked folder was written";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("pid " + std::to_string(::getpid())), std::string::npos) << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "results.sqlite"));
}

TEST(SweepRunner, AForkedChildDoesNotKeepTheFolderLocked) {
  // A sweep's workers are forked while it holds the lock; when the sweep is
  // gone (a SIGKILL), a worker that lingers must not keep the folder locked.
  const auto folder = testing::scratchFolder("lock_child");
  pid_t child = -1;
  int started[2];
  ASSERT_EQ(::pipe(started), 0);
  {
    const FolderLock held(folder.string());
    child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const char byte = 1;  // the child runs (its fork handlers have run)
      if (::write(started[1], &byte, 1) != 1) _exit(1);
      ::sleep(5);  // outlives the parent's lock by far
      _exit(0);
    }
    char byte = 0;
    ASSERT_EQ(::read(started[0], &byte, 1), 1);
  }
  ::close(started[0]);
  ::close(started[1]);
  bool taken = false;
  try {
    const FolderLock again(folder.string());
    taken = true;
  } catch (const InputError& error) {
    ADD_FAILURE() << error.what();
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(taken);
}

TEST(SweepRunner, RetryFailedRerunsKilledAndTimedOutCellsOnly) {
  const auto folder = testing::scratchFolder("retry");
  const SweepSpec spec = testing::syntheticSpec(3, 2);
  SweepOptions options = quietOptions(folder);
  options.cell_timeout_s = 0.5;
  runSweep(spec, options, [](const Cell& cell) -> std::string {
    const double a = testing::numberOf(cell, "a"), b = testing::numberOf(cell, "b");
    if (a == 1 && b == 1) ::raise(SIGKILL);
    if (a == 2 && b == 2) std::this_thread::sleep_for(std::chrono::seconds(5));
    if (a == 3 && b == 1) throw std::runtime_error("bad cell");
    return testing::syntheticResult(cell);
  });
  std::map<std::string, std::string> failures;
  for (const auto& record : ResultStore((folder / "results.sqlite").string()).all()) failures[record.label] = record.failure;
  EXPECT_EQ(failures.at("a=1;b=1"), "signal");
  EXPECT_EQ(failures.at("a=2;b=2"), "timeout");
  EXPECT_EQ(failures.at("a=3;b=1"), "exception");
  EXPECT_EQ(failures.at("a=1;b=2"), "");
  options.resume = true;
  options.retry_failed = true;
  const auto retried = runSweep(spec, options, [](const Cell& c) { return testing::syntheticResult(c); });
  EXPECT_EQ(retried.retried, 2);
  EXPECT_EQ(retried.ran, 2);
  const auto rows = contents(folder);
  EXPECT_EQ(rows.at("a=1;b=1").substr(0, 7), "optimal");
  EXPECT_EQ(rows.at("a=2;b=2").substr(0, 7), "optimal");
  EXPECT_EQ(rows.at("a=3;b=1").substr(0, 12), "solver_error");  // a cell that threw would throw again
}

TEST(SweepRunner, ControlCharactersInASweptStringKeepTheStoredJsonValid) {
  const auto folder = testing::scratchFolder("control");
  const SweepSpec spec = parseSweepSpec("sweep:\n  parameters:\n    name: [\"tab\\there\", \"bell\\a\\\"q\"]\n",
                                        "/tmp/control.yaml");
  runSweep(spec, quietOptions(folder), [](const Cell&) { return std::string(R"({"status":"optimal"})"); });
  const auto records = ResultStore((folder / "results.sqlite").string()).all();
  ASSERT_EQ(records.size(), 2u);
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    ASSERT_TRUE(parameters.is_object()) << record.parameters_json;
    EXPECT_EQ(parameters["name"].get<std::string>().size(), record.index == 0 ? 8u : 7u) << record.parameters_json;
  }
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

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(SweepRunner, ShardsMergedInAnyOrderEqualTheWholeSweepAndStayByteIdentical) {
  const auto folder = testing::scratchFolder("shards");
  const SweepSpec spec = testing::syntheticSpec(5, 5);
  auto run = [](const Cell& c) { return testing::syntheticResult(c); };
  long long total = 0;
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    SweepOptions options = quietOptions(folder / ("shard" + std::to_string(i)));
    options.shard = {i, 3};
    total += runSweep(spec, options, run).ran;
    shards.push_back((folder / ("shard" + std::to_string(i))).string());
  }
  EXPECT_EQ(total, 25);
  std::vector<std::string> before;
  for (const auto& shard : shards) before.push_back(fileBytes(std::filesystem::path(shard) / "results.sqlite"));
  runSweep(spec, quietOptions(folder / "whole"), run);
  EXPECT_EQ(mergeShards({shards[2], shards[0], shards[1]}, (folder / "m1").string(), false).cells, 25);
  EXPECT_EQ(mergeShards({shards[1], shards[2], shards[0]}, (folder / "m2").string(), false).cells, 25);
  EXPECT_EQ(contents(folder / "m1"), contents(folder / "whole"));
  EXPECT_EQ(contents(folder / "m2"), contents(folder / "whole"));
  EXPECT_TRUE(std::filesystem::exists(folder / "m1" / "results.csv"));
  for (std::size_t k = 0; k < shards.size(); ++k) {
    EXPECT_EQ(fileBytes(std::filesystem::path(shards[k]) / "results.sqlite"), before[k]) << shards[k];
  }
  // A missing shard is refused unless asked for, and named then.
  EXPECT_THROW(mergeShards({shards[0], shards[2]}, (folder / "m3").string(), false), InputError);
  EXPECT_FALSE(std::filesystem::exists(folder / "m3" / "results.sqlite"));
  const auto partial = mergeShards({shards[0], shards[2]}, (folder / "m3").string(), true);
  EXPECT_EQ(partial.missing, std::vector<std::string>{"2/3"});
  // A shard of another sweep is refused, and the earlier merge stays whole.
  SweepOptions other = quietOptions(folder / "other");
  other.shard = {2, 3};
  runSweep(testing::syntheticSpec(5, 4), other, run);
  EXPECT_THROW(mergeShards({shards[0], (folder / "other").string(), shards[2]}, (folder / "m1").string(), false),
               InputError);
  EXPECT_EQ(contents(folder / "m1"), contents(folder / "whole"));
}

TEST(SweepRunner, ExportSelectsByParameterWithBoundValues) {
  const auto folder = testing::scratchFolder("export");
  runSweep(testing::syntheticSpec(4, 3), quietOptions(folder), [](const Cell& c) { return testing::syntheticResult(c); });
  const ResultStore store((folder / "results.sqlite").string(), StoreMode::kReadOnly);
  const auto b2 = store.select({{"b", "2"}});
  ASSERT_EQ(b2.size(), 4u);
  for (const auto& record : b2) EXPECT_NE(record.label.find("b=2"), std::string::npos);
  EXPECT_EQ(store.select({{"b", "2"}, {"a", "3"}}).size(), 1u);
  EXPECT_TRUE(store.select({{"b", "2' OR '1'='1"}}).empty());
  EXPECT_TRUE(store.select({{"b\") OR 1=1 --", "2"}}).empty());
  // JSON round trip: every stored result comes back whole, in cell order.
  const auto rows = nlohmann::json::parse(recordsJson(store.all()));
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k]["cell_index"], static_cast<int>(k));
    EXPECT_EQ(rows[k]["result"]["objective_value"].get<double>(),
              1000.0 * rows[k]["parameters"]["a"].get<double>() + rows[k]["parameters"]["b"].get<double>());
  }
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
