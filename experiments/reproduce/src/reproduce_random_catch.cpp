// The time constraint's activity over random catch points: the report's
// batch of 100 random catch points, in which T <= T_catch was "usually
// inactive" for the energy optimum.
#include <cmath>
#include <map>

#include "findings.hpp"

namespace catchopt::reproduce {

std::vector<Finding> timeConstraintActivity(const Context& context) {
  Finding f = startFinding("time_constraint_activity", "The time constraint's activity over random catch points",
                           "\"From a batch test using 100 random catch point, the time constraint is usually inactive\" "
                           "(a slow trajectory is not necessarily the cheapest)");
  const auto [folder, spec, run] = runFindingSweep(
      context, f.id, context.quick() ? "report/random_catch_points_quick.yaml" : "random_catch_points.yaml");

  struct Count {
    int solved = 0, active = 0, other = 0;
    std::vector<double> fraction;  // T / T_catch of the energy optimum
    std::string active_seeds;
  };
  std::map<std::string, Count> counts;
  std::string data = "# seed torque_limits T_over_T_catch energy\n";
  for (const SweepCell& cell : run.cells) {
    if (cell.parameters.value("objective", "") != "energy") continue;
    const std::string limits = cell.parameters.value("torque_limits", "");
    Count& count = counts[limits];
    if (cell.status != "optimal") {
      ++count.other;
      continue;
    }
    ++count.solved;
    const double t = numberOr(cell.result, "duration_s"), t_catch = numberOr(cell.result, "t_catch");
    count.fraction.push_back(t / t_catch);
    const int seed = static_cast<int>(numberOr(cell.parameters, "ball.random_seed", 0));
    if (cell.result.value("t_catch_active", false)) {
      ++count.active;
      count.active_seeds += (count.active_seeds.empty() ? "" : ", ") + std::to_string(seed);
    }
    data += std::to_string(seed) + " " + limits + " " + datum(t / t_catch) + " " + datum(numberOr(cell.result, "energy")) + "\n";
  }
  if (counts.empty()) throw std::runtime_error("no energy-optimal cell in " + spec.string());
  bool usually_inactive = true, all_solved = true;
  std::string table = "| torque limits | throws solved | T_catch active | median T / T_catch | active seeds | not optimal |\n"
                      "|---|---|---|---|---|---|\n";
  std::string ours;
  for (const auto& [limits, count] : counts) {
    usually_inactive = usually_inactive && count.solved > 0 && 2 * count.active < count.solved;
    all_solved = all_solved && count.other == 0;
    table += "| " + limits + " | " + std::to_string(count.solved) + " | " + std::to_string(count.active) + " | " +
             fixed(median(count.fraction), 3) + " | " + (count.active_seeds.empty() ? "none" : count.active_seeds) + " | " +
             std::to_string(count.other) + " |\n";
    ours += (ours.empty() ? "" : "; ") + limits + " limits: active in " + std::to_string(count.active) + " of " +
            std::to_string(count.solved) + " throws (median T / T_catch " + fixed(median(count.fraction), 2) + ")";
  }
  f.verdict = usually_inactive ? Verdict::kAgree : Verdict::kDiffer;
  f.ours = ours;
  f.rule = "\"usually inactive\" = active (T >= (1 - 1e-4) T_catch) in fewer than half of the solved throws; agree if "
           "so for every torque-limit set, else differ";
  f.explanation = "Each throw is a seeded random catchable ball (experiments/random_catch.yaml): catch point by the "
                  "report's heuristic, q_catch by the inverse kinematics, T_catch the flight time, energy-optimal by "
                  "Ipopt, verified. The energy optimum finishes well before T_catch because a slower motion pays the "
                  "gravity and Coulomb-friction torques for longer, which is the report's explanation." +
                  std::string(all_solved ? "" : " Some throws did not end optimal (last column); they are left out of the counts.");
  if (context.quick()) f.quick_note = "--quick solves the first 30 of the 100 seeded throws, energy-optimal only.";
  f.details.push_back(table);
  writeText(folder / "activity.dat", data);
  const std::string script =
      plotHeader("time_constraint_activity", 900, 500) + "set grid\n"
      "set xlabel 'throw (random seed)'; set ylabel 'energy-optimal T / T_catch'\nset yrange [0:1.1]\n"
      "set title 'Energy optimum: share of T_catch used per random throw (1 = constraint active)'\n"
      "plot 'activity.dat' using 1:(strcol(2) eq 'peak' ? $3 : NaN) with points pt 7 title 'peak limits', \\\n"
      "     '' using 1:(strcol(2) eq 'holding' ? $3 : NaN) with points pt 5 title 'holding limits', \\\n"
      "     1 with lines dt 2 notitle\n";
  f.outputs.push_back(drawPlot(context, folder, "time_constraint_activity", script, folder / "activity.dat"));
  linkSweep(f, context, folder, {"cells.md", "summary.md", "results.sqlite"}, spec, "random_catch.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
