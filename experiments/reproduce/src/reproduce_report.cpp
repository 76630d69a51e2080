#include "reproduce_report.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/run_info.hpp"

namespace catchopt::reproduce {

namespace {
#ifdef CATCHOPT_SANITIZED
constexpr const char* kSanitizerNote = " with AddressSanitizer and UBSan (solve times several times those of a plain build)";
#else
constexpr const char* kSanitizerNote = "";
#endif

std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  double one = 0.0, five = 0.0, fifteen = 0.0;
  if (!(file >> one >> five >> fifteen)) return "";
  return fixed(one, 2) + ", " + fixed(five, 2) + ", " + fixed(fifteen, 2);
}

// A table cell: no line breaks, no column separators.
std::string cell(std::string text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string markdownLink(const Link& link) { return "[" + link.label + "](" + link.path + ")"; }

// The run named by --beside: its findings by id, and the link to its report.
struct BesideRun {
  std::map<std::string, nlohmann::json> findings;
  std::string report_link;  ///< relative to this REPORT.md
  std::string problem;      ///< "the report's problem" or "the defaults"
  bool present() const { return !report_link.empty(); }
};

BesideRun readBeside(const Context& context) {
  BesideRun beside;
  if (context.options->beside_dir.empty()) return beside;
  const fs::path folder = fs::absolute(context.options->beside_dir);
  nlohmann::json run;
  try {
    run = nlohmann::json::parse(readTextFile((folder / "findings.json").string()));
    for (const auto& finding : run.at("findings")) beside.findings[finding.at("id").get<std::string>()] = finding;
  } catch (const std::exception& error) {
    throw InputError("--beside " + context.options->beside_dir + ": no readable findings.json (" + error.what() + ")");
  }
  beside.report_link = fs::relative(folder / "REPORT.md", context.out_dir).generic_string();
  beside.problem = run.value("report_problem", false) ? "the report's problem" : "the defaults";
  return beside;
}

std::string problemName(const ReproduceOptions& options) {
  return options.report_problem
             ? "the report's problem: torque limits at interval midpoints only, no joint speed limits, no viscous "
               "friction in the optimizer, no rotor inertia (`--report-problem`: velocity_limits false, "
               "discretization midpoint, friction coulomb, armature none)"
             : "the physically faithful defaults: the URDF's joint speed limits and the torque limits on the whole "
               "motion (safe discretization), the URDF's viscous friction in the optimizer, the robot's rotor "
               "inertia (docs/formulation.md, docs/model.md)";
}

void writeBesideLine(std::ostream& out, const Finding& f, const BesideRun& beside) {
  if (!beside.present()) return;
  const auto found = beside.findings.find(f.id);
  if (found == beside.findings.end()) return;
  const nlohmann::json& other = found->second;
  out << "- **On " << beside.problem << "** ([section](" << beside.report_link << "#" << f.id
      << ")): " << other.value("ours", std::string()) << " Verdict: " << other.value("verdict", std::string()) << ".\n";
}

void writeSection(std::ostream& out, const Finding& f, int number, const BesideRun& beside) {
  out << "<a id=\"" << f.id << "\"></a>\n\n## " << number << ". " << f.title << "\n\n";
  if (f.verdict == Verdict::kFailed) {
    out << "**Verdict: failed: " << f.failure << "**\n\n";
    if (!f.report_claim.empty()) out << "- **Report:** " << f.report_claim << "\n\n";
    return;
  }
  out << "- **Report:** " << f.report_claim << "\n";
  out << "- **Ours:** " << f.ours << "\n";
  out << "- **Verdict: " << toString(f.verdict) << "** (rule: " << f.rule << ")\n";
  writeBesideLine(out, f, beside);
  if (!f.quick_note.empty()) out << "- **Quick run:** " << f.quick_note << "\n";
  out << "\n### Differences and why\n\n" << f.explanation << "\n\n";
  for (const std::string& block : f.details) out << block << "\n";
  out << "Files:";
  for (const Link& link : f.outputs) out << " " << markdownLink(link) << ";";
  out << "\n\nExperiment files:";
  for (const Link& link : f.experiments) out << " " << markdownLink(link) << ";";
  out << "\n\n(" << fixed(f.wall_s, 1) << " s of wall time"
      << (f.shared_runs ? " for the runs this finding shares with the other closed-loop findings" : "") << ")\n\n";
}
}  // namespace

ReportHeader startReportHeader(const ReproduceOptions& options) {
  ReportHeader header;
  header.command = std::string("catchopt reproduce") + (options.quick ? " --quick" : "") +
                   (options.report_problem ? " --report-problem" : "") + " --out " + options.out_dir +
                   (options.beside_dir.empty() ? "" : " --beside " + options.beside_dir) +
                   (options.jobs > 0 ? " --jobs " + std::to_string(options.jobs) : "");
  for (const std::string& id : options.only) header.command += " --only " + id;
  header.started = experiments::utcTimestamp();
  header.load_start = loadAverage();
  // Taken before the findings replace their folders: a committed report in
  // the tree would otherwise mark every run "-dirty".
  const experiments::RunInfo& info = experiments::currentRunInfo();
  header.revision = info.git_revision;
  header.host = info.host;
  return header;
}

// findings.json: what --beside reads back from this run.
void writeFindingsJson(const Context& context, const ReproduceSummary& summary) {
  nlohmann::json run;
  run["report_problem"] = context.options->report_problem;
  run["quick"] = context.quick();
  run["findings"] = nlohmann::json::array();
  for (const Finding& f : summary.findings) {
    run["findings"].push_back({{"id", f.id},
                               {"title", f.title},
                               {"ours", f.verdict == Verdict::kFailed ? "failed: " + f.failure : f.ours},
                               {"verdict", std::string(toString(f.verdict))}});
  }
  writeText(context.out_dir / "findings.json", run.dump(2) + "\n");
}

std::string writeReport(const Context& context, const ReportHeader& header, const ReproduceSummary& summary) {
  std::ostringstream out;
  out << "# The report's findings re-created on catchopt's model\n\n"
      << "The report: X. Fu, \"Saving Energy Catching A Ball: An Application of Shrinking Horizon Optimal Control to "
         "A Robot Arm\", 2018. Our model is the public IRB 120 of robots/irb120/irb120.urdf with the torque-limit "
         "sets of docs/model.md; the report's own torque limits, path and solver settings are not public, so its "
         "absolute figures are not expected to match. Each verdict below follows from the numbers by the rule stated "
         "beside it.\n\n"
      << "Problem solved: " << problemName(*context.options) << ".\n\n";
  out << "## How this was made\n\n"
      << "- Command: `" << header.command << "`\n"
      << "- Mode: " << (context.quick() ? "quick (fewer cells and runs; each section says what it left out)" : "full")
      << "\n"
      << "- Started: " << header.started << "; written: " << experiments::utcTimestamp() << "; wall time "
      << fixed(summary.wall_s, 1) << " s\n"
      << "- Machine: " << header.host << "; load average (1, 5, 15 min) " << (header.load_start.empty() ? "unknown" : header.load_start)
      << " at the start, " << (loadAverage().empty() ? "unknown" : loadAverage()) << " at the end\n"
      << "- Build: " << CATCHOPT_BUILD_TYPE << kSanitizerNote << "; source revision " << header.revision << "\n"
      << "- Plots: " << (context.gnuplot ? "drawn with gnuplot" : "not drawn (gnuplot not found): the links point to the data and the .gp scripts are beside it")
      << "\n"
      << "- Timing: the sweeps' solve times are wall clock on this machine, shared with other work, and grow with "
         "the load average above; the closed loop's are CPU time of the process (wall time beside them). Only the "
         "relation to the 4 ms budget is read from them.\n\n";
  const BesideRun beside = readBeside(context);
  out << "## Summary\n\n| # | finding | report | ours | verdict |"
      << (beside.present() ? " on " + beside.problem + " |" : "") << " link |\n|---|---|---|---|---|"
      << (beside.present() ? "---|" : "") << "---|\n";
  int number = 0;
  for (const Finding& f : summary.findings) {
    ++number;
    const std::string link = f.outputs.empty() ? "[section](#" + f.id + ")" : markdownLink(f.outputs.front());
    out << "| " << number << " | [" << cell(f.title) << "](#" << f.id << ") | " << cell(f.report_claim) << " | "
        << cell(f.verdict == Verdict::kFailed ? "failed: " + f.failure : f.ours) << " | " << toString(f.verdict) << " | ";
    if (beside.present()) {
      const auto other = beside.findings.find(f.id);
      out << (other == beside.findings.end() ? std::string("not run")
                                             : "[" + other->second.value("verdict", std::string()) + "](" +
                                                   beside.report_link + "#" + f.id + ")")
          << " | ";
    }
    out << link << " |\n";
  }
  out << "\n";
  number = 0;
  for (const Finding& f : summary.findings) writeSection(out, f, ++number, beside);
  const fs::path path = context.out_dir / "REPORT.md";
  writeText(path, out.str());
  writeFindingsJson(context, summary);
  return path.string();
}

}  // namespace catchopt::reproduce
