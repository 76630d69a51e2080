// Beyond the report: feasibility lost during operation. The report saw the
// time-optimal re-solve with a fixed catch point turn infeasible after a few
// steps and blamed the midpoint collocation's torque violations (the
// saturated motor falls behind, which violates more). Here: seeded random
// throws through the loop for each objective and both discretizations, every
// failed re-solve put down to a cause by the exact oracle
// (solvers/failure_cause.hpp), and the first loss of each run located.
#include <cmath>
#include <map>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/enum_text.hpp"
#include "catchopt/experiments/catch_study.hpp"
#include "findings.hpp"

namespace catchopt::reproduce {

namespace {

// The study of results/feasibility_in_operation (its script's seed and throws).
constexpr std::uint64_t kSeed = 21;
constexpr int kThrows = 50, kQuickThrows = 16;

struct Cell {
  PathObjective objective = PathObjective::kTime;
  Discretization scheme = Discretization::kSafe;
  int catchable = 0, lost = 0, failed = 0, solves = 0;
  std::map<std::string, int> first;  // runs by the cause of their first loss
};

std::string label(const Cell& c) {
  return std::string(toString(c.objective)) + ", " + std::string(toString(c.scheme));
}

// The cause most runs' first loss had ("none" without a loss).
std::string majority(const Cell& c) {
  std::string best = "none";
  int most = 0;
  for (const auto& [cause, runs] : c.first)
    if (runs > most) most = runs, best = cause;
  return best;
}

Cell runCell(const Context& context, const fs::path& folder, PathObjective objective, Discretization scheme) {
  CatchSimulationConfig config = context.simulationConfig("feasibility_in_operation.yaml");
  config.loop.objective = objective;
  config.loop.discretization = scheme;
  experiments::CatchStudySettings settings;
  settings.throws = context.quick() ? kQuickThrows : kThrows;
  settings.seed = kSeed;
  Cell cell;
  cell.objective = objective;
  cell.scheme = scheme;
  context.progress("feasibility_in_operation: " + label(cell));
  const experiments::CatchStudyResult study = experiments::runCatchStudy(config, settings);
  const std::string name = std::string(toString(objective)) + "_" + std::string(toString(scheme)) + ".csv";
  CheckedOutputFile csv((folder / name).string());
  experiments::writeCatchStudyCsv(study, csv.stream());
  csv.commit();
  cell.catchable = study.catchable;
  for (const auto& r : study.records) {
    if (!r.ran) continue;
    cell.solves += r.summary.solves;
    cell.failed += r.summary.failed_solves;
    if (r.summary.first_failure_cause.empty()) continue;
    ++cell.lost;
    ++cell.first[r.summary.first_failure_cause];
  }
  return cell;
}

std::string verdictRule() {
  return "agree if the time-optimal midpoint loop loses a re-solve in more runs than the energy-optimal one, its "
         "first losses are mostly torque, and the safe scheme halves its losses (the report's explanation); partly "
         "if time-optimal runs lose feasibility but one of those fails; differ if no time-optimal midpoint run loses one";
}

}  // namespace

std::vector<Finding> feasibilityInOperation(const Context& context) {
  Finding f = startFinding("feasibility_in_operation", "Beyond the report: feasibility lost during operation",
                           "\"Sometimes, with a fixed catch point, the NLP is feasible at the beginning but becomes "
                           "infeasible after a few steps. This problem often happens in time optimal control. It is "
                           "caused by torque constraints violation\" (midpoint collocation, saturated motor)");
  const fs::path folder = context.freshFolder(f.id);
  std::vector<Cell> cells;
  const std::vector<PathObjective> objectives =
      context.quick() ? std::vector<PathObjective>{PathObjective::kTime}
                      : std::vector<PathObjective>{PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy};
  for (const PathObjective objective : objectives)
    for (const Discretization scheme : {Discretization::kMidpoint, Discretization::kSafe})
      cells.push_back(runCell(context, folder, objective, scheme));

  std::string table = "| objective, discretization | catchable runs | runs with a loss | failed / solves | first loss by "
                      "cause |\n|---|---:|---:|---:|---|\n";
  for (const Cell& c : cells) {
    std::string causes;
    for (const auto& [cause, runs] : c.first) causes += (causes.empty() ? "" : ", ") + cause + " " + std::to_string(runs);
    table += "| " + label(c) + " | " + std::to_string(c.catchable) + " | " + std::to_string(c.lost) + " | " +
             std::to_string(c.failed) + " / " + std::to_string(c.solves) + " | " + (causes.empty() ? "-" : causes) +
             " |\n";
  }
  const Cell& time_mid = cells[0];
  const Cell& time_safe = cells[1];
  const Cell* energy_mid = cells.size() > 2 ? &cells[2] : nullptr;
  const bool more_than_energy = energy_mid == nullptr || time_mid.lost > energy_mid->lost;
  const bool safe_removes = 2 * time_safe.lost <= time_mid.lost;
  if (time_mid.lost == 0) {
    f.verdict = Verdict::kDiffer;
  } else {
    f.verdict = more_than_energy && majority(time_mid) == "torque" && safe_removes ? Verdict::kAgree : Verdict::kPartly;
  }
  f.ours = "time-optimal: a lost re-solve in " + std::to_string(time_mid.lost) + " of " +
           std::to_string(time_mid.catchable) + " runs with the midpoint scheme (first losses mostly " +
           majority(time_mid) + "), " + std::to_string(time_safe.lost) + " of " + std::to_string(time_safe.catchable) +
           " with the safe one" +
           (energy_mid ? "; energy-optimal midpoint: " + std::to_string(energy_mid->lost) + " of " +
                             std::to_string(energy_mid->catchable)
                       : "");
  f.rule = verdictRule();
  f.explanation =
      "Each failed re-solve's problem is re-checked by the exact reachability oracle: feasible without T <= T_catch "
      "but slower than it is \"time\", infeasible with the speed limits but not without them is \"speed\", "
      "infeasible even without them is \"torque\", feasible as posed is the backend's (\"solver\"). The loop runs "
      "as shipped (least-time fallback on, delay 1 sample, mismatched plant), the throws are the seeded random "
      "catchable ones of core/ball/throw_generator.hpp (with --report-problem: the report's torque-only problem). "
      "results/feasibility_in_operation/README.md reads the figures, with the report's problem and a matched plant "
      "beside them.";
  if (context.quick())
    f.quick_note = "--quick runs " + std::to_string(kQuickThrows) +
                   " throws, time-optimal only, instead of 50 throws for each objective.";
  f.details.push_back(table);
  f.experiments.push_back(context.experimentLink(context.experiment("feasibility_in_operation.yaml")));
  for (const Cell& c : cells) {
    const std::string name = std::string(toString(c.objective)) + "_" + std::string(toString(c.scheme)) + ".csv";
    f.outputs.push_back(context.link(name, folder / name));
  }
  return {f};
}

}  // namespace catchopt::reproduce
