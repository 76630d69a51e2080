// Beyond the report: the time-energy Pareto front (experiments/studies/
// pareto.yaml, pareto_study.hpp) with the report's two points beside it in
// normalized form (T / T_min, E / E_min).
#include <algorithm>
#include <cmath>

#include "catchopt/experiments/pareto_study.hpp"
#include "findings.hpp"
#include "study_output.hpp"

namespace catchopt::reproduce {

namespace {
constexpr double kReportT = 0.376, kReportTE = 0.8216, kReportEnergyT = 0.575, kReportEnergyE = 0.5589;
// Ipopt and conic solve the same convex problem to 1e-8 or better; above
// this relative gap in the objective a check counts as a disagreement.
constexpr double kCheckTolerance = 1e-5;

std::string frontRow(const experiments::ParetoFront& p) {
  const auto& t = p.time_optimal;
  const auto& e = p.energy_optimal;
  return "| " + p.label() + " | " + fixed(t.duration, 4) + " | " + fixed(t.energy, 4) + " | " + fixed(e.duration, 4) +
         " | " + fixed(e.energy, 4) + " | " + fixed(e.duration / t.duration, 3) + " | " + fixed(t.energy / e.energy, 3) +
         " | " + (p.monotone() ? "yes" : "no") + " (" + number(p.max_energy_rise) + ") | " + (p.convex() ? "yes" : "no") +
         " (" + number(p.max_slope_drop) + ", " + number(p.max_gamma_above_chain) + ") | " + fixed(p.knee.duration, 4) +
         " s, " + fixed(p.knee.energy, 4) + " (" + fixed(p.knee.duration / t.duration, 3) + ", " +
         fixed(p.knee.energy / e.energy, 3) + "; " + p.knee.method + ") | " + fixed(p.knee_distance, 3) + " | " +
         number(p.max_check_gap) + " |\n";
}

// Gnuplot data: per front two blocks (index 2k: the ends and the epsilon
// chain in increasing T; 2k + 1: the weighted sums), columns T E T/T_min E/E_min.
std::string frontData(const std::vector<experiments::ParetoFront>& fronts) {
  std::string data;
  for (const auto& p : fronts) {
    const double t_min = p.time_optimal.duration, e_min = p.energy_optimal.energy;
    const auto row = [&](const experiments::ParetoPoint& q) {
      return datum(q.duration) + " " + datum(q.energy) + " " + datum(q.duration / t_min) + " " + datum(q.energy / e_min) + "\n";
    };
    data += "# " + p.label() + ": epsilon chain\n" + row(p.time_optimal);
    for (const auto& q : p.epsilon) {
      if (q.status == "optimal") data += row(q);
    }
    data += row(p.energy_optimal) + "\n\n# " + p.label() + ": weighted sums\n";
    for (const auto& q : p.gamma) {
      if (q.status == "optimal") data += row(q);
    }
    data += "\n\n";
  }
  return data;
}

std::string pointsCsv(const std::vector<experiments::ParetoFront>& fronts) {
  std::string csv = "scenario,torque_limits,discretization,method,parameter,status,T_s,E_s,T_over_T_min,E_over_E_min\n";
  for (const auto& p : fronts) {
    const auto row = [&](const experiments::ParetoPoint& q) {
      csv += p.scenario + "," + p.torque_limits + "," + std::string(toString(p.discretization)) + "," + q.method + "," +
             datum(q.parameter) + "," + q.status + "," + datum(q.duration) + "," + datum(q.energy) + "," +
             datum(q.duration / p.time_optimal.duration) + "," + datum(q.energy / p.energy_optimal.energy) + "\n";
    };
    row(p.time_optimal);
    for (const auto& q : p.gamma) row(q);
    for (const auto& q : p.epsilon) row(q);
    row(p.energy_optimal);
  }
  return csv;
}

// One panel per scenario, every front of it; the report's points in the
// normalized panel.
std::string plotScript(const std::vector<experiments::ParetoFront>& fronts, bool normalized) {
  const std::string name = normalized ? "pareto_normalized" : "pareto_fronts";
  std::vector<std::string> scenarios;
  for (const auto& p : fronts) {
    if (std::find(scenarios.begin(), scenarios.end(), p.scenario) == scenarios.end()) scenarios.push_back(p.scenario);
  }
  std::string script = plotHeader(name, 700 * static_cast<int>(scenarios.size()), 560) +
                       "set grid\nset key top right font ',9'\nset multiplot layout 1," + std::to_string(scenarios.size()) + "\n";
  script += normalized ? "set xlabel 'T / T_min'; set ylabel 'E / E_min'\n" : "set xlabel 'duration T [s]'; set ylabel 'normalized energy E [s]'\n";
  const int x = normalized ? 3 : 1, y = normalized ? 4 : 2;
  for (const std::string& scenario : scenarios) {
    script += "set title 'Pareto front, " + scenario + (normalized ? " (normalized; report: stars)" : " (lines: epsilon constraint, points: weighted sums)") + "'\n";
    std::string plot;
    int index = 0, colour = 1;
    for (const auto& p : fronts) {
      if (p.scenario == scenario) {
        const std::string title = p.torque_limits + ", " + std::string(toString(p.discretization));
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'pareto_points.dat' index " + std::to_string(2 * index) +
                " using " + std::to_string(x) + ":" + std::to_string(y) + " with linespoints lc " + std::to_string(colour) +
                " pt 6 title '" + title + "', '' index " + std::to_string(2 * index + 1) + " using " + std::to_string(x) +
                ":" + std::to_string(y) + " with points lc " + std::to_string(colour) + " pt 7 ps 0.6 notitle";
        if (!normalized && p.ball_t_catch > 0.0 && colour == 1) {
          script += "set arrow from " + number(p.ball_t_catch) + ", graph 0 to " + number(p.ball_t_catch) +
                    ", graph 1 nohead dt 2\nset label 'ball T_catch' at " + number(p.ball_t_catch) + ", graph 0.95 right offset -0.5,0\n";
        }
        ++colour;
      }
      ++index;
    }
    if (normalized) {
      plot += ", \\\n     '-' using 1:2 with points pt 3 ps 2.5 lc rgb 'black' title 'report (0.376 s, 0.575 s)'";
      script += plot + "\n1 " + number(kReportTE / kReportEnergyE) + "\n" + number(kReportEnergyT / kReportT) + " 1\ne\n";
    } else {
      script += plot + "\n";
    }
    script += "unset arrow; unset label\n";
  }
  return script + "unset multiplot\n";
}
// Why: the front's shape from convexity, the knee of the first front, and
// the normalized ends against the report's.
std::string explanation(const std::vector<experiments::ParetoFront>& fronts, bool monotone_and_convex) {
  const auto& first = fronts.front();
  // The front whose normalized ends lie nearest the report's.
  const experiments::ParetoFront* nearest = nullptr;
  double nearest_distance = INFINITY;
  for (const auto& p : fronts) {
    const double d = std::hypot(p.energy_optimal.duration / p.time_optimal.duration - kReportEnergyT / kReportT,
                                p.time_optimal.energy / p.energy_optimal.energy - kReportTE / kReportEnergyE);
    if (d < nearest_distance) nearest_distance = d, nearest = &p;
  }
  return
      "E*(T_catch) = min {E : T <= T_catch} is the perturbation function of a convex programme (T and E are convex in "
      "the profile), so it must be convex and non-increasing; " +
      std::string(monotone_and_convex ? "every front computed is both (the slopes along the epsilon chain never "
                                               "decrease), and the weighted-sum points lie on the same curve (none "
                                               "above the chain's chords by more than 1e-4 of the span). "
                                             : "a front that is not is a numerical defect of its solves (see the table). ") +
      "The knee is the point farthest below the chord joining the two ends, in coordinates that map them to (0, 1) "
      "and (1, 0). On " + first.label() + " it lies at x = " + fixed(first.knee_x, 2) + " of the extra time and keeps " +
      fixed(1.0 - first.knee_y, 2) + " of the saving (y = " + fixed(first.knee_y, 2) + "): the remaining " + fixed(1.0 - first.knee_x, 2) +
      " of the extra time buys the last " + fixed(first.knee_y, 2) + " of it. The report's two points are its own ends of the "
      "front, (T_energy / T_min, E_time / E_min) = (1.53, 1.47); ours span " +
      [&] {
        double lo_t = INFINITY, hi_t = 0, lo_e = INFINITY, hi_e = 0;
        for (const auto& p : fronts) {
          lo_t = std::min(lo_t, p.energy_optimal.duration / p.time_optimal.duration);
          hi_t = std::max(hi_t, p.energy_optimal.duration / p.time_optimal.duration);
          lo_e = std::min(lo_e, p.time_optimal.energy / p.energy_optimal.energy);
          hi_e = std::max(hi_e, p.time_optimal.energy / p.energy_optimal.energy);
        }
        return fixed(lo_t, 2) + " ... " + fixed(hi_t, 2) + " and " + fixed(lo_e, 2) + " ... " + fixed(hi_e, 2);
      }() +
      "; the nearest to the report's is " + nearest->label() +
      " (" + fixed(nearest->energy_optimal.duration / nearest->time_optimal.duration, 2) + ", " +
      fixed(nearest->time_optimal.energy / nearest->energy_optimal.energy, 2) + ").";
}
}  // namespace

std::vector<Finding> paretoFront(const Context& context) {
  Finding f = startFinding("pareto", "Beyond the report: the time-energy Pareto front",
                           "two points of the trade-off: time-optimal 0.376 s / E = 0.8216, energy-optimal 0.575 s / "
                           "E = 0.5589 (normalized (T / T_min, E / E_min): (1, 1.47) and (1.53, 1)); the problem is convex");
  const fs::path folder = context.freshFolder(f.id);
  const fs::path spec_path = context.experiment(context.quick() ? "studies/pareto_quick.yaml" : "studies/pareto.yaml");
  const experiments::ParetoStudySpec spec = experiments::loadParetoStudySpec(spec_path.string());
  std::vector<experiments::StudyRecord> records;
  const std::vector<experiments::ParetoFront> fronts = experiments::runParetoStudy(spec, context.overrides(), records);
  experiments::writeStudyDatabase((folder / "results.sqlite").string(), (folder / "results.csv").string(), "pareto",
                                  spec.description, records);

  bool all_monotone = true, all_convex = true, checks_agree = true;
  int points = 0;
  std::string table =
      "| front (scenario; limits; discretization) | T_min [s] | E_time [s] | T_energy [s] | E_min [s] | T_energy / T_min | "
      "E_time / E_min | monotone (largest rise) | convex (slope drop, weighted sum above chain) | knee T, E (T / T_min, "
      "E / E_min; method) | knee distance | largest check gap (" + spec.check_solver + ") |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  table += "| report | 0.376 | 0.8216 | 0.575 | 0.5589 | " + fixed(kReportEnergyT / kReportT, 3) + " | " +
           fixed(kReportTE / kReportEnergyE, 3) + " | | | | | |\n";
  for (const auto& p : fronts) {
    all_monotone = all_monotone && p.monotone();
    all_convex = all_convex && p.convex();
    checks_agree = checks_agree && p.max_check_gap <= kCheckTolerance;
    points += 2 + static_cast<int>(p.gamma.size() + p.epsilon.size());
    table += frontRow(p);
  }
  f.verdict = all_monotone && all_convex && checks_agree ? Verdict::kAgree : all_monotone ? Verdict::kPartly : Verdict::kDiffer;
  const auto& first = fronts.front();
  f.ours = std::to_string(fronts.size()) + " fronts, " + std::to_string(points) + " solves by " + spec.solver + ": " +
           (all_monotone ? "every front monotone" : "a front not monotone") + ", " +
           (all_convex ? "every front convex" : "a front not convex") + "; " + first.label() + ": ends (1, " +
           fixed(first.time_optimal.energy / first.energy_optimal.energy, 2) + ") and (" +
           fixed(first.energy_optimal.duration / first.time_optimal.duration, 2) + ", 1), knee at (" +
           fixed(first.knee.duration / first.time_optimal.duration, 3) + ", " +
           fixed(first.knee.energy / first.energy_optimal.energy, 3) + ")";
  f.rule = "agree if every front is monotone (E non-increasing in T to 1e-6 of its span), convex (slopes non-decreasing "
           "along the epsilon chain and no weighted-sum point above it, to 1e-4) and " + spec.check_solver +
           " re-solves the ends and the check weights within 1e-5 of " + spec.solver + "'s objective; partly if monotone only; differ if a front is not monotone";
  f.explanation = explanation(fronts, all_monotone && all_convex);
  if (context.quick()) f.quick_note = "--quick runs one front (reference, holding, safe) with 9 weights and 5 epsilon constraints.";
  f.details.push_back(table);
  writeText(folder / "pareto_summary.md", table);
  writeText(folder / "pareto_points.csv", pointsCsv(fronts));
  writeText(folder / "pareto_points.dat", frontData(fronts));
  f.outputs.push_back(drawPlot(context, folder, "pareto_normalized", plotScript(fronts, true), folder / "pareto_points.dat"));
  f.outputs.push_back(drawPlot(context, folder, "pareto_fronts", plotScript(fronts, false), folder / "pareto_points.dat"));
  for (const Link& link : context.folderLinks(folder, {"pareto_summary.md", "pareto_points.csv", "results.csv", "results.sqlite"})) {
    f.outputs.push_back(link);
  }
  f.experiments = {context.experimentLink(spec_path)};
  for (const std::string& scenario : spec.scenarios) f.experiments.push_back(context.experimentLink(scenario));
  writeStudyReadme(context, folder, f, "pareto", "experiments/studies/pareto.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
