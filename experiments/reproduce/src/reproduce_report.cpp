#include "reproduce_report.hpp"

#include <fstream>
#include <sstream>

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

void writeSection(std::ostream& out, const Finding& f, int number) {
  out << "<a id=\"" << f.id << "\"></a>\n\n## " << number << ". " << f.title << "\n\n";
  if (f.verdict == Verdict::kFailed) {
    out << "**Verdict: failed: " << f.failure << "**\n\n";
    if (!f.report_claim.empty()) out << "- **Report:** " << f.report_claim << "\n\n";
    return;
  }
  out << "- **Report:** " << f.report_claim << "\n";
  out << "- **Ours:** " << f.ours << "\n";
  out << "- **Verdict: " << toString(f.verdict) << "** (rule: " << f.rule << ")\n";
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
  header.command = std::string("catchopt reproduce") + (options.quick ? " --quick" : "") + " --out " + options.out_dir +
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

std::string writeReport(const Context& context, const ReportHeader& header, const ReproduceSummary& summary) {
  std::ostringstream out;
  out << "# The report's findings re-created on catchopt's model\n\n"
      << "The report: X. Fu, \"Saving Energy Catching A Ball: An Application of Shrinking Horizon Optimal Control to "
         "A Robot Arm\", 2018. Our model is the public IRB 120 of robots/irb120/irb120.urdf with the torque-limit "
         "sets of docs/model.md; the report's own torque limits, path and solver settings are not public, so its "
         "absolute figures are not expected to match. Each verdict below follows from the numbers by the rule stated "
         "beside it.\n\n";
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
  out << "## Summary\n\n| # | finding | report | ours | verdict | link |\n|---|---|---|---|---|---|\n";
  int number = 0;
  for (const Finding& f : summary.findings) {
    ++number;
    const std::string link = f.outputs.empty() ? "[section](#" + f.id + ")" : markdownLink(f.outputs.front());
    out << "| " << number << " | [" << cell(f.title) << "](#" << f.id << ") | " << cell(f.report_claim) << " | "
        << cell(f.verdict == Verdict::kFailed ? "failed: " + f.failure : f.ours) << " | " << toString(f.verdict) << " | "
        << link << " |\n";
  }
  out << "\n";
  number = 0;
  for (const Finding& f : summary.findings) writeSection(out, f, ++number);
  const fs::path path = context.out_dir / "REPORT.md";
  writeText(path, out.str());
  return path.string();
}

}  // namespace catchopt::reproduce
