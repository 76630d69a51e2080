// The catch study of variants (catch_study_variants.hpp): the paired tests
// on hand-made records, the study file's bad inputs, and a run whose cells
// were lost and then resumed against the uninterrupted run.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../cli/program_run.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/catch_study.hpp"
#include "catchopt/experiments/catch_study_variants.hpp"

namespace catchopt::experiments {
namespace {

namespace fs = std::filesystem;

const std::string kLoop = CATCHOPT_SOURCE_DIR "/experiments/closed_loop_moving.yaml";

std::string studyText(int throws, const std::string& extra = "") {
  return "catch_study:\n  closed_loop: " + kLoop + "\n  throws: " + std::to_string(throws) +
         "\n  seed: 3\n  compare: [energy, time]\n  variants:\n    - {name: time, set: {objective: time}}\n"
         "    - {name: energy, set: {objective: energy}}\n" + extra;
}

CatchRunRecord made(const std::string& variant, int index, bool caught, const std::string& first_failure,
                    double position = 0.01) {
  CatchRunRecord r;
  r.variant = variant;
  r.index = index;
  r.status = caught ? "caught" : "missed";
  r.stage = "catchable";
  r.ran = true;
  r.caught = caught;
  r.position_error_m = position;
  r.first_failure_cause = first_failure;
  if (!caught) r.miss_cause = "infeasible";
  return r;
}

TEST(CatchStudyVariants, PairsOnlyThrowsBothVariantsRan) {
  const CatchComparisonSpec spec = parseCatchComparisonSpec(studyText(6), "hand.yaml");
  std::vector<CatchRunRecord> records = {
      made("energy", 0, true, ""),       made("time", 0, true, "time"),      // both caught; energy alone feasible
      made("energy", 1, true, ""),       made("time", 1, false, "torque"),   // energy alone caught
      made("energy", 2, true, "time"),   made("time", 2, false, "speed"),    // energy alone caught
      made("energy", 3, false, "time"),  made("time", 3, true, ""),          // time alone caught and feasible
      made("energy", 5, true, "", 0.05), made("time", 5, true, "")};         // time's record lost (below)
  CatchRunRecord uncatchable = made("energy", 4, false, "");
  uncatchable.ran = false, uncatchable.status = "not_catchable", uncatchable.stage = "no_catch_point";
  records.push_back(uncatchable);
  uncatchable.variant = "time";
  records.push_back(uncatchable);
  records[9].status = "solver_error";  // time on throw 5: its worker died
  const CatchComparison c = compareCatchVariants(spec, records);
  EXPECT_EQ(c.pairs, 4);
  EXPECT_EQ(c.catches.only_first, 2);
  EXPECT_EQ(c.catches.only_second, 1);
  EXPECT_DOUBLE_EQ(c.catches.p_exact, mcNemarTest(2, 1).p_exact);
  EXPECT_EQ(c.feasibility.only_first, 2);   // throws 0 and 1
  EXPECT_EQ(c.feasibility.only_second, 1);  // throw 3
  EXPECT_EQ(c.throws, 6);
  EXPECT_EQ(c.stages.at("catchable"), 5);
  EXPECT_EQ(c.stages.at("no_catch_point"), 1);
  ASSERT_EQ(c.variants.size(), 2u);
  const CatchVariantSummary& time = c.variants[0];
  const CatchVariantSummary& energy = c.variants[1];
  EXPECT_EQ(energy.catchable, 5);
  EXPECT_EQ(energy.caught, 4);
  EXPECT_EQ(time.catchable, 4);
  EXPECT_EQ(time.errors, 1);
  EXPECT_NEAR(energy.rate.lower, wilsonInterval(4, 5).lower, 1e-15);
  EXPECT_EQ(energy.runs_with_loss, 2);
  EXPECT_EQ(time.runs_with_loss, 3);
  EXPECT_EQ(time.first_failure_causes.at("speed"), 1);
  EXPECT_EQ(time.miss_causes.at("infeasible"), 2);
  // Nearest rank over 0.01 x 4 and 0.05: median 0.01, p90 the fifth value.
  EXPECT_DOUBLE_EQ(energy.position_median, 0.01);
  EXPECT_DOUBLE_EQ(energy.position_p90, 0.05);
}

// The p99.9 step time over every step of a variant's runs, from each run's
// kept largest steps, equals the nearest rank over all the steps themselves.
TEST(CatchStudyVariants, StepTimeTailEqualsTheRankOverAllSteps) {
  const CatchComparisonSpec spec = parseCatchComparisonSpec(studyText(3), "hand.yaml");
  const CatchSimulationConfig config = parseCatchSimulationConfig(
      "path: {q_init: [0, 0, 0, 0, 0.5, 0]}\nproblem: {N: 10}\nball: {position: [2, 0, 0], velocity: [-3, 0, 3]}\nloop: {}\n",
      "loop.yaml");
  std::vector<double> all;
  std::vector<CatchRunRecord> records;
  for (int run = 0; run < 3; ++run) {
    // 1000 steps per run, run 1's slowest: the 3 largest of 3000 are its.
    std::vector<double> steps;
    for (int k = 0; k < 1000; ++k) steps.push_back(0.1 + 1e-4 * ((k * 7919 + run * 104729) % 1000) + (run == 1) * 0.5);
    all.insert(all.end(), steps.begin(), steps.end());
    CatchStudyRecord record;
    record.index = run;
    record.ran = true;
    record.catchability.catchable = true;
    record.steps = 1000;
    CatchRunRecord r = catchRunRecord("energy", config, record, steps);
    ASSERT_EQ(r.largest_step_cpu_ms.size(), kLargestStepsKept);
    EXPECT_TRUE(std::is_sorted(r.largest_step_cpu_ms.rbegin(), r.largest_step_cpu_ms.rend()));
    records.push_back(CatchRunRecord::fromJson(r.toJson()));  // through the stored form
  }
  std::sort(all.begin(), all.end());
  const double expected = all[static_cast<std::size_t>(std::ceil(0.999 * 3000)) - 1];
  const CatchComparison c = compareCatchVariants(spec, records);
  EXPECT_DOUBLE_EQ(c.variants[1].p999_step_cpu_ms, expected);
  // A record stored without its largest steps leaves the tail unknown.
  records[0].largest_steps_stored = false;
  EXPECT_TRUE(std::isnan(compareCatchVariants(spec, records).variants[1].p999_step_cpu_ms));
}

// A miss is put down to one cause, in the order of catch_study.hpp: no plan
// with an estimate out of IK's reach is "inverse_kinematics", no plan
// otherwise "estimate_too_late", then most solves failed, arrival speed,
// termination, tracking.
TEST(CatchStudyVariants, MissCausesFollowTheirOrder) {
  ClosedLoopSummary s;
  s.estimates_without_ik = 2;
  EXPECT_EQ(catchMissCause(s, 0.02), "inverse_kinematics");
  s.estimates_without_ik = 0;
  EXPECT_EQ(catchMissCause(s, 0.02), "estimate_too_late");
  s.solves = 10;
  s.failed_solves = 6;
  s.estimates_without_ik = 3;  // a plan was made: IK lost later is not the cause
  EXPECT_EQ(catchMissCause(s, 0.02), "infeasible");
  s.failed_solves = 5;
  s.catch_position_error_m = 0.015;
  EXPECT_EQ(catchMissCause(s, 0.02), "arrival_speed");
  s.catch_position_error_m = 0.03;
  s.terminated = true;
  EXPECT_EQ(catchMissCause(s, 0.02), "termination");
  s.terminated = false;
  EXPECT_EQ(catchMissCause(s, 0.02), "tracking");
}

TEST(CatchStudyVariants, BadStudyFilesAreOneLineErrors) {
  const auto refused = [](const std::string& text, const std::string& part) {
    try {
      const CatchComparisonSpec spec = parseCatchComparisonSpec(text, "bad.yaml");
      for (const CatchStudyVariant& v : spec.variants) variantConfig(spec, v);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(part), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  };
  refused(studyText(5, "  thrown: 3\n"), "thrown");
  refused(studyText(0), "throws");
  refused(studyText(5, "    - {name: time, set: {objective: energy}}\n"), "repeats");
  refused(studyText(5, "    - {name: other, set: {gamm: 3}}\n"), "other");
  refused(studyText(5, "    - {name: 'a b'}\n"), "name");
  std::string text = studyText(5);
  text.replace(text.find("[energy, time]"), 14, "[energy, slow]");
  refused(text, "slow");
}

// Runs the study text into folder (jobs 1); optionally resuming.
CatchComparisonRun runInto(const std::string& text, const fs::path& folder, bool resume) {
  const fs::path file = folder.parent_path() / "study.yaml";
  std::ofstream(file) << text;
  CatchComparisonOptions options;
  options.out_dir = folder.string();
  options.jobs = 1;
  options.resume = resume;
  options.progress = ProgressMode::kNone;
  return runCatchComparison(loadCatchComparisonSpec(file.string()), options);
}

// A record without the figures that are measurements of this machine.
nlohmann::json deterministic(const CatchRunRecord& r) {
  nlohmann::json j = r.toJson();
  j.erase("max_step_cpu_ms");
  j.erase("steps_over_sample_time");
  j.erase("largest_step_cpu_ms");
  return j;
}

TEST(CatchStudyVariants, AResumedRunEqualsTheUninterruptedOne) {
  const fs::path root = fs::temp_directory_path() / ("catchopt_catch_variants_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string text = studyText(2);
  const CatchComparisonRun whole = runInto(text, root / "whole", false);
  ASSERT_EQ(whole.records.size(), 4u);
  EXPECT_EQ(whole.sweep.failed, 0);  // caught, missed, not catchable: each a result
  EXPECT_THROW(runInto(text, root / "whole", false), InputError);  // stored results need --resume

  // The same run with two of its cells lost, as a kill would lose them.
  fs::create_directories(root / "cut");
  fs::copy_file(root / "whole" / "results.sqlite", root / "cut" / "results.sqlite");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((root / "cut" / "results.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DELETE FROM cells WHERE cell_index IN (1, 2)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const CatchComparisonRun resumed = runInto(text, root / "cut", true);
  EXPECT_EQ(resumed.sweep.ran, 2);
  EXPECT_EQ(resumed.sweep.skipped, 2);
  ASSERT_EQ(resumed.records.size(), whole.records.size());
  for (std::size_t k = 0; k < whole.records.size(); ++k)
    EXPECT_EQ(deterministic(resumed.records[k]), deterministic(whole.records[k])) << k;
  EXPECT_EQ(resumed.comparison.catches.only_first, whole.comparison.catches.only_first);
  EXPECT_EQ(resumed.comparison.variants[1].caught, whole.comparison.variants[1].caught);

  // Another study file's bytes make other keys: nothing is reused.
  const CatchComparisonRun changed = runInto(text + "# another file\n", root / "cut", true);
  EXPECT_EQ(changed.sweep.skipped, 0);
  if (!HasFailure()) fs::remove_all(root);
}

TEST(CatchStudyVariants, AnEditedUrdfUnderTheSameNameIsNotReused) {
  // The robot folder copied, so that its URDF can be edited in place: the
  // same study and loop files, the robot by the same name.
  const fs::path root = fs::temp_directory_path() / ("catchopt_catch_urdf_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "robots");
  fs::copy(CATCHOPT_SOURCE_DIR "/robots/irb120", root / "robots" / "irb120", fs::copy_options::recursive);
  const char* previous = std::getenv("CATCHOPT_ROBOTS");
  const std::string saved = previous ? previous : "";
  ::setenv("CATCHOPT_ROBOTS", (root / "robots").c_str(), 1);
  const std::string text = studyText(1);
  const CatchComparisonRun first = runInto(text, root / "out", false);
  const CatchComparisonRun same = runInto(text, root / "out", true);
  std::ofstream(root / "robots" / "irb120" / "irb120.urdf", std::ios::app) << "\n<!-- edited -->\n";
  const CatchComparisonRun edited = runInto(text, root / "out", true);
  if (previous) {
    ::setenv("CATCHOPT_ROBOTS", saved.c_str(), 1);
  } else {
    ::unsetenv("CATCHOPT_ROBOTS");
  }
  EXPECT_EQ(first.sweep.ran, 2);
  EXPECT_EQ(same.sweep.skipped, 2);  // nothing changed: every cell reused
  EXPECT_EQ(edited.sweep.skipped, 0);
  EXPECT_EQ(edited.sweep.ran, 2);
  if (!HasFailure()) fs::remove_all(root);
}

TEST(CatchStudyVariants, TheCommandRefusesMixedAndBadInputWithExitTwo) {
  const ProgramRun mixed = runCatchopt(
      "catch-study --study " CATCHOPT_SOURCE_DIR "/experiments/catch_success_quick.yaml --out /tmp/x --throws 3", true);
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.out.find("--study takes"), std::string::npos) << mixed.out;
  const ProgramRun missing = runCatchopt("catch-study --study /nonexistent/study.yaml --out /tmp/x", true);
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(std::count(missing.out.begin(), missing.out.end(), '\n'), 1) << missing.out;
  const ProgramRun neither = runCatchopt("catch-study --out /tmp/x", true);
  EXPECT_EQ(neither.status, 2);
}

}  // namespace
}  // namespace catchopt::experiments
