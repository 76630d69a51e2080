// Beyond the report: path choice against thermal energy. The report: "The
// choice of path will definitely influence the total thermal energy. It even
// influences the feasibility of the problem." Measured on the report's ball
// and 50 random throws (experiments/path_energy.yaml): the energy optimum
// (E, T) along each of the cubics, quartics, smoothing paths and waypoint
// paths through the smoothing optimum, and the best path of each throw
// against the cubic with the shipped tangent factors [0.5, 1.5].
#include <algorithm>
#include <cmath>
#include <map>

#include "reproduce_studies.hpp"

namespace catchopt::reproduce {

namespace {

// The cubic every other path is measured against: the shipped default.
const char* const kBaseline = "cubic [0.5, 1.5]";

// A short name of a `path` sweep value, and its family.
std::pair<std::string, std::string> pathLabel(const std::string& path) {
  const std::string kind = flowMapField(path, "kind");
  if (kind == "cubic" || kind == "quartic") return {kind + " " + flowMapField(path, "tangent_factors"), kind};
  const std::string weights =
      "w_g " + flowMapField(path, "weight_gravity") + ", w_a " + flowMapField(path, "weight_acceleration");
  const std::string count = flowMapField(path, "waypoint_count");
  if (!count.empty()) return {"waypoints K " + count + " (smooth " + weights + ")", "waypoints"};
  return {"smooth " + weights, kind};
}

struct PathCell {
  std::string status;
  double energy = NAN, duration = NAN, t_catch = NAN;
  double min_duration = NAN;  // the exact oracle's time optimum along the path
  bool active = false;
  bool optimal() const { return status == "optimal" && std::isfinite(energy); }
};

struct PathTable {
  std::vector<std::string> paths, throws;  // in sweep order
  std::map<std::string, std::string> family;
  std::map<std::string, std::map<std::string, PathCell>> cells;  // throw -> path -> cell
};

PathTable readCells(const SweepRun& run) {
  PathTable table;
  for (const SweepCell& cell : run.cells) {
    const auto [label, family] = pathLabel(cell.parameters.value("path", ""));
    const std::string throw_label = throwLabel(cell.parameters.value("ball", ""));
    if (std::find(table.paths.begin(), table.paths.end(), label) == table.paths.end()) table.paths.push_back(label);
    if (std::find(table.throws.begin(), table.throws.end(), throw_label) == table.throws.end()) {
      table.throws.push_back(throw_label);
    }
    table.family[label] = family;
    PathCell& out = table.cells[throw_label][label];
    out.status = cell.status;
    out.energy = numberOr(cell.result, "energy");
    out.duration = numberOr(cell.result, "duration_s");
    out.t_catch = numberOr(cell.result, "t_catch");
    out.active = cell.result.value("t_catch_active", false);
    out.min_duration = numberOr(cell.result, "oracle_min_duration_s");
  }
  return table;
}

struct BestOfThrow {
  std::string best;
  double ratio = NAN;  // E_best / E_cubic
};

// The per-path table (markdown and CSV) over every throw.
std::string perPathTable(const PathTable& table, const fs::path& csv_file, std::string& ratios_data) {
  std::string md = "| path | optimal / throws | median E / E_cubic | quartiles | better than the cubic | median E [s] | "
                   "median T [s] | T_catch active |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string csv = "path,family,throws,optimal,median_E_over_E_cubic,p25,p75,better_than_cubic,median_E_s,median_T_s,t_catch_active\n";
  ratios_data = "# path_index E_over_E_cubic throw\n";
  for (std::size_t p = 0; p < table.paths.size(); ++p) {
    const std::string& path = table.paths[p];
    std::vector<double> ratios, energies, durations;
    int optimal = 0, better = 0, active = 0;
    for (const std::string& throw_label : table.throws) {
      const auto& row = table.cells.at(throw_label);
      const auto cell = row.find(path);
      if (cell == row.end() || !cell->second.optimal()) continue;
      ++optimal;
      active += cell->second.active ? 1 : 0;
      energies.push_back(cell->second.energy);
      durations.push_back(cell->second.duration);
      const auto base = row.find(kBaseline);
      if (base == row.end() || !base->second.optimal()) continue;
      const double ratio = cell->second.energy / base->second.energy;
      ratios.push_back(ratio);
      better += ratio < 1.0 - 1e-6 ? 1 : 0;
      ratios_data += std::to_string(p) + " " + datum(ratio) + " \"" + throw_label + "\"\n";
    }
    const std::string n = std::to_string(table.throws.size());
    md += "| " + path + " | " + std::to_string(optimal) + " / " + n + " | " + fixed(median(ratios), 3) + " | " +
          fixed(percentile(ratios, 25), 3) + " .. " + fixed(percentile(ratios, 75), 3) + " | " + std::to_string(better) +
          " / " + std::to_string(ratios.size()) + " | " + fixed(median(energies), 4) + " | " + fixed(median(durations), 3) +
          " | " + std::to_string(active) + " |\n";
    csv += csvField(path) + "," + table.family.at(path) + "," + n + "," + std::to_string(optimal) + "," +
           datum(median(ratios)) + "," + datum(percentile(ratios, 25)) + "," + datum(percentile(ratios, 75)) + "," +
           std::to_string(better) + "," + datum(median(energies)) + "," + datum(median(durations)) + "," +
           std::to_string(active) + "\n";
  }
  writeText(csv_file, csv);
  return md;
}

// Each throw's best path against the cubic; CSV per throw.
std::vector<BestOfThrow> bestPaths(const PathTable& table, const fs::path& csv_file, int& rescued) {
  std::vector<BestOfThrow> best;
  std::string csv = "throw,cubic_status,cubic_E_s,cubic_T_s,best_path,best_E_s,best_T_s,E_best_over_E_cubic\n";
  rescued = 0;
  for (const std::string& throw_label : table.throws) {
    const auto& row = table.cells.at(throw_label);
    const PathCell* winner = nullptr;
    std::string winner_path;
    for (const std::string& path : table.paths) {
      const auto cell = row.find(path);
      if (cell == row.end() || !cell->second.optimal()) continue;
      if (!winner || cell->second.energy < winner->energy) {
        winner = &cell->second;
        winner_path = path;
      }
    }
    const auto base = row.find(kBaseline);
    const bool base_ok = base != row.end() && base->second.optimal();
    if (!base_ok && winner) ++rescued;
    BestOfThrow entry;
    entry.best = winner_path;
    if (base_ok && winner) entry.ratio = winner->energy / base->second.energy;
    best.push_back(entry);
    csv += csvField(throw_label) + "," + (base != row.end() ? base->second.status : "missing") + "," +
           datum(base_ok ? base->second.energy : NAN) + "," + datum(base_ok ? base->second.duration : NAN) + "," +
           csvField(winner_path) + "," + datum(winner ? winner->energy : NAN) + "," +
           datum(winner ? winner->duration : NAN) + "," + datum(entry.ratio) + "\n";
  }
  writeText(csv_file, csv);
  return best;
}

// The report's ball: every path's optimum.
std::string reportBallTable(const PathTable& table, const fs::path& data_file) {
  const std::string ball = "report's ball";
  if (!table.cells.count(ball)) return "";
  const auto& row = table.cells.at(ball);
  std::string md = "The report's ball, path by path (T_catch " +
                   fixed(row.count(kBaseline) ? row.at(kBaseline).t_catch : NAN, 3) +
                   " s):\n\n| path | status | E [s] | T [s] | E / E_cubic |\n|---|---|---:|---:|---:|\n";
  std::string data = "# index E T label\n";
  const double base = row.count(kBaseline) && row.at(kBaseline).optimal() ? row.at(kBaseline).energy : NAN;
  for (std::size_t p = 0; p < table.paths.size(); ++p) {
    const auto cell = row.find(table.paths[p]);
    if (cell == row.end()) continue;
    const PathCell& c = cell->second;
    md += "| " + table.paths[p] + " | " + c.status + " | " + fixed(c.optimal() ? c.energy : NAN, 4) + " | " +
          fixed(c.optimal() ? c.duration : NAN, 3) + " | " + fixed(c.optimal() ? c.energy / base : NAN, 3) + " |\n";
    data += std::to_string(p) + " " + datum(c.optimal() ? c.energy : NAN) + " " + datum(c.optimal() ? c.duration : NAN) +
            " \"" + table.paths[p] + "\"\n";
  }
  writeText(data_file, data);
  return md;
}

std::string plotScript(std::size_t paths) {
  return plotHeader("path_energy", 1300, 950) +
         "set multiplot layout 2,1\nset grid\nset datafile missing 'NaN'\nset xtics rotate by -35 font ',9'\n"
         "set xrange [-0.6:" + std::to_string(paths) + "-0.4]\nset bmargin 9\n"
         "set title 'Energy-optimal E along each path over the throws, against the cubic [0.5, 1.5] (1 = the cubic)'\n"
         "set ylabel 'E / E_cubic'\nset logscale y\n"
         "plot 'ratios.dat' using ($1 + 0.25 * (rand(0) - 0.5)):2 with points pt 7 ps 0.5 title 'one throw', \\\n"
         "     'per_path.dat' using 1:2:xtic(3) with points pt 9 ps 2.2 lc rgb 'black' title 'median', \\\n"
         "     1 with lines dt 2 lc rgb 'gray40' notitle\n"
         "unset logscale y\n"
         "set title \"The report's ball: energy-optimal E and T per path\"\nset ylabel 'E [s]'\nset y2label 'T [s]'\n"
         "set key outside right top\nset ytics nomirror\nset y2tics\nset style fill solid 0.6\nset boxwidth 0.6\nset yrange [0:*]\nset y2range [0:*]\n"
         "plot 'report_ball.dat' using 1:2:xtic(4) with boxes title 'E', '' using 1:3 axes x1y2 with points pt 5 ps 1.4 "
         "title 'T'\nunset multiplot\n";
}

// Per path, the median over the throws of E / E_cubic (per_path.dat).
std::string perPathMedians(const PathTable& table) {
  std::string medians = "# index median label\n";
  for (std::size_t p = 0; p < table.paths.size(); ++p) {
    std::vector<double> ratios;
    for (const std::string& throw_label : table.throws) {
      const auto& row = table.cells.at(throw_label);
      if (row.count(table.paths[p]) && row.at(table.paths[p]).optimal() && row.count(kBaseline) &&
          row.at(kBaseline).optimal()) {
        ratios.push_back(row.at(table.paths[p]).energy / row.at(kBaseline).energy);
      }
    }
    medians += std::to_string(p) + " " + datum(median(ratios)) + " \"" + table.paths[p] + "\"\n";
  }
  return medians;
}

// The report's two claims: the path moves E (the spread between the dearest
// and the cheapest path of a throw, median over the throws), and it moves
// feasibility (a throw on which one path is infeasible and another is not).
struct PathInfluence {
  double spread = 0.0;
  int feasibility_moves = 0, infeasible_cells = 0, too_slow = 0;
};

PathInfluence pathInfluence(const PathTable& table) {
  PathInfluence out;
  std::vector<double> spreads;
  for (const std::string& throw_label : table.throws) {
    double least = INFINITY, most_e = -INFINITY;
    bool infeasible = false, feasible = false;
    for (const auto& [path, cell] : table.cells.at(throw_label)) {
      infeasible = infeasible || cell.status == "infeasible";
      out.infeasible_cells += cell.status == "infeasible" ? 1 : 0;
      out.too_slow += cell.status == "infeasible" && cell.min_duration > cell.t_catch ? 1 : 0;
      feasible = feasible || cell.optimal();
      if (!cell.optimal()) continue;
      least = std::min(least, cell.energy);
      most_e = std::max(most_e, cell.energy);
    }
    if (std::isfinite(least)) spreads.push_back(most_e / least - 1.0);
    out.feasibility_moves += infeasible && feasible ? 1 : 0;
  }
  out.spread = median(spreads);
  return out;
}

}  // namespace

std::vector<Finding> pathEnergy(const Context& context) {
  Finding f = startFinding("path_energy", "Beyond the report: the choice of path against thermal energy",
                           "\"The choice of path will definitely influence the total thermal energy. It even influences "
                           "the feasibility of the problem\" (no figures)");
  const auto [folder, spec, run] =
      runFindingSweep(context, f.id, context.quick() ? "report/path_energy_quick.yaml" : "path_energy.yaml");
  const PathTable table = readCells(run);
  if (table.throws.empty() || std::find(table.paths.begin(), table.paths.end(), kBaseline) == table.paths.end()) {
    throw std::runtime_error(spec.string() + ": expected the cubic [0.5, 1.5] among the paths");
  }
  std::string ratios_data;
  const std::string per_path = perPathTable(table, folder / "per_path.csv", ratios_data);
  writeText(folder / "ratios.dat", ratios_data);
  writeText(folder / "per_path.dat", perPathMedians(table));
  int rescued = 0;
  const std::vector<BestOfThrow> best = bestPaths(table, folder / "per_throw.csv", rescued);
  const std::string ball_table = reportBallTable(table, folder / "report_ball.dat");

  std::vector<double> ratios;
  std::map<std::string, int> wins, family_wins;
  for (const BestOfThrow& b : best) {
    if (std::isfinite(b.ratio)) ratios.push_back(b.ratio);
    if (!b.best.empty()) {
      ++wins[b.best];
      ++family_wins[table.family.at(b.best)];
    }
  }
  if (ratios.empty()) throw std::runtime_error("no throw with an optimal cubic and another optimal path");
  std::string family_text;
  for (const auto& [family, count] : family_wins) {
    family_text += (family_text.empty() ? "" : ", ") + family + " " + std::to_string(count);
  }
  const auto most = std::max_element(wins.begin(), wins.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const double med = median(ratios);
  const std::string n = std::to_string(table.throws.size());
  const PathInfluence influence = pathInfluence(table);
  const double spread = influence.spread;
  const int feasibility_moves = influence.feasibility_moves, infeasible_cells = influence.infeasible_cells,
            too_slow = influence.too_slow;
  const bool energy_moves = spread > 0.05;
  f.ours = "over " + n + " throws the dearest path needs " + fixed(100.0 * spread, 0) +
           " % more energy than the cheapest (median); on " + std::to_string(feasibility_moves) +
           " throws some paths are infeasible and others feasible (" + std::to_string(infeasible_cells) +
           " infeasible cells, " + std::to_string(too_slow) + " of them slower than T_catch even time-optimally); the best of " + std::to_string(table.paths.size()) + " paths against the cubic [0.5, 1.5]: E_best / E_cubic " +
           fixed(med, 3) + " (median; quartiles " + fixed(percentile(ratios, 25), 3) + " .. " +
           fixed(percentile(ratios, 75), 3) + ", range " + fixed(percentile(ratios, 0), 3) + " .. " +
           fixed(percentile(ratios, 100), 3) + "); best path by family: " + family_text + "; most often " + most->first +
           " (" + std::to_string(most->second) + "); " + std::to_string(rescued) +
           " throws infeasible on the cubic but feasible on another path";
  f.verdict = energy_moves && feasibility_moves > 0 ? Verdict::kAgree
                                                    : (energy_moves || feasibility_moves > 0 ? Verdict::kPartly : Verdict::kDiffer);
  f.rule = "the path influences E if the dearest path of a throw needs more than 5 % more energy than its cheapest "
           "(median over the throws), and feasibility if on some throw one path is infeasible and another feasible; "
           "agree if both, partly if one, differ if neither";
  f.explanation =
      "Each cell is the energy-optimal problem (conic backend, N = 50, verified; the toolkit's defaults: speed limits, "
      "torque limits on the whole motion, viscous friction, rotor inertia) along one fixed joint path from rest at q = 0 "
      "to the throw's catch configuration, with T <= the ball's flight time. Along the smoothing paths E grows with "
      "the gravity weight w_g, and so does T, which reaches T_catch more often (the per-path table): the heuristic "
      "lowers the holding torque at its points, not the energy of the timed motion along them; "
      "and along the largest weights the arm cannot reach the catch in time on some throws (infeasible: the exact "
      "oracle's shortest duration exceeds T_catch). The cubics, the quartics "
      "and the smoothing paths of the smallest w_g lie close together (the per-path table). The best path is the best among the paths tried, not a path optimum: the report's "
      "question whether a path prevails over the others is answered for these families only.";
  if (context.quick()) {
    f.quick_note = "--quick runs the report's ball and 2 random throws on 5 paths (experiments/report/path_energy_quick.yaml) "
                   "instead of 51 throws on 17 paths.";
  }
  f.details.push_back(per_path);
  if (!ball_table.empty()) f.details.push_back(ball_table);
  f.outputs.push_back(drawPlot(context, folder, "path_energy", plotScript(table.paths.size()), folder / "ratios.dat"));
  linkSweep(f, context, folder, {"per_path.csv", "per_throw.csv", "cells.md", "results.csv", "results.sqlite"}, spec,
            "path_energy.yaml");
  writeStudyReadme(context, f, folder,
                   "The energy-optimal E and T along " + std::to_string(table.paths.size()) + " joint paths on " + n +
                       " throws (the report's ball and seeded random throws), and each throw's best path against the cubic.",
                   {"experiments/path_energy.yaml"},
                   {"path_energy.png", "per_path.csv", "per_throw.csv", "cells.md", "results.csv", "results.sqlite"});
  return {f};
}

}  // namespace catchopt::reproduce
