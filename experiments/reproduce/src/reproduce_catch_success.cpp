// Beyond the report: the catch across seeded random throws. The report
// compares time- and energy-optimal motion on one throw and says the
// time-optimal re-solve often turns infeasible during operation. Here:
// time-optimal, energy-optimal and time-energy motion (three weights) on the
// same seeded catchable throws through the whole online chain
// (experiments/catch_success.yaml, catch_study_variants.hpp): catch rate
// with its Wilson interval, the paired McNemar tests, errors at the catch,
// energy, the failed re-solves and their causes, every miss by cause.
#include <algorithm>
#include <cmath>
#include <fstream>

#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/run_info.hpp"
#include "catchopt/experiments/catch_study_variants.hpp"
#include "findings.hpp"

namespace catchopt::reproduce {

namespace {

using experiments::CatchComparison;
using experiments::CatchVariantSummary;

const CatchVariantSummary& variantNamed(const CatchComparison& c, const std::string& name) {
  for (const CatchVariantSummary& v : c.variants)
    if (v.name == name) return v;
  throw std::runtime_error("catch_success: no variant " + name);
}

// "p = 0.0074" or "p < 1e-4".
std::string pText(double p) { return p < 1e-4 ? "p < 1e-4" : "p = " + number(p); }

std::string rateText(const CatchVariantSummary& v) {
  return std::to_string(v.caught) + " of " + std::to_string(v.catchable) + " (" + fixed(100.0 * v.rate.estimate, 1) +
         " %, Wilson " + fixed(100.0 * v.rate.lower, 1) + " - " + fixed(100.0 * v.rate.upper, 1) + " %)";
}

// The report's claim against the paired numbers: does the first variant
// (energy-optimal) keep feasibility in more runs than the second (time-optimal)?
Verdict claimVerdict(const CatchComparison& c) {
  const CatchVariantSummary& first = variantNamed(c, c.first);
  const CatchVariantSummary& second = variantNamed(c, c.second);
  if (first.runs_with_loss >= second.runs_with_loss) return Verdict::kDiffer;
  return c.feasibility.p_exact < 0.05 ? Verdict::kAgree : Verdict::kPartly;
}

std::string claimSentence(const CatchComparison& c, Verdict verdict) {
  const CatchVariantSummary& first = variantNamed(c, c.first);
  const CatchVariantSummary& second = variantNamed(c, c.second);
  const std::string figures = c.first + " motion loses feasibility (a failed re-solve) in " +
                              std::to_string(first.runs_with_loss) + " of " + std::to_string(first.catchable) +
                              " runs, " + c.second + " in " + std::to_string(second.runs_with_loss) + " of " +
                              std::to_string(second.catchable) + " (paired: kept by " + c.first + " alone " +
                              std::to_string(c.feasibility.only_first) + ", by " + c.second + " alone " +
                              std::to_string(c.feasibility.only_second) + ", McNemar exact " +
                              pText(c.feasibility.p_exact) + ")";
  switch (verdict) {
    case Verdict::kAgree:
      return "The report's claim that energy-optimal motion keeps feasibility better holds on these throws: " + figures +
             ".";
    case Verdict::kPartly:
      return "The report's claim that energy-optimal motion keeps feasibility better holds in direction only: " +
             figures + ", not significant at 5 %.";
    default:
      return "The report's claim that energy-optimal motion keeps feasibility better does not hold on these throws: " +
             figures + ".";
  }
}

int causeCount(const std::map<std::string, int>& causes, const std::string& cause) {
  const auto found = causes.find(cause);
  return found == causes.end() ? 0 : found->second;
}

// Why the objectives differ in feasibility at all: every re-solve has the
// same constraints whatever its objective, so only the state the plans
// leave the arm in can differ (the first failed solve's cause says which).
std::string mechanism(const CatchComparison& c) {
  std::string text = " A re-solve's constraints (limits, T <= T_catch - t) are the same for every objective: what "
                     "differs is the state the previous plans leave the (mismatched, delayed) arm in. First failed "
                     "solve by cause (time / speed / torque / solver):";
  for (const CatchVariantSummary& v : c.variants) {
    const auto& f = v.first_failure_causes;
    text += " " + v.name + " " + std::to_string(causeCount(f, "time")) + " / " + std::to_string(causeCount(f, "speed")) +
            " / " + std::to_string(causeCount(f, "torque")) + " / " + std::to_string(causeCount(f, "solver")) + ";";
  }
  text.back() = '.';
  return text + " A failed re-solve is replaced by the least-time motion (loop.least_time_fallback), so a run that "
                "loses feasibility is not lost: the misses by cause say how many runs it cost.";
}

// rates.dat: one row per variant; errors.dat: one block per variant, its
// sorted position errors [mm] against the fraction of runs at or below.
void writePlotData(const fs::path& folder, const CatchComparison& c,
                   const std::vector<experiments::CatchRunRecord>& records) {
  std::string rates = "# k variant rate lower upper loss loss_lower loss_upper [%]\n";
  std::string errors;
  for (std::size_t k = 0; k < c.variants.size(); ++k) {
    const CatchVariantSummary& v = c.variants[k];
    rates += std::to_string(k) + " " + v.name + " " + datum(100 * v.rate.estimate) + " " + datum(100 * v.rate.lower) +
             " " + datum(100 * v.rate.upper) + " " + datum(100.0 * v.runs_with_loss / std::max(1, v.catchable)) + " " +
             datum(100 * v.loss_rate.lower) + " " + datum(100 * v.loss_rate.upper) + "\n";
    std::vector<double> position;
    for (const auto& r : records)
      if (r.variant == v.name && r.ran) position.push_back(1e3 * r.position_error_m);
    std::sort(position.begin(), position.end());
    errors += "# " + v.name + ": position error [mm], fraction of runs\n";
    for (std::size_t i = 0; i < position.size(); ++i)
      errors += datum(position[i]) + " " + datum(static_cast<double>(i + 1) / static_cast<double>(position.size())) + "\n";
    errors += "\n\n";
  }
  writeText(folder / "rates.dat", rates);
  writeText(folder / "errors.dat", errors);
}

std::vector<Link> drawPlots(const Context& context, const fs::path& folder, const CatchComparison& c) {
  const std::string n = std::to_string(c.variants.size());
  const std::string rates =
      plotHeader("catch_rates", 1200, 500) +
      "set multiplot layout 1,2\nset grid ytics\nset xtics rotate by -20 noenhanced\nset xrange [-0.5:" + n +
      "-0.5]\nset yrange [0:100]\nset key off\nset ylabel '[%]'\nset title 'Catch rate among catchable throws, Wilson 95 %'\n"
      "plot 'rates.dat' using 1:3:4:5:xtic(2) with yerrorbars pt 7 ps 1.2 lw 2\n"
      "set title 'Runs with a failed re-solve (loss of feasibility), Wilson 95 %'\n"
      "plot 'rates.dat' using 1:6:7:8:xtic(2) with yerrorbars pt 5 ps 1.2 lw 2 lc rgb 'dark-red'\nunset multiplot\n";
  std::string errors = plotHeader("catch_errors", 900, 550) +
                       "set grid\nset logscale x\nset key bottom right noenhanced\nset xlabel 'distance of the tool "
                       "from the ball at its arrival [mm]'\nset ylabel 'fraction of runs'\nset title 'Position error at "
                       "T_catch; dashed: the 20 mm catch radius' noenhanced\nset arrow from 20, graph 0 to 20, graph 1 "
                       "nohead dt 2 lc rgb 'black'\nplot ";
  for (std::size_t k = 0; k < c.variants.size(); ++k)
    errors += std::string(k ? ", \\\n     " : "") + "'errors.dat' index " + std::to_string(k) +
              " using 1:2 with steps lw 2 title '" + c.variants[k].name + "'";
  errors += "\n";
  return {drawPlot(context, folder, "catch_rates", rates, folder / "rates.dat"),
          drawPlot(context, folder, "catch_errors", errors, folder / "errors.dat")};
}

// Real time: the steps over their sample time in CPU, per variant, with the
// p99.9 and the largest step.
std::string realTimeSentence(const CatchComparison& c) {
  std::string text = " Real time (CPU time per controller step: estimate, regeneration, update, solve, interpolation; "
                     "steps over the sample time of all steps, p99.9, largest):";
  for (const CatchVariantSummary& v : c.variants)
    text += " " + v.name + " " + std::to_string(v.steps_over_sample_time) + " of " + std::to_string(v.steps) + ", " +
            fixed(v.p999_step_cpu_ms, 3) + " ms, " + fixed(v.max_step_cpu_ms, 3) + " ms;";
  text.back() = '.';
  return text;
}

std::string ratesLine(const CatchComparison& c) {
  std::string line;
  for (const CatchVariantSummary& v : c.variants) line += (line.empty() ? "" : "; ") + v.name + " " + rateText(v);
  return line;
}

// The 1, 5 and 15 minute load averages as the kernel gives them ("" off Linux):
// the worker times of a shared machine are read against them.
std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(file >> one >> five >> fifteen)) return "";
  return ", load average " + one + " " + five + " " + fifteen + " at the end";
}

// folder/README.md, as results/catch_success holds it (links from there).
void writeReadme(const Context& context, const fs::path& folder, const Finding& f,
                 const experiments::CatchComparisonSpec& spec, const experiments::CatchComparisonRun& run,
                 const std::string& study_file) {
  const double per_cell = run.sweep.ran > 0 ? run.sweep.worker_s / static_cast<double>(run.sweep.ran) : NAN;
  std::string text =
      "# " + f.title + "\n\nMade by `scripts/make_catch_success_results.sh` (`catchopt reproduce " +
      std::string(context.quick() ? "--quick " : "") + "--only catch_success`, the finding `catch_success` of "
      "results/report/REPORT.md), the same as `catchopt catch-study --study experiments/" + study_file +
      " --out DIR` (add `--resume` to continue a killed run: every (variant, throw) is stored as it finishes, keyed by "
      "the study file's and the closed-loop file's bytes, the robot's URDF and the result format). Experiment files: "
      "[experiments/" +
      study_file + "](../../experiments/" + study_file + ") (copy: [" + study_file + "](" + study_file +
      ")) and [experiments/closed_loop_moving.yaml](../../experiments/closed_loop_moving.yaml) (copy: "
      "[closed_loop_moving.yaml](closed_loop_moving.yaml)). Seed " + std::to_string(spec.settings.seed) + ", " +
      std::to_string(spec.settings.throws) + " throws drawn, plant mismatch +-" + fixed(100 * spec.settings.mismatch, 0) +
      " %; camera, plant and noise seeds per throw as catch_study.hpp derives them. " +
      std::to_string(run.sweep.ran) + " cells run here (" + fixed(per_cell, 3) + " s of worker time per "
      "variant-throw on average, " + experiments::currentRunInfo().host + loadAverage() + ", revision " +
      experiments::currentRunInfo().git_revision + "), " + std::to_string(run.sweep.skipped) +
      " found stored.\n\n";
  text += "- **The report:** " + f.report_claim + "\n- **Ours:** " + f.ours + "\n- **Verdict: " +
          std::string(toString(f.verdict)) + "** (rule: " + f.rule + ")\n";
  if (!f.quick_note.empty()) text += "- **Quick run:** " + f.quick_note + "\n";
  text += "\n" + f.explanation + "\n\n## Tables\n\n" + f.details.front() +
          "\nMiss causes (experiments/catch_study.hpp): inverse_kinematics, no plan, and some online estimate's catch "
          "point had no inverse-kinematics solution; estimate_too_late, no plan before the ball came; infeasible, most re-solves failed; arrival_speed, within the 20 mm radius but "
          "faster than 0.1 m/s; termination, the termination phase ended off the ball; tracking, otherwise.\n\n"
          "![catch rates](catch_rates.png)\n\n![position errors](catch_errors.png)\n\nFiles: "
          "[variants.md](variants.md), [variants.csv](variants.csv) (one row per variant), [records.csv](records.csv) "
          "(one row per variant and throw), [summary.json](summary.json), [results.sqlite](results.sqlite) (every "
          "cell with its full record, docs/database.md), rates.dat, errors.dat and the gnuplot scripts "
          "catch_rates.gp, catch_errors.gp.\n\n## Not included\n\n"
          "- CPU times are the simulation's own process on a shared machine, not a real-time kernel's.\n"
          "- The drives' torque limits are not varied with the plant (masses, inertias and friction are).\n";
  writeText(folder / "README.md", text);
  fs::copy_file(context.experiment(study_file), folder / study_file, fs::copy_options::overwrite_existing);
  fs::copy_file(spec.closed_loop, folder / "closed_loop_moving.yaml", fs::copy_options::overwrite_existing);
}

}  // namespace

std::vector<Finding> catchSuccess(const Context& context) {
  Finding f = startFinding("catch_success", "Beyond the report: the catch across seeded random throws",
                           "one throw per objective; \"Sometimes, with a fixed catch point, the NLP is feasible at the "
                           "beginning but becomes infeasible after a few steps. This problem often happens in time "
                           "optimal control\" (energy-optimal motion keeps feasibility better)");
  const fs::path folder = context.freshFolder(f.id);
  const std::string study_file = context.quick() ? "catch_success_quick.yaml" : "catch_success.yaml";
  const experiments::CatchComparisonSpec spec =
      experiments::loadCatchComparisonSpec(context.experiment(study_file).string());
  experiments::CatchComparisonOptions options;
  options.out_dir = folder.string();
  options.jobs = context.options->jobs;
  options.progress = context.options->progress ? experiments::ProgressMode::kLines : experiments::ProgressMode::kNone;
  const experiments::CatchComparisonRun run = experiments::runCatchComparison(spec, options);
  experiments::writeCatchComparison(spec, run, folder.string());
  const CatchComparison& c = run.comparison;
  const CatchVariantSummary& first = variantNamed(c, c.first);
  const CatchVariantSummary& second = variantNamed(c, c.second);

  f.verdict = claimVerdict(c);
  f.ours = ratesLine(c) + "; caught by " + c.first + " alone " + std::to_string(c.catches.only_first) + ", by " +
           c.second + " alone " + std::to_string(c.catches.only_second) + " (McNemar exact " +
           pText(c.catches.p_exact) + "); runs with a failed re-solve: " + c.first + " " +
           std::to_string(first.runs_with_loss) + ", " + c.second + " " + std::to_string(second.runs_with_loss) +
           " (" + pText(c.feasibility.p_exact) + ")";
  f.rule = "on the same catchable throws, agree if " + c.first + " motion has fewer runs with a failed re-solve than " +
           c.second + " motion and the paired McNemar test of keeping feasibility gives exact p < 0.05; partly if "
           "fewer at p >= 0.05; differ otherwise";
  f.explanation =
      claimSentence(c, f.verdict) + mechanism(c) + " Throws: " + std::to_string(c.throws) + " seeded draws (seed " +
      std::to_string(spec.settings.seed) + ", core/ball/throw_generator.hpp), each classified by the controller-"
      "independent catchability check before any loop runs; every catchable one runs through the loop of "
      "experiments/closed_loop_moving.yaml for every variant with the same plant (+-" +
      fixed(100 * spec.settings.mismatch, 0) + " % seeded mismatch of masses, inertias and friction) and noise. A "
      "failed re-solve's cause is the exact oracle's: time (feasible, but not by T_catch), speed, torque, solver. "
      "Every cell is stored as it finishes (results.sqlite); `catchopt catch-study --study experiments/" + study_file +
      " --out DIR --resume` continues a killed run. The loop is the raised one of docs/closed_loop.md (first plan "
      "after three frames, regenerated quartics near the chord, T_catch re-timed between regenerations, none in the "
      "last 0.1 s); a variant that sets the report's regeneration loop (energy_report_loop in experiments/"
      "catch_success.yaml) measures the rate before that change on the same throws, and docs/closed_loop.md has the "
      "rate before and after each change." +
      realTimeSentence(c);
  if (context.quick())
    f.quick_note = "--quick runs experiments/catch_success_quick.yaml: " + std::to_string(spec.settings.throws) +
                   " throws instead of the full study's.";
  f.details.push_back(experiments::catchComparisonMarkdown(spec, c));
  writePlotData(folder, c, run.records);
  for (const Link& plot : drawPlots(context, folder, c)) f.outputs.push_back(plot);
  for (const Link& link : context.folderLinks(
           folder, {"variants.md", "variants.csv", "records.csv", "summary.json", "results.sqlite"}))
    f.outputs.push_back(link);
  f.experiments = {context.experimentLink(context.experiment(study_file)),
                   context.experimentLink(fs::path(spec.closed_loop))};
  writeReadme(context, folder, f, spec, run, study_file);
  return {f};
}

}  // namespace catchopt::reproduce
