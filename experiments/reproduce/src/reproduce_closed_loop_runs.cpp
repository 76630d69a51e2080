#include "reproduce_closed_loop_runs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::reproduce {

std::vector<ClosedLoopRunSpec> closedLoopRunSpecs(bool quick) {
  std::vector<ClosedLoopRunSpec> runs;
  runs.push_back({"n15_ts4", "closed_loop.yaml", 15, 0.004, -1.0, "", "", "N = 15, Ts = 4 ms (b_init from the state)"});
  runs.push_back({"n30_ts4", "closed_loop.yaml", 30, 0.004, -1.0, "", "", "N = 30, Ts = 4 ms: a finer grid"});
  runs.push_back({"n15_ts1", "closed_loop.yaml", 15, 0.001, -1.0, "", "", "N = 15, Ts = 1 ms: a shorter sample"});
  runs.push_back({"n30_ts1", "closed_loop.yaml", 30, 0.001, -1.0, "", "", "N = 30, Ts = 1 ms: both (a 1 kHz loop)"});
  runs.push_back({"binit_2.5", "closed_loop.yaml", 15, 0.004, 2.5, "", "", "first solve with b_init = 2.5"});
  runs.push_back({"binit_3", "closed_loop.yaml", 15, 0.004, 3.0, "", "", "first solve with b_init = 3"});
  runs.push_back({"moving", "closed_loop_moving.yaml", 0, 0.0, -1.0, "", "", "catch point from the noisy ball estimate"});
  runs.push_back({"time_optimal", "closed_loop.yaml", 0, 0.0, -1.0, "reachability", "time",
                  "time-optimal loop, exact reachability backend"});
  if (!quick) {
    // The other backends in the same loop (the file names reduced), for
    // the solve-time table.
    runs.push_back({"backend_conic", "closed_loop.yaml", 0, 0.0, -1.0, "conic", "",
                    "energy-optimal loop, conic (second-order cone interior point)"});
    runs.push_back({"backend_ipm", "closed_loop.yaml", 0, 0.0, -1.0, "ipm", "", "energy-optimal loop, ipm"});
    runs.push_back({"backend_ipopt", "closed_loop.yaml", 0, 0.0, -1.0, "ipopt", "", "energy-optimal loop, Ipopt"});
    runs.push_back({"backend_ceres", "closed_loop.yaml", 0, 0.0, -1.0, "ceres", "", "energy-optimal loop, Ceres"});
    runs.push_back({"backend_nlopt", "closed_loop.yaml", 0, 0.0, -1.0, "nlopt", "", "energy-optimal loop, NLopt (SLSQP)"});
  }
  return runs;
}

namespace {
// |qd5 error| is the report's figure ("velocity error of the 5th joint").
constexpr int kJoint5 = 4;
}  // namespace

std::string runClosedLoopJob(const Context& context, const ClosedLoopRunSpec& spec, const fs::path& folder) {
  CatchSimulationConfig config = context.simulationConfig(spec.config);
  if (spec.num_points != 0) config.loop.num_points = spec.num_points;
  if (spec.sample_time != 0.0) config.loop.sample_time = spec.sample_time;
  if (!spec.solver.empty()) {
    config.solver = spec.solver;
    config.solver_options.clear();  // the file's options belong to its own solver
  }
  if (!spec.objective.empty()) {
    const auto objective = pathObjectiveFromString(spec.objective);
    if (!objective) throw InputError("closed-loop run " + spec.name + ": unknown objective " + spec.objective);
    config.loop.objective = *objective;
  }
  if (spec.first_b_init >= 0.0) config.loop.first_b_init = spec.first_b_init;
  std::string error;
  if (!config.loop.IsValid(&error)) throw InputError("closed-loop run " + spec.name + ": " + error);

  const ClosedLoopResult result = simulateCatch(config);
  const fs::path dir = folder / spec.name;
  fs::create_directories(dir);
  {
    CheckedOutputFile csv((dir / "closed_loop.csv").string());
    writeClosedLoopCsv(result, csv.stream());
    csv.commit();
  }
  writeText(dir / "summary.json", closedLoopSummaryJson(result.summary) + "\n");

  nlohmann::json out = nlohmann::json::parse(closedLoopSummaryJson(result.summary, -1));
  out["run"] = spec.name;
  out["solver"] = config.solver;
  out["objective"] = std::string(toString(config.loop.objective));
  out["N"] = config.loop.num_points;
  out["sample_time"] = config.loop.sample_time;
  out["catch_radius"] = config.loop.catch_radius;
  out["rest_speed"] = config.loop.rest_speed;
  out["first_b_init"] = config.loop.first_b_init ? nlohmann::json(*config.loop.first_b_init) : nlohmann::json();

  double track_sum = 0.0, track_max = 0.0, overall_max = 0.0;
  int track_count = 0;
  double termination_start = std::nan("");
  std::vector<double> solve_ms, solve_cpu_ms;
  int within_ts = 0;
  for (const ClosedLoopSample& sample : result.samples) {
    const double error5 = sample.qd_error.size() > kJoint5 ? std::abs(sample.qd_error(kJoint5)) : 0.0;
    overall_max = std::max(overall_max, error5);
    if (sample.mode == "track") {
      track_sum += error5 * error5;
      track_max = std::max(track_max, error5);
      ++track_count;
    }
    if (sample.mode == "terminate" && std::isnan(termination_start)) termination_start = sample.t;
    if (sample.solve_ms > 0.0) {
      solve_ms.push_back(sample.solve_ms);
      solve_cpu_ms.push_back(sample.solve_cpu_ms);
      if (sample.solve_ms <= 1e3 * config.loop.sample_time) ++within_ts;
    }
  }
  // The first step's error is that of the first computed command: with an
  // actuation delay of d samples the drives hold q_init for the first d
  // samples (closed_loop.hpp), so the first command acts in sample d.
  const std::size_t first_commanded = std::min<std::size_t>(
      static_cast<std::size_t>(config.loop.actuation_delay_samples), result.samples.size() - 1);
  const auto& first = result.samples[first_commanded];
  out["first_commanded_sample"] = static_cast<int>(first_commanded);
  out["first_qd_err5"] = first.qd_error.size() > kJoint5 ? std::abs(first.qd_error(kJoint5)) : 0.0;
  out["track_rms_qd_err5"] = track_count > 0 ? std::sqrt(track_sum / track_count) : 0.0;
  out["track_max_qd_err5"] = track_max;
  out["track_samples"] = track_count;
  out["max_qd_err5"] = overall_max;
  out["termination_start_s"] = std::isfinite(termination_start) ? nlohmann::json(termination_start) : nlohmann::json();
  out["solve_ms_median"] = median(solve_ms);
  out["solve_ms_p99"] = percentile(solve_ms, 99.0);
  out["solve_ms_max"] = percentile(solve_ms, 100.0);
  out["solve_cpu_ms_median"] = median(solve_cpu_ms);
  out["solve_cpu_ms_p99"] = percentile(solve_cpu_ms, 99.0);
  out["solve_cpu_ms_max"] = percentile(solve_cpu_ms, 100.0);
  out["solves_timed"] = static_cast<int>(solve_ms.size());
  out["solves_within_ts"] = within_ts;
  out["status"] = result.summary.failed_solves == 0 ? "optimal" : "failed_solves";
  return out.dump();
}

}  // namespace catchopt::reproduce
