// `catchopt reproduce --quick` end to end through the built program: every
// section present, every link resolving, and figures of the report checked
// against solves made here, independently of the run. Plus bad input and a
// failing finding through the library.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/reproduce/reproduce.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kProgram = CATCHOPT_BINARY_DIR "/cli/catchopt";

struct CommandRun {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

CommandRun run(const std::string& arguments, const fs::path& folder) {
  const std::string out = (folder / "stdout.txt").string(), err = (folder / "stderr.txt").string();
  const std::string command = kProgram + " " + arguments + " >" + out + " 2>" + err;
  CommandRun result;
  const int raw = std::system(command.c_str());
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = slurp(out);
  result.err = slurp(err);
  return result;
}

fs::path scratch(const std::string& name) {
  const auto folder = fs::temp_directory_path() / ("catchopt_reproduce_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The report's findings the issue asks for, by anchor and heading (written
// out here, not taken from the library, so a dropped finding fails).
const std::vector<std::pair<std::string, std::string>> kSections = {
    {"time_vs_energy", "Time-optimal against energy-optimal motion"},
    {"feasibility_vs_n", "Feasibility against N for the report's ball"},
    {"b_init_feasibility", "b_init and feasibility"},
    {"time_constraint_activity", "time constraint's activity"},
    {"tracking_error", "Tracking error against N and Ts"},
    {"b_init_tracking", "against b_init (2.5 against 3)"},
    {"moving_catch_point", "A changing catch point tracked"},
    {"path_smoothing", "path-smoothing heuristic"},
    {"solver_comparison", "the solver comparison"},
    {"closed_loop_timing", "solve times against the 4 ms budget"},
    {"pareto", "the time-energy Pareto front"},
    {"calibration", "a calibrated reading of its numbers"},
    {"feasibility_in_operation", "feasibility lost during operation"},
    {"catch_success", "the catch across seeded random throws"},
};

/// The text of one finding's section (from its anchor to the next).
std::string section(const std::string& report, const std::string& id) {
  const std::string anchor = "<a id=\"" + id + "\"></a>";
  const auto begin = report.find(anchor);
  if (begin == std::string::npos) return "";
  const auto end = report.find("<a id=\"", begin + anchor.size());
  return report.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// Plain string scanning rather than std::regex, whose GCC 12 headers trip
// -Wmaybe-uninitialized in the sanitizer build.

/// Every Markdown link target "](target)" in text, in order.
std::vector<std::string> linkTargets(const std::string& text) {
  std::vector<std::string> targets;
  for (auto at = text.find("]("); at != std::string::npos; at = text.find("](", at + 2)) {
    const auto end = text.find(')', at + 2);
    if (end == std::string::npos) break;
    targets.push_back(text.substr(at + 2, end - at - 2));
  }
  return targets;
}

/// The numbers in the table cells after `prefix` on its line ("| a | b |" -> a, b).
std::vector<double> rowNumbers(const std::string& text, const std::string& prefix) {
  std::vector<double> values;
  const auto begin = text.find(prefix);
  if (begin == std::string::npos) return values;
  std::istringstream cells(text.substr(begin + prefix.size(), text.find('\n', begin) - begin - prefix.size()));
  for (std::string cell; std::getline(cells, cell, '|');) {
    try {
      values.push_back(std::stod(cell));
    } catch (const std::exception&) {
      break;
    }
  }
  return values;
}

/// T and E of the reference scenario solved here, with the given limits and objective.
std::pair<double, double> referenceSolve(const std::string& limits, const std::string& objective) {
  const std::string path = CATCHOPT_SOURCE_DIR "/experiments/reference.yaml";
  const std::string text = slurp(path);
  const std::string edited = catchopt::experiments::overrideScenarioText(
      text, {{"torque_limits", catchopt::experiments::ParameterValue(limits)},
             {"objective", catchopt::experiments::ParameterValue(objective)}});
  const auto scenario = catchopt::experiments::parseScenario(edited, path, CATCHOPT_SOURCE_DIR "/experiments");
  catchopt::experiments::ScenarioRunOptions options;
  options.with_oracle = false;
  const auto solve = catchopt::experiments::solveScenario(scenario, options);
  EXPECT_EQ(solve.summary["status"], "optimal");
  return {solve.summary["duration_s"].get<double>(), solve.summary["energy"].get<double>()};
}

TEST(ReproduceCommand, QuickRunWritesEverySectionWithResolvingLinksAndRightFigures) {
  const auto folder = scratch("quick");
  const fs::path out = folder / "report";
  const CommandRun result = run("reproduce --quick --out " + out.string() + " --progress lines", folder);
  ASSERT_EQ(result.status, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("REPORT.md"), std::string::npos) << result.out;
  const std::string report = slurp(out / "REPORT.md");
  ASSERT_FALSE(report.empty());

  for (const char* heading : {"## How this was made", "## Summary", "- Mode: quick", "- Machine: ", "- Build: "}) {
    EXPECT_NE(report.find(heading), std::string::npos) << heading;
  }
  for (const auto& [id, title] : kSections) {
    const std::string text = section(report, id);
    ASSERT_FALSE(text.empty()) << "no section " << id;
    EXPECT_NE(text.find(title), std::string::npos) << id;
    for (const char* part : {"**Report:**", "**Ours:**", "### Differences and why", "Experiment files:"}) {
      EXPECT_NE(text.find(part), std::string::npos) << id << " lacks " << part;
    }
    // A verdict from the rule, never a failure, and an experiment file linked.
    const std::string marker = "**Verdict: ";
    const auto verdict = text.find(marker);
    ASSERT_NE(verdict, std::string::npos) << id;
    const auto word_begin = verdict + marker.size();
    const std::string word = text.substr(word_begin, text.find("**", word_begin) - word_begin);
    EXPECT_TRUE(word == "agree" || word == "partly" || word == "differ") << id << ": " << word;
    EXPECT_EQ(text.compare(word_begin + word.size(), 10, "** (rule: "), 0) << id;
    const auto targets = linkTargets(text);
    EXPECT_TRUE(std::any_of(targets.begin(), targets.end(), [](const std::string& t) {
      return t.find("experiments/") != std::string::npos && t.size() > 5 && t.substr(t.size() - 5) == ".yaml";
    })) << id;
    EXPECT_NE(report.find("](#" + id + ")"), std::string::npos) << id << " missing from the summary table";
  }

  // Every relative link resolves to a file beside REPORT.md or in the tree.
  int links = 0;
  for (const std::string& target : linkTargets(report)) {
    if (target.empty() || target[0] == '#') continue;
    EXPECT_TRUE(fs::is_regular_file(out / target)) << target;
    ++links;
  }
  EXPECT_GE(links, 30);

  // Time- against energy-optimal: the table's figures against solves made here.
  const std::string energy = section(report, "time_vs_energy");
  for (const char* limits : {"peak", "holding"}) {
    const std::vector<double> row = rowNumbers(energy, std::string("| ours, ") + limits + " limits |");
    ASSERT_GE(row.size(), 4u) << limits;
    const auto [time_t, time_e] = referenceSolve(limits, "time");
    const auto [energy_t, energy_e] = referenceSolve(limits, "energy");
    EXPECT_NEAR(row[0], time_t, 6e-5) << limits;
    EXPECT_NEAR(row[1], time_e, 6e-5) << limits;
    EXPECT_NEAR(row[2], energy_t, 6e-5) << limits;
    EXPECT_NEAR(row[3], energy_e, 6e-5) << limits;
    // The physics the verdict rests on: the time optimum is faster and dearer.
    EXPECT_LT(time_t, energy_t);
    EXPECT_GT(time_e, energy_e);
  }

  // First-step error: the arm starts at rest, so a first solve from
  // b_init = 2.5 commands joint 5 a speed sqrt(2.5) |q5'(0)| it does not have
  // (about 1.2 rad/s here). Measured at the first sample its command acts on:
  // at the sample before, under the actuation delay, the drives still hold
  // q_init and the error is zero whatever b_init is.
  const std::vector<double> first_step = rowNumbers(section(report, "b_init_tracking"), "| 2.5 |");
  ASSERT_GE(first_step.size(), 1u);
  EXPECT_GT(first_step[0], 0.5);

  // The b_init interval against the oracle run here on the report's ball.
  const std::string b_init = section(report, "b_init_feasibility");
  const auto at = b_init.find("peak [");
  ASSERT_NE(at, std::string::npos);
  std::istringstream interval(b_init.substr(at + 6));
  double lower = -1.0, upper_shown = -1.0;
  char comma = 0;
  interval >> lower >> comma >> upper_shown;
  ASSERT_EQ(comma, ',');
  auto ball = catchopt::experiments::loadScenario(CATCHOPT_SOURCE_DIR "/experiments/report_ball.yaml");
  ball.solver = "reachability";
  ball.settings.objective = catchopt::PathObjective::kTime;
  const auto oracle = catchopt::experiments::solveScenario(ball).summary;
  EXPECT_NEAR(lower, oracle["oracle_b_init_lower"].get<double>(), 1e-3);
  const double upper = oracle["oracle_b_init_upper"].get<double>();
  EXPECT_NEAR(upper_shown, upper, 1e-3 * upper);

  // The plots are drawn when gnuplot is there, else the report says so.
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  EXPECT_EQ(fs::exists(out / "time_vs_energy" / "time_vs_energy.png"), gnuplot);
  EXPECT_EQ(report.find("plot not drawn") == std::string::npos, gnuplot);
  if (!HasFailure()) fs::remove_all(folder);
}

TEST(ReproduceCommand, BadInputIsOneLineAndExitTwo) {
  const auto folder = scratch("bad");
  const CommandRun unknown = run("reproduce --bogus", folder);
  EXPECT_EQ(unknown.status, 2);
  const CommandRun only = run("reproduce --only nothing --out " + (folder / "o").string(), folder);
  EXPECT_EQ(only.status, 2);
  EXPECT_NE(only.err.find("unknown finding 'nothing'"), std::string::npos) << only.err;
  // A file where the folder should be: it cannot be created.
  std::ofstream(folder / "file") << "x";
  const CommandRun unwritable = run("reproduce --quick --out " + (folder / "file" / "report").string(), folder);
  EXPECT_EQ(unwritable.status, 2);
  EXPECT_NE(unwritable.err.find("cannot create the folder"), std::string::npos) << unwritable.err;
  EXPECT_EQ(std::count(unwritable.err.begin(), unwritable.err.end(), '\n'), 1) << unwritable.err;
  if (!HasFailure()) fs::remove_all(folder);
}

TEST(ReproduceLibrary, AFailingFindingIsRecordedAndTheOthersKept) {
  const auto folder = scratch("failing");
  // A copy of the experiments with one finding's file broken.
  fs::create_directories(folder / "src" / "experiments");
  fs::copy(CATCHOPT_SOURCE_DIR "/experiments", folder / "src" / "experiments", fs::copy_options::recursive);
  std::ofstream(folder / "src" / "experiments" / "report" / "time_vs_energy.yaml") << "sweep: {scenario: nowhere.yaml}\n";
  catchopt::reproduce::ReproduceOptions options;
  options.out_dir = (folder / "out").string();
  options.source_dir = (folder / "src").string();
  options.only = {"time_vs_energy", "path_smoothing"};
  options.jobs = 1;
  const auto summary = catchopt::reproduce::runReproduce(options);
  ASSERT_EQ(summary.findings.size(), 2u);
  EXPECT_EQ(summary.failed, 1);
  EXPECT_EQ(summary.findings[0].id, "time_vs_energy");
  EXPECT_EQ(summary.findings[0].verdict, catchopt::reproduce::Verdict::kFailed);
  EXPECT_FALSE(summary.findings[0].failure.empty());
  EXPECT_EQ(summary.findings[1].id, "path_smoothing");
  EXPECT_NE(summary.findings[1].verdict, catchopt::reproduce::Verdict::kFailed) << summary.findings[1].failure;
  const std::string report = slurp(folder / "out" / "REPORT.md");
  EXPECT_NE(report.find("**Verdict: failed: "), std::string::npos);
  EXPECT_NE(report.find("large_gravity.csv"), std::string::npos);
  if (!HasFailure()) fs::remove_all(folder);
}

TEST(ReproduceLibrary, TheReportsProblemRunsByNameAndIsWrittenBesideTheDefaults) {
  // time_vs_energy on the reference path: the report's problem (no speed
  // limits, midpoint collocation, Coulomb friction only, no armature) gives
  // the peak time optimum 0.110 s, the defaults 0.173 s
  // (results/reference/comparison.md).
  const auto folder = scratch("beside");
  catchopt::reproduce::ReproduceOptions report;
  report.out_dir = (folder / "report_problem").string();
  report.only = {"time_vs_energy"};
  report.jobs = 1;
  report.report_problem = true;
  const auto first = catchopt::reproduce::runReproduce(report);
  ASSERT_EQ(first.findings.size(), 1u);
  EXPECT_NE(first.findings[0].ours.find("peak limits 0.110 s"), std::string::npos) << first.findings[0].ours;
  const std::string findings = slurp(folder / "report_problem" / "findings.json");
  EXPECT_NE(findings.find("\"report_problem\": true"), std::string::npos) << findings;

  catchopt::reproduce::ReproduceOptions defaults = report;
  defaults.report_problem = false;
  defaults.out_dir = (folder / "defaults").string();
  defaults.beside_dir = report.out_dir;
  const auto second = catchopt::reproduce::runReproduce(defaults);
  ASSERT_EQ(second.findings.size(), 1u);
  EXPECT_NE(second.findings[0].ours.find("peak limits 0.173 s"), std::string::npos) << second.findings[0].ours;
  const std::string text = slurp(folder / "defaults" / "REPORT.md");
  EXPECT_NE(text.find("Problem solved: the physically faithful defaults"), std::string::npos);
  EXPECT_NE(text.find("**On the report's problem** ([section](../report_problem/REPORT.md#time_vs_energy))"),
            std::string::npos);
  EXPECT_NE(text.find("peak limits 0.110 s"), std::string::npos);

  catchopt::reproduce::ReproduceOptions nowhere = defaults;
  nowhere.beside_dir = (folder / "missing").string();
  std::string error;
  EXPECT_FALSE(nowhere.IsValid(&error));
  EXPECT_NE(error.find("findings.json"), std::string::npos) << error;
  if (!HasFailure()) fs::remove_all(folder);
}

}  // namespace
