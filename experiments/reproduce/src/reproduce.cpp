// The driver: options, the list of findings, running each in isolation and
// writing REPORT.md (reproduce_report.cpp).
#include "catchopt/reproduce/reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "catchopt/core/error.hpp"
#include "findings.hpp"
#include "reproduce_report.hpp"

namespace catchopt::reproduce {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool gnuplotOnPath() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Fails early, with one line, when the folder cannot hold the report.
fs::path preparedOutDir(const std::string& out_dir) {
  std::error_code error;
  const fs::path folder = fs::absolute(out_dir, error);
  if (!error) fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw InputError("--out " + out_dir + ": cannot create the folder" + (error ? " (" + error.message() + ")" : ""));
  }
  const fs::path probe = folder / ".write_test";
  {
    std::ofstream file(probe);
    file << "x";
    if (!file) throw InputError("--out " + out_dir + ": the folder is not writable");
  }
  fs::remove(probe, error);
  return folder;
}
}  // namespace

bool ReproduceOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (out_dir.empty()) return fail("an output folder is needed");
  if (jobs < 0) return fail("jobs must be >= 0 (0: one per core)");
  if (!beside_dir.empty() && !fs::is_regular_file(fs::path(beside_dir) / "findings.json")) {
    return fail("--beside " + beside_dir + ": no findings.json there (a folder written by catchopt reproduce)");
  }
  const std::vector<std::string> ids = findingIds();
  for (const std::string& id : only) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) return fail("unknown finding '" + id + "'");
  }
  return true;
}


const std::vector<FindingGroup>& findingGroups() {
  static const std::vector<FindingGroup> groups = {
      {{{"time_vs_energy", "Time-optimal against energy-optimal motion"}}, timeAgainstEnergy},
      {{{"feasibility_vs_n", "Feasibility against N for the report's ball"}}, feasibilityAgainstN},
      {{{"b_init_feasibility", "b_init and feasibility, with the exact feasible interval"}}, bInitFeasibility},
      {{{"time_constraint_activity", "The time constraint's activity over random catch points"}}, timeConstraintActivity},
      {{{"tracking_error", "Tracking error against N and Ts"},
        {"b_init_tracking", "First-step tracking error against b_init (2.5 against 3)"},
        {"moving_catch_point", "A changing catch point tracked"},
        {"closed_loop_timing", "Beyond the report: the closed loop's solve times against the 4 ms budget"}},
       closedLoopFindings},
      {{{"path_smoothing", "The path-smoothing heuristic for large w_g and for large w_d, w_a"}}, pathSmoothing},
      {{{"solver_comparison", "Beyond the report: the solver comparison"}}, solverComparison},
      {{{"path_energy", "Beyond the report: the choice of path against thermal energy"}}, pathEnergy},
      {{{"sensitivity", "Beyond the report: sensitivity of the energy-optimal catch"}}, sensitivity},
      {{{"pareto", "Beyond the report: the time-energy Pareto front"}}, paretoFront},
      {{{"calibration", "Beyond the report: a calibrated reading of its numbers"}}, calibration},
      {{{"feasibility_in_operation", "Beyond the report: feasibility lost during operation"}}, feasibilityInOperation},
      {{{"catch_success", "Beyond the report: the catch across seeded random throws"}}, catchSuccess},
  };
  return groups;
}

std::vector<std::string> findingIds() {
  std::vector<std::string> ids;
  for (const auto& group : findingGroups()) {
    for (const auto& member : group.members) ids.push_back(member.first);
  }
  return ids;
}

Finding startFinding(const std::string& id, const std::string& title, const std::string& report_claim) {
  Finding finding;
  finding.id = id;
  finding.title = title;
  finding.report_claim = report_claim;
  return finding;
}

void linkSweep(Finding& f, const Context& context, const fs::path& folder, std::initializer_list<const char*> files,
               const fs::path& spec, const std::string& scenario) {
  for (const Link& link : context.folderLinks(folder, files)) f.outputs.push_back(link);
  f.experiments = {context.experimentLink(spec), context.experimentLink(context.experiment(scenario))};
}

Finding failedFinding(const std::string& id, const std::string& reason) {
  Finding finding;
  finding.id = id;
  finding.title = id;
  for (const auto& group : findingGroups()) {
    for (const auto& member : group.members) {
      if (member.first == id) finding.title = member.second;
    }
  }
  finding.verdict = Verdict::kFailed;
  finding.failure = reason.empty() ? "unknown error" : reason;
  return finding;
}

Finding guarded(const std::string& id, const std::function<Finding()>& fn) {
  try {
    return fn();
  } catch (const std::exception& error) {
    return failedFinding(id, error.what());
  }
}

ReproduceSummary runReproduce(const ReproduceOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("reproduce: " + error);
  Context context;
  context.options = &options;
  context.out_dir = preparedOutDir(options.out_dir);
  context.source_dir = fs::absolute(options.source_dir.empty() ? std::string(CATCHOPT_SOURCE_DIR) : options.source_dir);
  if (!fs::is_directory(context.source_dir / "experiments")) {
    throw InputError("reproduce: no experiments/ folder in " + context.source_dir.string());
  }
  context.gnuplot = gnuplotOnPath();
  const ReportHeader header = startReportHeader(options);

  ReproduceSummary summary;
  const auto start = std::chrono::steady_clock::now();
  auto wanted = [&](const std::string& id) {
    return options.only.empty() || std::find(options.only.begin(), options.only.end(), id) != options.only.end();
  };
  for (const FindingGroup& group : findingGroups()) {
    bool any = false;
    for (const auto& member : group.members) any = any || wanted(member.first);
    if (!any) continue;
    context.progress("running " + group.members.front().first + (group.members.size() > 1 ? " and the findings sharing its runs" : ""));
    const auto group_start = std::chrono::steady_clock::now();
    std::vector<Finding> findings;
    try {
      findings = group.run(context);
    } catch (const std::exception& failure) {
      // A failed group loses only its own findings; what ran before is kept.
      findings.clear();
      for (const auto& member : group.members) findings.push_back(failedFinding(member.first, failure.what()));
    }
    const double group_s = secondsSince(group_start);
    for (Finding& finding : findings) {
      if (!wanted(finding.id)) continue;
      finding.wall_s = group_s;
      finding.shared_runs = group.members.size() > 1;
      context.progress(finding.id + ": " + std::string(toString(finding.verdict)) + " (" + std::to_string(static_cast<int>(group_s + 0.5)) +
                       " s)" + (finding.failure.empty() ? "" : ": " + finding.failure));
      if (finding.verdict == Verdict::kFailed) ++summary.failed;
      summary.findings.push_back(std::move(finding));
    }
    // Written after every group, so an interrupted run keeps what it has.
    summary.wall_s = secondsSince(start);
    summary.report_path = writeReport(context, header, summary);
  }
  summary.wall_s = secondsSince(start);
  summary.report_path = writeReport(context, header, summary);
  return summary;
}

}  // namespace catchopt::reproduce
