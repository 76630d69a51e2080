// Feasibility on the report's ball: against the grid size N (report: N = 15
// infeasible, N = 50 feasible) and against b_init (report: 1e-6 infeasible,
// 10 feasible), decided by the exact reachability oracle on the same
// discretization, with the feasible interval K_0 of b_init.
#include <algorithm>
#include <cmath>

#include "findings.hpp"

namespace catchopt::reproduce {

namespace {
const char* const kLimitSets[] = {"peak", "holding"};
// The sweep's files each finding links to.
constexpr std::initializer_list<const char*> kSweepFiles = {"cells.md", "summary.md", "results.csv", "results.sqlite"};

/// The cell of a limit set and backend whose parameter `name` is `value`.
const SweepCell* findCell(const SweepRun& run, const std::string& limits, const std::string& solver,
                          const std::string& name, double value) {
  for (const SweepCell& cell : run.cells) {
    const double v = numberOr(cell.parameters, name);
    if (cell.parameters.value("torque_limits", "") == limits && cell.parameters.value("solver", "") == solver &&
        std::abs(v - value) <= 1e-9 * std::max(1.0, std::abs(value))) {
      return &cell;
    }
  }
  return nullptr;
}

/// "feasible", "infeasible" or "undecided" (the oracle's T_min is not certified).
std::string oracleVerdict(const SweepCell* cell) {
  if (!cell) return "missing";
  const auto found = cell->result.find("oracle_feasible");
  if (found == cell->result.end() || !found->is_boolean()) return "undecided";
  return found->get<bool>() ? "feasible" : "infeasible";
}

Verdict fromMatches(int best_matches) {
  return best_matches == 2 ? Verdict::kAgree : best_matches == 1 ? Verdict::kPartly : Verdict::kDiffer;
}

std::vector<double> valuesOf(const SweepRun& run, const std::string& name) {
  std::vector<double> values;
  for (const SweepCell& cell : run.cells) {
    const double v = numberOr(cell.parameters, name);
    if (std::isfinite(v) && std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  std::sort(values.begin(), values.end());
  return values;
}

/// Ipopt cells whose status the oracle contradicts (optimal where infeasible, or the reverse).
int contradictions(const SweepRun& run) {
  int count = 0;
  for (const SweepCell& cell : run.cells) {
    if (cell.parameters.value("solver", "") != "ipopt") continue;
    const std::string oracle = oracleVerdict(&cell);
    if ((oracle == "feasible" && cell.status == "infeasible") || (oracle == "infeasible" && cell.status == "optimal")) {
      ++count;
    }
  }
  return count;
}

// The oracle's verdict, T_min and Ipopt's energy status per value of one
// swept parameter and torque-limit set: the Markdown table, the gnuplot data
// (data_header, then per value: the value, then per set [feasible flag] and
// T_min) and the scenario's T_catch.
struct OracleTable {
  std::string table, data;
  double t_catch = std::nan("");
};

OracleTable oracleTable(const SweepRun& run, const std::string& parameter, const std::string& parameter_column,
                        const std::string& data_header, bool feasible_flags) {
  OracleTable out;
  out.data = data_header;
  out.table = "| " + parameter_column +
              " | peak: oracle | peak: T_min [s] | peak: Ipopt energy | holding: oracle | holding: T_min [s] | "
              "holding: Ipopt energy |\n|---|---|---|---|---|---|---|\n";
  for (const double value : valuesOf(run, parameter)) {
    out.table += "| " + number(value);
    out.data += number(value);
    for (const char* limits : kLimitSets) {
      const SweepCell* exact = findCell(run, limits, "reachability", parameter, value);
      const SweepCell* ipopt = findCell(run, limits, "ipopt", parameter, value);
      const double t_min = exact ? numberOr(exact->result, "oracle_min_duration_s") : std::nan("");
      if (exact) out.t_catch = numberOr(exact->result, "t_catch", out.t_catch);
      out.table += " | " + oracleVerdict(exact) + " | " + fixed(t_min, 4) + " | " + (ipopt ? ipopt->status : "-");
      if (feasible_flags) out.data += std::string(" ") + (oracleVerdict(exact) == "feasible" ? "1" : "0");
      out.data += std::string{" "} + datum(t_min);
    }
    out.table += " |\n";
    out.data += "\n";
  }
  return out;
}
}  // namespace

std::vector<Finding> feasibilityAgainstN(const Context& context) {
  Finding f = startFinding("feasibility_vs_n", "Feasibility against N for the report's ball",
                           "ball from (2, 0, 0) m at (-3.15, 0, 2.86) m/s: N = 15 (ds = 0.0625) infeasible, "
                           "N = 50 (ds = 0.020) feasible");
  const auto [folder, spec, run] =
      runFindingSweep(context, f.id, context.quick() ? "report/feasibility_n_quick.yaml" : "report/feasibility_n.yaml");
  const std::vector<double> grid = valuesOf(run, "N");
  const OracleTable oracle =
      oracleTable(run, "N", "N", "# N peak_feasible peak_T_min holding_feasible holding_T_min\n", true);
  const double t_catch = oracle.t_catch;
  int best = 0;
  std::string per_set;
  for (const char* limits : kLimitSets) {
    const std::string at15 = oracleVerdict(findCell(run, limits, "reachability", "N", 15));
    const std::string at50 = oracleVerdict(findCell(run, limits, "reachability", "N", 50));
    best = std::max(best, (at15 == "infeasible") + (at50 == "feasible"));
    per_set += std::string(per_set.empty() ? "" : "; ") + limits + " limits: N = 15 " + at15 + ", N = 50 " + at50;
  }
  int infeasible_cells = 0;
  for (const SweepCell& cell : run.cells) infeasible_cells += oracleVerdict(&cell) == "infeasible";
  f.verdict = fromMatches(best);
  f.ours = per_set + " (exact oracle; " + std::to_string(infeasible_cells) + " infeasible of " +
           std::to_string(run.cells.size()) + " cells over N = " + number(grid.front()) + " ... " + number(grid.back()) + ")";
  f.rule = "for each torque-limit set count the report's two verdicts that the exact oracle reproduces (N = 15 "
           "infeasible, N = 50 feasible); agree if a set reproduces both, partly if the best set reproduces one, "
           "differ if none";
  f.explanation = "The oracle decides the very discrete problem the NLP backends solve (torque limits through "
                  "-b_k / (2 ds) <= (tau_max - g - c b) / m, and T_min against T_catch = " + fixed(t_catch, 4) +
                  " s). On our model the report's infeasibility at N = 15 " +
                  std::string(best == 2 ? "is reproduced." : "does not appear: the report's torque limits, path and "
                  "b_init are not public, and with ours the first stage's inequality holds at every N tried.") +
                  " Ipopt's verdicts contradict the oracle in " + std::to_string(contradictions(run)) + " cells.";
  if (context.quick()) f.quick_note = "--quick tries N = 5 ... 50 (6 grids) instead of 5 ... 200 (10 grids).";
  f.details.push_back(oracle.table);
  writeText(folder / "feasibility_vs_n.dat", oracle.data);
  const std::string script =
      plotHeader("feasibility_vs_n", 900, 500) + "set grid\n"
      "set xlabel 'N (grid points)'; set ylabel 'least duration T_min [s]'\nset key bottom right\n"
      "set title 'Report ball: exact least duration against N (filled: feasible), and T_catch'\n"
      "plot 'feasibility_vs_n.dat' using 1:3 with linespoints pt 7 title 'peak limits', \\\n"
      "     '' using 1:5 with linespoints pt 5 title 'holding limits', \\\n"
      "     " + fixed(t_catch, 6) + " with lines dt 2 lw 2 title 'T_catch'\n";
  f.outputs.push_back(drawPlot(context, folder, "feasibility_vs_n", script, folder / "feasibility_vs_n.dat"));
  linkSweep(f, context, folder, kSweepFiles, spec, "report_ball.yaml");
  return {f};
}

std::vector<Finding> bInitFeasibility(const Context& context) {
  Finding f = startFinding("b_init_feasibility", "b_init and feasibility, with the exact feasible interval",
                           "report's ball: b_init = 1e-6 infeasible, b_init = 10 feasible (\"if the time constraint is "
                           "active, we should elevate it\"); a too large b_init leaves no b_2 >= 0 (an upper limit)");
  const auto [folder, spec, run] = runFindingSweep(
      context, f.id, context.quick() ? "report/b_init_feasibility_quick.yaml" : "report/b_init_feasibility.yaml");
  const std::vector<double> values = valuesOf(run, "b_init");
  const OracleTable oracle =
      oracleTable(run, "b_init", "b_init [1/s^2]", "# b_init peak_T_min holding_T_min\n", false);
  const double t_catch = oracle.t_catch;
  int best = 0;
  std::string per_set, intervals;
  std::vector<double> uppers;
  for (const char* limits : kLimitSets) {
    const std::string low = oracleVerdict(findCell(run, limits, "reachability", "b_init", 1e-6));
    const std::string ten = oracleVerdict(findCell(run, limits, "reachability", "b_init", 10));
    best = std::max(best, (low == "infeasible") + (ten == "feasible"));
    per_set += std::string(per_set.empty() ? "" : "; ") + limits + ": 1e-6 " + low + ", 10 " + ten;
    const SweepCell* any = findCell(run, limits, "reachability", "b_init", values.front());
    const double lower = any ? numberOr(any->result, "oracle_b_init_lower") : std::nan("");
    const double upper = any ? numberOr(any->result, "oracle_b_init_upper") : std::nan("");
    uppers.push_back(upper);
    intervals += std::string(intervals.empty() ? "" : ", ") + limits + " [" + number(lower) + ", " + number(upper) + "]";
  }
  f.verdict = fromMatches(best);
  f.ours = per_set + "; exact feasible interval K_0 of b_init (N = 50): " + intervals + " 1/s^2";
  f.rule = "for each torque-limit set count the report's two verdicts the exact oracle reproduces (1e-6 infeasible, "
           "10 feasible); agree if a set reproduces both, partly if the best set reproduces one, differ if none";
  f.explanation = "The report ties the infeasibility at b_init = 1e-6 to the time constraint: starting almost at rest, "
                  "the arm cannot reach the catch point in time. Here T_catch = " + fixed(t_catch, 4) +
                  " s and the least duration at b_init = 1e-6 is in the table: " +
                  std::string(best == 2 ? "above T_catch, as in the report." : "below T_catch, so the low end is "
                  "feasible on our model.") +
                  " The upper end of K_0 is the report's other mechanism (the first-stage inequality leaves no b_2 >= 0, "
                  "or a later stage cannot brake in time): every b_init above it is infeasible. Ipopt's verdicts "
                  "contradict the oracle in " + std::to_string(contradictions(run)) + " cells.";
  if (context.quick()) f.quick_note = "--quick tries 7 values of b_init (decades 1e-6 ... 1e4) instead of 14.";
  f.details.push_back(oracle.table);
  writeText(folder / "b_init_feasibility.dat", oracle.data);
  std::string script = plotHeader("b_init_feasibility", 900, 500) + "set grid\n"
                       "set logscale x\nset format x '%g'\nset xlabel 'b_init [1/s^2]'; set ylabel 'least duration T_min [s]'\n"
                       "set key bottom left\nset title 'Report ball, N = 50: exact least duration against b_init; "
                       "dotted: upper ends of K_0'\n";
  for (const double upper : uppers) {
    if (std::isfinite(upper)) {
      script += "set arrow from " + number(upper) + ", graph 0 to " + number(upper) + ", graph 1 nohead dt 3\n";
    }
  }
  script += "plot 'b_init_feasibility.dat' using 1:2 with linespoints pt 7 title 'peak limits', \\\n"
            "     '' using 1:3 with linespoints pt 5 title 'holding limits', \\\n     " +
            fixed(t_catch, 6) + " with lines dt 2 lw 2 title 'T_catch'\n";
  f.outputs.push_back(drawPlot(context, folder, "b_init_feasibility", script, folder / "b_init_feasibility.dat"));
  linkSweep(f, context, folder, kSweepFiles, spec, "report_ball.yaml");
  return {f};
}

}  // namespace catchopt::reproduce
