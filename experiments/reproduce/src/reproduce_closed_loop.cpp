// The closed-loop findings: tracking error against N and Ts, the first-step
// error against b_init (2.5 against 3), a changing catch point, and (beyond
// the report) the per-step solve times against the 4 ms budget. They share
// one set of runs (reproduce_closed_loop_runs.cpp).
#include <map>

#include "catchopt/core/error.hpp"
#include "findings.hpp"
#include "reproduce_closed_loop_runs.hpp"

namespace catchopt::reproduce {

namespace {

using Runs = std::map<std::string, nlohmann::json>;

const nlohmann::json& runOf(const Runs& runs, const std::string& name) {
  const auto found = runs.find(name);
  if (found == runs.end()) throw std::runtime_error("closed-loop run " + name + " is missing");
  if (found->second.value("status", "") == "solver_error") {
    throw std::runtime_error("closed-loop run " + name + " failed: " + found->second.value("message", "?"));
  }
  return found->second;
}

std::string csvOf(const std::string& run) { return "'" + run + "/closed_loop.csv'"; }

Finding trackingError(const Context& context, const Runs& runs, const fs::path& folder,
                      const std::vector<Link>& experiments) {
  Finding f = startFinding("tracking_error", "Tracking error against N and Ts",
                           "\"A refined grid results in smaller tracking error\" (N = 30 against N = 15 at Ts = 4 ms) "
                           "and a smaller sample period reduces the error (Ts = 1 ms against 4 ms), joint 5's "
                           "velocity error; a large error at the start and a growing one at the end.");
  const std::string short_ts = "n15_ts1";
  const auto& base = runOf(runs, "n15_ts4");
  const auto& fine = runOf(runs, "n30_ts4");
  const auto& fast = runOf(runs, short_ts);
  const auto& both = runOf(runs, "n30_ts1");
  const double e_base = numberOr(base, "track_rms_qd_err5"), e_fine = numberOr(fine, "track_rms_qd_err5"),
               e_fast = numberOr(fast, "track_rms_qd_err5");
  // A change of less than 5 % of the RMS error is within what a different
  // noise seed or plant mismatch moves it by: not counted as lowering it.
  constexpr double kMeaningfulDecrease = 0.05;
  const bool grid_helps = e_fine < (1.0 - kMeaningfulDecrease) * e_base,
             sample_helps = e_fast < (1.0 - kMeaningfulDecrease) * e_base;
  f.verdict = grid_helps && sample_helps ? Verdict::kAgree
              : grid_helps || sample_helps ? Verdict::kPartly
                                           : Verdict::kDiffer;
  const std::string ts_text = "Ts = 1 ms";
  f.ours = "RMS joint-5 velocity error while tracking: " + fixed(e_base, 3) + " rad/s (N = 15, Ts = 4 ms), " +
           fixed(e_fine, 3) + " (N = 30), " + fixed(e_fast, 3) + " (" + ts_text + "), " +
           fixed(numberOr(both, "track_rms_qd_err5"), 3) + " (N = 30, " + ts_text + ")";
  f.rule = "agree if both the finer grid and the shorter sample lower the RMS of |qd5(t + Ts) - qd_ref5| over the "
           "tracking samples (before the termination operation) by at least 5 %, partly if one does, differ if neither";
  auto change = [&](double e) { return fixed(100.0 * (e / e_base - 1.0), 1) + " %"; };
  // Where is each run's largest error: in the termination phase (the whole
  // run's maximum above the tracking maximum) or while tracking?
  int end_peaks = 0;
  for (const auto* run : {&base, &fine, &fast})
    end_peaks += numberOr(*run, "max_qd_err5") > numberOr(*run, "track_max_qd_err5") ? 1 : 0;
  const std::string peaks_text =
      end_peaks == 3 ? "the largest error of every run is in that blind final phase"
      : end_peaks == 0 ? "the largest error of every run is while tracking, not in the final phase"
                       : "the largest error is in that blind final phase in " + std::to_string(end_peaks) + " of the 3 runs";
  f.explanation = std::string(grid_helps ? "The finer grid lowers the tracking error" : "The finer grid does not lower the tracking error") +
                  " (" + change(e_fine) + "); " + (sample_helps ? "the shorter sample lowers it" : "the shorter sample does not lower it") +
                  " (" + change(e_fast) + ")" +
                  ". The termination operation starts at t = " + fixed(numberOr(fine, "termination_start_s"), 3) +
                  " s for N = 30 against " + fixed(numberOr(base, "termination_start_s"), 3) +
                  " s for N = 15 (with more points the first interval drops below the termination threshold sooner); " +
                  peaks_text + " (whole-run maxima " + fixed(numberOr(base, "max_qd_err5"), 2) + ", " +
                  fixed(numberOr(fine, "max_qd_err5"), 2) + ", " + fixed(numberOr(fast, "max_qd_err5"), 2) +
                  " rad/s), the report's growing end part.";
  std::string table = "| run | N | Ts [ms] | RMS error, tracking [rad/s] | max error, tracking | max error, whole run | "
                      "termination from [s] | caught | position error at T_catch [mm] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* run : {&base, &fine, &fast, &both}) {
    table += "| " + run->value("run", "") + " | " + std::to_string(run->value("N", 0)) + " | " +
             fixed(1e3 * numberOr(*run, "sample_time"), 0) + " | " + fixed(numberOr(*run, "track_rms_qd_err5"), 3) +
             " | " + fixed(numberOr(*run, "track_max_qd_err5"), 3) + " | " + fixed(numberOr(*run, "max_qd_err5"), 3) +
             " | " + fixed(numberOr(*run, "termination_start_s"), 3) + " | " + (run->value("caught", false) ? "yes" : "no") +
             " | " + fixed(1e3 * numberOr(*run, "catch_position_error_m"), 1) + " |\n";
  }
  f.details.push_back(table);
  const std::string script =
      plotHeader("tracking_error", 1000, 500) + "set datafile separator ','\n"
      "set key autotitle columnhead bottom left\nset xlabel 't [s]'; set ylabel 'joint 5 velocity error [rad/s]'\n"
      "set title 'Tracking error of joint 5, qd5(t + Ts) - qd_ref5'\nset grid\n"
      "plot " + csvOf("n15_ts4") + " using 't':'qd_err5' with lines lw 1.5 title 'N = 15, Ts = 4 ms', \\\n     " +
      csvOf("n30_ts4") + " using 't':'qd_err5' with lines lw 1.5 title 'N = 30, Ts = 4 ms', \\\n     " + csvOf(short_ts) +
      " using 't':'qd_err5' with lines lw 1.5 lc rgb 'black' title 'N = 15, " + ts_text + "', \\\n     " +
      csvOf("n30_ts1") + " using 't':'qd_err5' with lines lw 1.5 title 'N = 30, " + ts_text + "'\n";
  f.outputs.push_back(drawPlot(context, folder, "tracking_error", script, folder / "n15_ts4" / "closed_loop.csv"));
  for (const std::string& run : {std::string("n15_ts4"), std::string("n30_ts4"), short_ts, std::string("n30_ts1")}) {
    f.outputs.push_back(context.link(run + "/closed_loop.csv", folder / run / "closed_loop.csv"));
  }
  f.experiments = experiments;
  return f;
}

Finding firstStepError(const Context& context, const Runs& runs, const fs::path& folder,
                       const std::vector<Link>& experiments) {
  Finding f = startFinding("b_init_tracking", "First-step tracking error against b_init (2.5 against 3)",
                           "b_init has a strong influence on the large error at the first step; with b_opt(2) about 2, "
                           "b_init = 2.5 gives a smaller error than b_init = 3.");
  const auto& state = runOf(runs, "n15_ts4");
  const auto& low = runOf(runs, "binit_2.5");
  const auto& high = runOf(runs, "binit_3");
  const double e0 = numberOr(state, "first_qd_err5"), e25 = numberOr(low, "first_qd_err5"),
               e3 = numberOr(high, "first_qd_err5");
  f.verdict = e25 < e3 ? Verdict::kAgree : Verdict::kDiffer;
  f.ours = "first-sample |qd5 error|: " + fixed(e25, 3) + " rad/s (b_init = 2.5), " + fixed(e3, 3) + " (3), " +
           fixed(e0, 3) + " (b_init from the state, 0)";
  f.rule = "agree if the first-sample joint-5 velocity error is smaller with b_init = 2.5 than with 3, else differ";
  f.explanation = "Our arm starts at rest, so any b_init > 0 makes the first feed-forward torque assume a path speed the "
                  "arm does not have: the error is " + std::string(e0 < std::min(e25, e3) ? "smallest" : "not smallest") +
                  " with the state's own b_init = 0 (" + fixed(e0, 3) + " rad/s). Between 2.5 and 3 the difference is " +
                  fixed(e3 - e25, 4) + " rad/s. From the second solve on b_init comes from the measured state, so only "
                  "the first samples differ. The first sample is the first the first computed command acts on (sample " +
                  std::to_string(state.value("first_commanded_sample", 0)) +
                  ": before it, the actuation delay, the drives hold q_init).";
  std::string table = "| first solve's b_init | first-sample error [rad/s] | max error, tracking [rad/s] | energy [s] |\n|---|---|---|---|\n";
  for (const auto* run : {&state, &low, &high}) {
    const auto& b = (*run)["first_b_init"];
    table += "| " + (b.is_number() ? number(b.get<double>()) : std::string("from the state (0)")) + " | " +
             fixed(numberOr(*run, "first_qd_err5"), 3) + " | " + fixed(numberOr(*run, "track_max_qd_err5"), 3) + " | " +
             fixed(numberOr(*run, "energy"), 4) + " |\n";
  }
  f.details.push_back(table);
  const std::string script =
      plotHeader("b_init_first_steps", 1000, 500) + "set datafile separator ','\n"
      "set xrange [0:0.06]\nset xlabel 't [s]'; set ylabel 'joint 5 velocity error [rad/s]'\n"
      "set title 'First steps: joint 5 velocity error against the first solve b_init'\nset grid\n"
      "plot " + csvOf("n15_ts4") + " using 't':'qd_err5' with linespoints title 'b_init from the state (0)', \\\n     " +
      csvOf("binit_2.5") + " using 't':'qd_err5' with linespoints title 'b_init = 2.5', \\\n     " + csvOf("binit_3") +
      " using 't':'qd_err5' with linespoints title 'b_init = 3'\n";
  f.outputs.push_back(drawPlot(context, folder, "b_init_first_steps", script, folder / "binit_2.5" / "closed_loop.csv"));
  for (const char* run : {"binit_2.5", "binit_3"}) {
    f.outputs.push_back(context.link(std::string(run) + "/closed_loop.csv", folder / run / "closed_loop.csv"));
  }
  f.experiments = experiments;
  return f;
}

Finding movingCatchPoint(const Context& context, const Runs& runs, const fs::path& folder) {
  Finding f = startFinding("moving_catch_point", "A changing catch point tracked",
                           "\"The proposed scheme could track a changing catch point\" (the path regenerated as a "
                           "quartic from s_now when the estimate moves).");
  const auto& run = runOf(runs, "moving");
  const int regenerations = run.value("regenerations", 0);
  const double error_m = numberOr(run, "catch_position_error_m");
  const double radius_m = numberOr(run, "catch_radius");
  const bool reached = error_m <= radius_m;
  f.verdict = regenerations >= 1 && reached ? Verdict::kAgree : regenerations >= 1 ? Verdict::kPartly : Verdict::kDiffer;
  f.ours = std::to_string(regenerations) + " path regenerations; tool " + fixed(1e3 * error_m, 1) +
           " mm from the true ball at T_catch = " + fixed(numberOr(run, "t_catch"), 4) + " s, moving at " +
           fixed(numberOr(run, "catch_velocity_error"), 3) + " m/s; " + std::to_string(run.value("failed_solves", 0)) +
           " failed of " + std::to_string(run.value("solves", 0)) + " solves";
  f.rule = "agree if the catch point moved (at least one regeneration) and the tool ends within the config's "
           "catch radius (" + fixed(1e3 * radius_m, 0) + " mm) of the true ball at its arrival; partly if it moved but the tool ends farther; "
           "differ if it never moved";
  const double rest_speed = numberOr(run, "rest_speed");
  const bool slow_enough = numberOr(run, "catch_velocity_error") <= rest_speed;
  f.explanation = "100 Hz camera with 5 mm noise; the catch point is re-planned at every frame and the path regenerated "
                  "from s_now when it moves by more than the config's tolerance. " +
                  std::string(run.value("caught", false)
                                  ? "The run also meets the speed criterion (\"caught\")."
                                  : "\"caught\" also asks for a tool speed below " + fixed(rest_speed, 2) +
                                        " m/s at arrival, which this run " + (slow_enough ? "meets." : "misses."));
  const std::string script =
      plotHeader("moving_catch_point", 1000, 750) + "set datafile separator ','\n"
      "set grid\nset multiplot layout 2,1\nset xlabel 't [s]'; set ylabel 'q [rad]'\n"
      "set title 'Moving catch point: q (solid) and q_ref (dashed)'\n"
      "plot for [j=1:6] 'moving/closed_loop.csv' using 't':sprintf('q%d', j) with lines lc j title sprintf('q%d', j), \\\n"
      "     for [j=1:6] 'moving/closed_loop.csv' using 't':sprintf('q_ref%d', j) with lines dt 2 lc j notitle\n"
      "set ylabel 's'\nset title 's_now; each reset to 0 is a path regeneration'\n"
      "plot 'moving/closed_loop.csv' using 't':'s_now' with lines title 's_now', \\\n"
      "     'moving/closed_loop.csv' using 't':'s_estimated' with lines dt 2 title 's estimated'\nunset multiplot\n";
  f.outputs.push_back(drawPlot(context, folder, "moving_catch_point", script, folder / "moving" / "closed_loop.csv"));
  f.outputs.push_back(context.link("moving/closed_loop.csv", folder / "moving" / "closed_loop.csv"));
  f.outputs.push_back(context.link("moving/summary.json", folder / "moving" / "summary.json"));
  f.experiments = {context.link("experiments/closed_loop_moving.yaml", context.experiment("closed_loop_moving.yaml"))};
  return f;
}

Finding solveTimes(const Context& context, const Runs& runs, const fs::path& folder,
                   const std::vector<Link>& experiments) {
  Finding f = startFinding("closed_loop_timing", "Beyond the report: the closed loop's solve times against the 4 ms budget",
                           "\"The proposed method is still too slow for real-time applications\" (250 Hz: one solve per "
                           "4 ms sample).");
  std::string table = "| run | backend | objective | N | Ts [ms] | solves | CPU median [ms] | CPU p99 [ms] | CPU max [ms] | "
                      "wall median [ms] | wall p99 [ms] | within Ts (wall) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool energy_real_time = false;
  // Per backend, its fastest energy-optimal run (the lowest CPU median): the
  // best case each backend reached in this loop.
  std::map<std::string, std::pair<double, double>> best;  // backend -> (CPU median, CPU p99)
  for (const auto& [name, run] : runs) {
    if (run.value("status", "") == "solver_error") continue;
    const double ts_ms = 1e3 * numberOr(run, "sample_time");
    const double p99 = numberOr(run, "solve_cpu_ms_p99");
    table += "| " + name + " | " + run.value("solver", "") + " | " + run.value("objective", "") + " | " +
             std::to_string(run.value("N", 0)) + " | " + fixed(ts_ms, 0) + " | " + std::to_string(run.value("solves_timed", 0)) +
             " | " + fixed(numberOr(run, "solve_cpu_ms_median"), 2) + " | " + fixed(p99, 2) + " | " +
             fixed(numberOr(run, "solve_cpu_ms_max"), 2) + " | " + fixed(numberOr(run, "solve_ms_median"), 2) + " | " +
             fixed(numberOr(run, "solve_ms_p99"), 2) + " | " + std::to_string(run.value("solves_within_ts", 0)) + " |\n";
    if (run.value("objective", "") == "time") continue;
    if (p99 <= ts_ms) energy_real_time = true;
    const double run_median = numberOr(run, "solve_cpu_ms_median");
    const auto found = best.find(run.value("solver", ""));
    if (found == best.end() || run_median < found->second.first) best[run.value("solver", "")] = {run_median, p99};
  }
  if (best.empty()) throw std::runtime_error("no energy-optimal closed-loop run to time");
  const auto& time_run = runOf(runs, "time_optimal");
  f.verdict = energy_real_time ? Verdict::kDiffer : Verdict::kAgree;
  std::string per_backend;
  for (const auto& [backend, figures] : best) {
    per_backend += (per_backend.empty() ? "" : ", ") + backend + " " + fixed(figures.first, 2) + " ms (p99 " +
                   fixed(figures.second, 2) + ")";
  }
  f.ours = "energy-optimal, median CPU time per solve in each backend's fastest run: " + per_backend +
           "; time-optimal (" + time_run.value("solver", "") + "): median " +
           fixed(numberOr(time_run, "solve_cpu_ms_median"), 3) + " ms";
  f.rule = "agree (too slow, as the report says) if, in every energy-optimal run, the 99th percentile of the per-step "
           "solve time (build + solve, CPU time of the process) exceeds the sample time Ts; differ (real time) if one "
           "run stays within Ts";
  f.explanation = std::string("CPU times of the process, read from each run's per-sample solve_cpu_ms (closed_loop.csv); "
                  "the wall times beside them also count the time other programs held the core and rise with the "
                  "machine's load (see the load average in the header). The backend of each run is the one its "
                  "config names (solver: in the YAML), not fixed here. The time-optimal run (") + time_run.value("solver", "") +
                  ") " + (numberOr(time_run, "solve_cpu_ms_p99") <= 1e3 * numberOr(time_run, "sample_time") ? "keeps" : "does not keep") +
                  " within the budget; " + (energy_real_time ? "so does at least one energy-optimal run: the scheme the report "
                                                               "found too slow keeps up with 250 Hz here."
                                                             : "no energy-optimal run does, on this machine.");
  if (context.quick()) f.quick_note = "--quick leaves out the energy-optimal runs with Ipopt, Ceres and NLopt (the full run has them).";
  f.details.push_back(table);
  std::string plot = "plot ";
  bool first = true;
  for (const auto& [name, run] : runs) {
    if (run.value("status", "") == "solver_error") continue;
    plot += std::string(first ? "" : ", \\\n     ") + csvOf(name) +
            " using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title '" + name + " (" +
            run.value("solver", "") + ")'";
    first = false;
  }
  const std::string script = plotHeader("solve_times", 1000, 550) +
                             "set datafile separator ','\nset logscale y\nset grid\nset key outside right\n"
                             "set xlabel 't [s]'; set ylabel 'solve time per step [ms, CPU]'\n"
                             "set title 'Per-step solve time against the 4 ms sample (dashed)'\n"
                             "set arrow from graph 0, first 4 to graph 1, first 4 nohead dt 2 lw 2\n" + plot + "\n";
  f.outputs.push_back(drawPlot(context, folder, "solve_times", script, folder / "n15_ts4" / "closed_loop.csv"));
  f.outputs.push_back(context.link("results.csv (every run's summary)", folder / "results.csv"));
  f.experiments = experiments;
  return f;
}

}  // namespace

std::vector<Finding> closedLoopFindings(const Context& context) {
  const fs::path folder = context.freshFolder("closed_loop");
  const std::vector<ClosedLoopRunSpec> specs = closedLoopRunSpecs(context.quick());
  std::vector<std::string> names;
  for (const auto& spec : specs) names.push_back(spec.name);
  context.progress("closed loop: " + std::to_string(specs.size()) + " runs");
  const SweepRun jobs = runJobs(context, "closed-loop runs of catchopt reproduce", names,
                                context.experiment("closed_loop.yaml"), folder, [&](const std::string& name) {
                                  for (const auto& spec : specs) {
                                    if (spec.name == name) return runClosedLoopJob(context, spec, folder);
                                  }
                                  throw InputError("unknown closed-loop run " + name);
                                });
  Runs runs;
  for (const SweepCell& cell : jobs.cells) runs[cell.parameters.value("job", "")] = cell.result;
  const std::vector<Link> experiments = {context.link("experiments/closed_loop.yaml", context.experiment("closed_loop.yaml"))};
  std::vector<Link> all = experiments;
  all.push_back(context.link("experiments/closed_loop_moving.yaml", context.experiment("closed_loop_moving.yaml")));
  // One failing finding (e.g. its run died) must not take the others down.
  return {guarded("tracking_error", [&] { return trackingError(context, runs, folder, experiments); }),
          guarded("b_init_tracking", [&] { return firstStepError(context, runs, folder, experiments); }),
          guarded("moving_catch_point", [&] { return movingCatchPoint(context, runs, folder); }),
          guarded("closed_loop_timing", [&] { return solveTimes(context, runs, folder, all); })};
}

}  // namespace catchopt::reproduce
