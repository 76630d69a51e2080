// Time-optimal against energy-optimal motion: the report's table
// (0.376 s / 0.8216 against 0.575 s / 0.5589) on the reference scenario.
#include <cmath>
#include <map>

#include "findings.hpp"

namespace catchopt::reproduce {

namespace {
constexpr double kReportTimeT = 0.376, kReportTimeE = 0.8216, kReportEnergyT = 0.575, kReportEnergyE = 0.5589;
// Ratios within this relative distance of the report's count as matching:
// the torque limits behind the report's figures are not public, so only
// the shape of the trade-off can be compared.
constexpr double kRatioTolerance = 0.25;

struct Pair {
  double time_t = std::nan(""), time_e = std::nan(""), energy_t = std::nan(""), energy_e = std::nan("");
  bool ordered() const { return time_t < energy_t && time_e > energy_e; }
  double durationRatio() const { return energy_t / time_t; }
  double energyRatio() const { return time_e / energy_e; }
};
}  // namespace

std::vector<Finding> timeAgainstEnergy(const Context& context) {
  Finding f = startFinding("time_vs_energy", "Time-optimal against energy-optimal motion",
                           "time-optimal 0.376 s / E = 0.8216 s against energy-optimal 0.575 s / E = 0.5589 s "
                           "(duration ratio 1.53, energy ratio 1.47)");
  const auto [folder, spec, run] = runFindingSweep(context, f.id, "report/time_vs_energy.yaml");

  std::map<std::string, Pair> sets;
  for (const SweepCell& cell : run.cells) {
    if (cell.status != "optimal") {
      throw std::runtime_error("the " + cell.parameters.dump() + " solve ended " + cell.status);
    }
    Pair& pair = sets[cell.parameters.value("torque_limits", "")];
    const bool time = cell.parameters.value("objective", "") == "time";
    (time ? pair.time_t : pair.energy_t) = numberOr(cell.result, "duration_s");
    (time ? pair.time_e : pair.energy_e) = numberOr(cell.result, "energy");
  }
  const Pair report{kReportTimeT, kReportTimeE, kReportEnergyT, kReportEnergyE};
  bool all_ordered = true, any_close = false;
  std::string close_sets;
  std::string table = "| | time-optimal T [s] | time-optimal E [s] | energy-optimal T [s] | energy-optimal E [s] | "
                      "T ratio | E ratio |\n|---|---|---|---|---|---|---|\n";
  table += "| report | 0.376 | 0.8216 | 0.575 | 0.5589 | " + fixed(report.durationRatio(), 2) + " | " +
           fixed(report.energyRatio(), 2) + " |\n";
  std::string data = "# set time_T time_E energy_T energy_E\n";
  for (const char* limits : {"peak", "holding"}) {
    const Pair& p = sets.at(limits);
    all_ordered = all_ordered && p.ordered();
    const bool close = std::abs(p.durationRatio() / report.durationRatio() - 1.0) <= kRatioTolerance &&
                       std::abs(p.energyRatio() / report.energyRatio() - 1.0) <= kRatioTolerance;
    if (close) close_sets += std::string(close_sets.empty() ? "" : ", ") + limits;
    any_close = any_close || close;
    table += std::string("| ours, ") + limits + " limits | " + fixed(p.time_t, 4) + " | " + fixed(p.time_e, 4) + " | " +
             fixed(p.energy_t, 4) + " | " + fixed(p.energy_e, 4) + " | " + fixed(p.durationRatio(), 2) + " | " +
             fixed(p.energyRatio(), 2) + " |\n";
    data += std::string(limits) + " " + number(p.time_t) + " " + number(p.time_e) + " " + number(p.energy_t) + " " +
            number(p.energy_e) + "\n";
  }
  data += "report " + number(kReportTimeT) + " " + number(kReportTimeE) + " " + number(kReportEnergyT) + " " +
          number(kReportEnergyE) + "\n";
  const Pair& peak = sets.at("peak");
  const Pair& holding = sets.at("holding");
  f.verdict = all_ordered && any_close ? Verdict::kAgree : all_ordered ? Verdict::kPartly : Verdict::kDiffer;
  f.ours = "peak limits " + fixed(peak.time_t, 3) + " s / " + fixed(peak.time_e, 4) + " against " + fixed(peak.energy_t, 3) +
           " s / " + fixed(peak.energy_e, 4) + "; holding limits " + fixed(holding.time_t, 3) + " s / " +
           fixed(holding.time_e, 4) + " against " + fixed(holding.energy_t, 3) + " s / " + fixed(holding.energy_e, 4);
  f.rule = "agree if, for both limit sets, the time optimum is shorter and costs more energy than the energy optimum "
           "and, for at least one set, both ratios (T_energy / T_time, E_time / E_energy) are within 25 % of the "
           "report's; partly if only the ordering holds; differ if it does not";
  f.explanation = std::string("The ordering ") + (all_ordered ? "holds" : "does not hold") +
                  " with both sets. The absolute figures differ because the report's torque limits and path are not "
                  "public: with our peak limits gravity and friction are small against the limits, so the time optimum "
                  "is far faster and the energy optimum far cheaper than the report's. " +
                  (any_close ? "The ratios match the report's within 25 % with the " + close_sets + " set."
                             : "Neither set brings both ratios within 25 % of the report's.") +
                  " Every figure is the independent verifier's, recomputed from the returned (a, b).";
  f.details.push_back(table);
  writeText(folder / "time_vs_energy.dat", data);
  writeText(folder / "time_vs_energy.md", table);
  const std::string script =
      plotHeader("time_vs_energy", 800, 550) + "set grid\n"
      "set xlabel 'duration T [s]'; set ylabel 'normalized energy E [s]'\nset key top right\n"
      "set title \"Time- and energy-optimal motion: ours (peak, holding limits) and the report's\"\nset offsets 0.05, 0.05, 0.05, 0.05\n"
      "plot 'time_vs_energy.dat' using 2:3:1 with labels point pt 7 ps 2 offset char 1,1 title 'time-optimal', \\\n"
      "     '' using 4:5:1 with labels point pt 9 ps 2 offset char 1,1 title 'energy-optimal'\n";
  f.outputs.push_back(drawPlot(context, folder, "time_vs_energy", script, folder / "time_vs_energy.dat"));
  linkSweep(f, context, folder, {"time_vs_energy.md", "cells.md", "results.sqlite"}, spec, "reference.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
