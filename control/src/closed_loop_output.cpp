// CSV and JSON output of a closed-loop run (closed_loop_output.hpp).
#include "catchopt/control/closed_loop_output.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>

namespace catchopt {

void writeClosedLoopCsv(const ClosedLoopResult& result, std::ostream& out) {
  const int n = result.samples.empty() ? 0 : static_cast<int>(result.samples.front().q.size());
  out << "t,s_now,s_estimated";
  for (const char* prefix : {"q", "qd", "q_ref", "qd_ref", "tau_ff", "tau_applied", "tau_nlp", "qd_err"})
    for (int j = 1; j <= n; ++j) out << "," << prefix << j;
  out << ",b_inter,dt0,solve_ms,solve_cpu_ms,step_ms,step_cpu_ms,grid_N,mode,status,solver_iterations\n"
      << std::setprecision(10);
  for (const ClosedLoopSample& s : result.samples) {
    out << s.t << "," << s.s_true << "," << s.s_estimated;
    for (const Eigen::VectorXd* v :
         {&s.q, &s.qd, &s.q_ref, &s.qd_ref, &s.tau_ff, &s.tau_applied, &s.tau_nlp, &s.qd_error})
      for (int j = 0; j < n; ++j) out << "," << (j < v->size() ? (*v)[j] : 0.0);
    out << "," << s.b_inter << "," << s.first_interval_dt << "," << s.solve_ms << "," << s.solve_cpu_ms << "," << s.step_ms << "," << s.step_cpu_ms << ","
        << s.grid_points << "," << s.mode << "," << s.status << "," << s.solver_iterations << "\n";
  }
}

std::string closedLoopSummaryJson(const ClosedLoopSummary& s, int indent) {
  nlohmann::ordered_json j;
  j["caught"] = s.caught;
  if (s.catchable) {
    j["catchable"] = *s.catchable;
    j["catchability"] = s.catchability;
  }
  j["catch_position_error_m"] = s.catch_position_error_m;
  j["catch_velocity_error"] = s.catch_velocity_error;
  j["duration_s"] = s.duration_s;
  j["energy"] = s.energy;
  j["max_solve_ms"] = s.max_solve_ms;
  j["p99_solve_ms"] = s.p99_solve_ms;
  j["median_solve_ms"] = s.median_solve_ms;
  j["max_solve_cpu_ms"] = s.max_solve_cpu_ms;
  j["p99_solve_cpu_ms"] = s.p99_solve_cpu_ms;
  j["median_solve_cpu_ms"] = s.median_solve_cpu_ms;
  j["solves_over_sample_time"] = s.solves_over_sample_time;
  j["median_solver_iterations"] = s.median_solver_iterations;
  j["p99_solver_iterations"] = s.p99_solver_iterations;
  j["max_solver_iterations"] = s.max_solver_iterations;
  j["median_step_cpu_ms"] = s.median_step_cpu_ms;
  j["p999_step_cpu_ms"] = s.p999_step_cpu_ms;
  j["max_step_cpu_ms"] = s.max_step_cpu_ms;
  j["steps_over_sample_time"] = s.steps_over_sample_time;
  j["failed_solves"] = s.failed_solves;
  j["least_time_fallbacks"] = s.least_time_fallbacks;
  j["failure_causes"] = s.failure_causes;
  if (!s.first_failure_cause.empty()) {
    j["first_failure"] = {{"t", s.first_failure_t}, {"s", s.first_failure_s}, {"cause", s.first_failure_cause}};
    if (std::isfinite(s.first_failure_b_init_excess))
      j["first_failure"]["b_init_excess"] = s.first_failure_b_init_excess;
  }
  j["solves"] = s.solves;
  if (s.estimates_without_ik > 0) j["estimates_without_ik"] = s.estimates_without_ik;
  j["regenerations"] = s.regenerations;
  j["t_catch"] = s.t_catch;
  j["final_joint_error_rad"] = s.final_joint_error;
  j["terminated"] = s.terminated;
  if (!s.message.empty()) j["message"] = s.message;  // only when there is something to say
  return j.dump(indent);
}

}  // namespace catchopt
