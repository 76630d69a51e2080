// Beyond the report: a calibrated reading of its numbers (experiments/
// studies/calibration.yaml, calibration_study.hpp). The one scale alpha on
// a torque-limit set that gives the report's time optimum, 0.376 s, on its
// ball path; then, alpha fixed, the report's other numbers predicted.
#include <algorithm>
#include <cmath>

#include "catchopt/experiments/calibration_study.hpp"
#include "findings.hpp"
#include "study_output.hpp"

namespace catchopt::reproduce {

namespace {
// A predicted figure within this relative distance of the report's matches.
constexpr double kMatchTolerance = 0.10;
constexpr int kPredictions = 7;

struct Expected {
  std::string key, verdict;
};
// The report's feasibility slides: N = 15 infeasible, N = 50 feasible;
// b_init = 1e-6 infeasible, b_init = 10 feasible.
std::vector<Expected> expectedVerdicts() {
  return {{experiments::feasibilityKey("N", 15), "infeasible"},
          {experiments::feasibilityKey("N", 50), "feasible"},
          {experiments::feasibilityKey("b_init", 1e-6), "infeasible"},
          {experiments::feasibilityKey("b_init", 10), "feasible"}};
}

bool close(double ours, double report) { return std::isfinite(ours) && std::abs(ours / report - 1.0) <= kMatchTolerance; }

int matches(const experiments::CalibrationCase& c, const experiments::ReportFigures& r) {
  if (!c.found) return 0;
  int count = close(c.time_energy, r.time_optimal_energy) + close(c.energy_duration, r.energy_optimal_duration) +
              close(c.energy_energy, r.energy_optimal_energy);
  for (const Expected& e : expectedVerdicts()) {
    const auto found = c.verdicts.find(e.key);
    count += found != c.verdicts.end() && found->second == e.verdict;
  }
  return count;
}

std::string mark(bool ok) { return ok ? " (match)" : ""; }

std::string caseRow(const experiments::CalibrationCase& c, const experiments::ReportFigures& r) {
  std::string row = "| " + c.problem + ", " + c.torque_limits + " | ";
  if (!c.found) return row + "no alpha: " + c.message + " | | | | | | | | | | |\n";
  std::string limits;
  for (const double t : c.base_tau_max) limits += (limits.empty() ? "" : ", ") + fixed(c.alpha * t, 2);
  row += fixed(c.alpha, 5) + " | [" + limits + "] | " + fixed(c.duration, 6) + " | " + fixed(c.resolve_duration, 6) +
         " | " + fixed(c.time_energy, 4) + mark(close(c.time_energy, r.time_optimal_energy)) + " | " +
         fixed(c.energy_duration, 4) + mark(close(c.energy_duration, r.energy_optimal_duration)) + " | " +
         fixed(c.energy_energy, 4) + mark(close(c.energy_energy, r.energy_optimal_energy)) + " | " +
         fixed(c.ball_t_catch, 4);
  for (const Expected& e : expectedVerdicts()) {
    const auto found = c.verdicts.find(e.key);
    const std::string verdict = found == c.verdicts.end() ? "-" : found->second;
    row += " | " + verdict + " (T_min " + fixed(c.least_durations.count(e.key) ? c.least_durations.at(e.key) : NAN, 3) +
           ")" + mark(verdict == e.verdict);
  }
  return row + " | " + std::to_string(matches(c, r)) + " / " + std::to_string(kPredictions) + " |\n";
}

// T(alpha) of every case from its stored solves (ladder, boundary, Brent),
// one gnuplot block per case, in increasing alpha.
std::string curveData(const std::vector<experiments::CalibrationCase>& cases,
                      const std::vector<experiments::StudyRecord>& records) {
  std::string data;
  for (const auto& c : cases) {
    std::vector<std::pair<double, double>> curve;
    for (const auto& r : records) {
      const std::string step = r.parameters.value("step", "");
      if (r.parameters.value("problem", "") != c.problem || r.parameters.value("torque_limits", "") != c.torque_limits ||
          step == "resolve" || step == "energy" || step == "verdict" || r.status != "optimal") {
        continue;
      }
      curve.emplace_back(numberOr(r.parameters, "alpha"), numberOr(r.result, "duration_s"));
    }
    std::sort(curve.begin(), curve.end());
    data += "# " + c.label() + ": alpha T\n";
    for (const auto& [alpha, t] : curve) data += datum(alpha) + " " + datum(t) + "\n";
    data += "\n\n";
  }
  return data;
}
// Why: the best reading's figures against the report's, and the least
// durations behind the infeasibilities the report states.
std::string explanation(const std::vector<experiments::CalibrationCase>& cases, const experiments::CalibrationSpec& spec,
                        int best) {
  const experiments::ReportFigures& r = spec.report;
  std::string figures;
  const auto percent = [](double ours, double report) {
    return std::isfinite(ours) ? (ours >= report ? "+" : "") + fixed(100.0 * (ours / report - 1.0), 1) + " %" : "n/a";
  };
  double n15_low = INFINITY, n15_high = -INFINITY, b_low = INFINITY, b_high = -INFINITY, t_catch = NAN;
  int infeasible_found = 0;
  for (const auto& c : cases) {
    if (!c.found) continue;
    t_catch = c.ball_t_catch;
    const auto at = [&](const std::string& key) { return c.least_durations.count(key) ? c.least_durations.at(key) : NAN; };
    const double n15 = at(experiments::feasibilityKey("N", 15)), b6 = at(experiments::feasibilityKey("b_init", 1e-6));
    n15_low = std::min(n15_low, n15), n15_high = std::max(n15_high, n15);
    b_low = std::min(b_low, b6), b_high = std::max(b_high, b6);
    for (const auto& [key, verdict] : c.verdicts) infeasible_found += verdict == "infeasible";
    if (matches(c, r) != best) continue;
    figures += " " + c.problem + ", " + c.torque_limits + " (alpha " + fixed(c.alpha, 4) + "): time-optimal E " +
               fixed(c.time_energy, 4) + " (" + percent(c.time_energy, r.time_optimal_energy) + "), energy-optimal T " +
               fixed(c.energy_duration, 4) + " s (" + percent(c.energy_duration, r.energy_optimal_duration) + ") and E " +
               fixed(c.energy_energy, 4) + " (" + percent(c.energy_energy, r.energy_optimal_energy) + ").";
  }
  return
      "Each reading fixes one number, the scale alpha on a limit set, from the report's time optimum; everything else "
      "follows from our model. The evidence supports most the reading(s) matching most (" + std::to_string(best) + " of " +
      std::to_string(kPredictions) + "):" + figures +
      (infeasible_found == 0
           ? " No reading produces any of the report's infeasibilities: at alpha the exact least duration is " +
                 fixed(n15_low, 3) + " ... " + fixed(n15_high, 3) + " s at N = 15 and " + fixed(b_low, 3) + " ... " +
                 fixed(b_high, 3) + " s at b_init = 1e-6 (N = 50), below the ball's T_catch = " + fixed(t_catch, 4) +
                 " s, and no torque stage empties. Since each alpha already makes the time optimum as slow as the "
                 "report's, tighter torque limits alone do not explain its infeasible cases: that points to a "
                 "different path, b_init or time budget in the report's runs (the report's N = 15, ds = 1/16, is our "
                 "N = 17, a finer grid than the N = 15 tried here)."
           : " Some of the report's infeasibilities emerge from the calibration (the table): evidence that its model "
             "is ours with scaled limits.") +
      " The verdicts are the exact reachability oracle's with T_catch the ball's flight time; the energy optimum "
      "leaves T_catch out (the report's 0.575 s exceeds the ball's flight time). T(alpha) is solved by " + spec.solver +
      " (exact for the discrete problem) to " + number(spec.duration_tolerance) + " s and re-solved by " +
      spec.check_solver + ". The study runs each problem its file names, whether or not --report-problem is given.";
}
}  // namespace

std::vector<Finding> calibration(const Context& context) {
  Finding f = startFinding("calibration", "Beyond the report: a calibrated reading of its numbers",
                           "time-optimal 0.376 s / E = 0.8216 and energy-optimal 0.575 s / E = 0.5589 on its ball; N = 15 "
                           "infeasible and N = 50 feasible; b_init = 1e-6 infeasible and 10 feasible (torque limits not given)");
  const fs::path folder = context.freshFolder(f.id);
  const fs::path spec_path =
      context.experiment(context.quick() ? "studies/calibration_quick.yaml" : "studies/calibration.yaml");
  const experiments::CalibrationSpec spec = experiments::loadCalibrationSpec(spec_path.string());
  std::vector<experiments::StudyRecord> records;
  const std::vector<experiments::CalibrationCase> cases = experiments::runCalibrationStudy(spec, records);
  experiments::writeStudyDatabase((folder / "results.sqlite").string(), (folder / "results.csv").string(), "calibration",
                                  spec.description, records);
  const experiments::ReportFigures& r = spec.report;
  std::string table =
      "| reading (problem, set) | alpha | scaled tau_max [Nm] | T(alpha) [s] (" + spec.solver + ") | re-solve T [s] (" +
      spec.check_solver + ") | time-optimal E (report 0.8216) | energy-optimal T [s] (0.575) | energy-optimal E (0.5589) | "
      "ball T_catch [s] | N = 15 (infeasible) | N = 50 (feasible) | b_init = 1e-6 (infeasible) | b_init = 10 (feasible) | "
      "matches |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int best = -1;
  std::string csv = "problem,torque_limits,found,alpha,duration_s,resolve_duration_s,time_optimal_energy,"
                    "energy_optimal_duration_s,energy_optimal_energy,ball_t_catch_s";
  for (const Expected& e : expectedVerdicts()) csv += "," + e.key;
  csv += ",matches,message\n";
  for (const auto& c : cases) {
    table += caseRow(c, r);
    const int m = matches(c, r);
    best = std::max(best, m);
    csv += c.problem + "," + c.torque_limits + "," + (c.found ? "true" : "false") + "," + datum(c.alpha) + "," +
           datum(c.duration) + "," + datum(c.resolve_duration) + "," + datum(c.time_energy) + "," +
           datum(c.energy_duration) + "," + datum(c.energy_energy) + "," + datum(c.ball_t_catch);
    for (const Expected& e : expectedVerdicts()) csv += "," + (c.verdicts.count(e.key) ? c.verdicts.at(e.key) : "");
    csv += "," + std::to_string(m) + "," + c.message + "\n";
  }
  f.verdict = best >= 6 ? Verdict::kAgree : best >= 3 ? Verdict::kPartly : Verdict::kDiffer;
  std::string ours;
  for (const auto& c : cases) {
    ours += std::string(ours.empty() ? "" : "; ") + c.problem + ", " + c.torque_limits + ": " +
            (c.found ? "alpha " + fixed(c.alpha, 4) + ", energy optimum " + fixed(c.energy_duration, 3) + " s / " +
                           fixed(c.energy_energy, 4) + ", time optimum E " + fixed(c.time_energy, 4) + ", " +
                           std::to_string(matches(c, r)) + " of " + std::to_string(kPredictions) + " match"
                     : "no alpha (" + c.message + ")");
  }
  f.ours = ours;
  f.rule = "alpha from T = 0.376 s alone; then " + std::to_string(kPredictions) +
           " predictions (three figures within 10 % of the report's, four exact feasibility verdicts); agree if the best "
           "reading matches at least 6, partly if at least 3, differ otherwise";
  f.explanation = explanation(cases, spec, best);
  if (context.quick()) f.quick_note = "--quick calibrates the holding set on the defaults only.";
  f.details.push_back(table);
  writeText(folder / "calibration.md", table);
  writeText(folder / "calibration.csv", csv);
  writeText(folder / "calibration_curves.dat", curveData(cases, records));
  std::string script = plotHeader("calibration_curves", 900, 550) +
                       "set grid\nset logscale x\nset xlabel 'torque-limit scale alpha'; set ylabel 'time-optimal T [s], "
                       "T_catch free'\nset key top right\nset title \"T(alpha) on the report's ball: ladder and Brent "
                       "solves; dashed: the report's 0.376 s\"\n"
                       "set arrow from graph 0, first " + fixed(r.time_optimal_duration, 4) + " to graph 1, first " +
                       fixed(r.time_optimal_duration, 4) + " nohead dt 2 lc rgb 'black'\nplot ";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    script += std::string(k ? ", \\\n     " : "") + "'calibration_curves.dat' index " + std::to_string(k) +
              " using 1:2 with linespoints pt 7 ps 0.7 title '" + cases[k].label() + "'";
  }
  script += "\n";
  f.outputs.push_back(drawPlot(context, folder, "calibration_curves", script, folder / "calibration_curves.dat"));
  for (const Link& link : context.folderLinks(folder, {"calibration.md", "calibration.csv", "results.csv", "results.sqlite"})) {
    f.outputs.push_back(link);
  }
  f.experiments = {context.experimentLink(spec_path), context.experimentLink(spec.scenario)};
  writeStudyReadme(context, folder, f, "calibration", "experiments/studies/calibration.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
