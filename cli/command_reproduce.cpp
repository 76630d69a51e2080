// catchopt reproduce [--quick] [--out DIR (default: a new reproduce-TIME folder)] [--jobs K] [--only ID ...] [--progress lines|none]
// Re-creates every finding of the report the toolkit can and writes
// DIR/REPORT.md (catchopt/reproduce/reproduce.hpp). Exits 1 if a finding
// failed (the others are still in the report), 2 for bad input.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/experiments/run_info.hpp"
#include "catchopt/reproduce/reproduce.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct ReproduceArguments {
  reproduce::ReproduceOptions options;
  std::string progress = "lines";
  bool out_given = false;
};

// Without --out the run goes to a new folder named by the time, so the
// committed report (results/report) is only replaced when asked for by name.
std::string freshReportFolder() {
  const std::string stamp = experiments::utcTimestamp();
  std::string base = "reproduce-";
  for (const char c : stamp) base += (c == ':' ? '-' : c);
  std::string folder = base;
  for (int k = 2; std::filesystem::exists(folder); ++k) folder = base + "-" + std::to_string(k);
  return folder;
}

void runReproduceCommand(const ReproduceArguments& args) {
  reproduce::ReproduceOptions options = args.options;
  if (!args.out_given) options.out_dir = freshReportFolder();
  if (args.progress == "lines") {
    options.progress = &std::cerr;
  } else if (args.progress == "none") {
    options.progress = nullptr;
  } else {
    throw InputError("--progress: expected lines or none, got " + quotedText(args.progress));
  }
  const reproduce::ReproduceSummary summary = reproduce::runReproduce(options);
  int agree = 0, partly = 0, differ = 0;
  for (const auto& finding : summary.findings) {
    agree += finding.verdict == reproduce::Verdict::kAgree;
    partly += finding.verdict == reproduce::Verdict::kPartly;
    differ += finding.verdict == reproduce::Verdict::kDiffer;
  }
  std::cout << "reproduce: " << summary.findings.size() << " findings (" << agree << " agree, " << partly << " partly, "
            << differ << " differ, " << summary.failed << " failed) in " << static_cast<int>(summary.wall_s + 0.5)
            << " s\n  report: " << summary.report_path << "\n";
  if (summary.failed > 0) {
    std::cout.flush();
    std::cerr << "catchopt: " << summary.failed << " finding(s) failed, see " << summary.report_path << "\n";
    std::exit(1);
  }
}

void setupReproduce(CLI::App& app) {
  auto [command, args] = addCommand(
      app, "reproduce", "Re-create the report's findings and write REPORT.md beside the report's own", &runReproduceCommand);
  command->add_flag("--quick", args->options.quick, "Fewer cells and runs (seconds on 2 cores; docs/reproduce.md)");
  command->add_option("--out", args->options.out_dir,
                      "Folder of REPORT.md and its files (default: a new folder reproduce-TIME; give results/report "
                      "to replace the committed report)")
      ->each([args = args](const std::string&) { args->out_given = true; });
  command->add_option("--jobs", args->options.jobs, "Worker processes (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--only", args->options.only, "Run only these findings (ids: see REPORT.md; repeatable)");
  command->add_flag("--report-problem", args->options.report_problem,
                    "Solve the report's torque-only midpoint problem (no speed limits, no viscous friction, no rotor "
                    "inertia) instead of the defaults");
  command->add_option("--beside", args->options.beside_dir,
                      "A previous run's folder: its verdicts and figures are written beside this run's");
  command->add_option("--progress", args->progress, "lines (to stderr) or none")->capture_default_str();
}

const CommandRegistrar registrar(90, &setupReproduce);

}  // namespace
}  // namespace catchopt::cli
