// JSON, summary and CSV output of a path-parameter solve.
#include "catchopt/experiments/result_output.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {
/// JSON has no NaN or infinity: those become null.
nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }
}  // namespace

nlohmann::json resultJson(const PathParameterProblem& problem, const SolveResult& result,
                          const PathVerification& verification, const StageTimes& times) {
  const PathParameterData& d = problem.data();
  nlohmann::json j;
  j["status"] = std::string(toString(result.status));
  j["message"] = result.message;
  j["solver"] = result.solver;
  j["solver_status"] = result.solver_status;
  j["solver_status_code"] = result.solver_status_code;
  j["problem"] = problem.name();
  j["objective"] = std::string(toString(problem.objectiveSpec().kind));
  j["N"] = d.num_points;
  j["s_begin"] = d.s_begin;
  j["b_init"] = d.b_init;
  j["b_end"] = d.b_end ? nlohmann::json(*d.b_end) : nlohmann::json("free");
  j["t_catch"] = d.t_catch ? nlohmann::json(*d.t_catch) : nlohmann::json();
  j["gamma"] = problem.objectiveSpec().gamma;
  j["discretization"] = std::string(toString(d.discretization));
  j["duration_s"] = number(verification.duration);
  j["energy"] = number(verification.energy);
  j["objective_value"] = number(verification.objective);
  j["iterations"] = result.iterations;
  j["solve_ms"] = number(result.solve_ms);
  j["setup_ms"] = number(result.setup_ms);
  j["build_data_ms"] = times.build_data_ms;
  j["build_problem_ms"] = times.build_problem_ms;
  j["max_torque_violation"] = number(verification.max_torque_violation);
  j["max_torque_violation_dense"] = number(verification.max_torque_violation_dense);
  j["min_b"] = number(verification.min_b);
  nlohmann::json figures;
  for (const auto& [key, value] : verification.figures()) figures[key] = number(value);
  j["verification"] = figures;
  j["verification_passed"] = verification.passed;
  j["verification_failure"] = verification.failure;
  j["options"] = result.options;
  j["tau_max"] = std::vector<double>(d.tau_max.data(), d.tau_max.data() + d.tau_max.size());
  return j;
}

void printSummary(std::ostream& out, const PathParameterProblem& problem, const SolveResult& result,
                  const PathVerification& verification, const StageTimes& times) {
  const PathParameterData& d = problem.data();
  out << std::setprecision(6);
  out << problem.name() << " with " << result.solver << ": " << toString(result.status) << " (" << result.message
      << ")\n";
  out << "  N = " << d.num_points << ", b_init = " << d.b_init << ", T_catch = "
      << (d.t_catch ? std::to_string(*d.t_catch) + " s" : std::string("none")) << "\n";
  if (!result.hasSolution()) return;
  out << "  duration T = " << verification.duration << " s, normalized energy E = " << verification.energy
      << " s, objective = " << verification.objective << "\n";
  const bool safe = d.discretization == Discretization::kSafe;
  out << "  max torque violation " << verification.max_torque_violation
      << (safe ? " Nm on the safe rows (" : " Nm at midpoints (")
      << verification.max_grid_torque_violation << " Nm at grid points, diagnostic), min b = " << verification.min_b
      << "\n";
  out << "  torque limits " << toString(d.discretization) << ": largest excess on a dense resampling "
      << verification.max_torque_violation_dense << " (relative)\n";
  if (d.velocity_limit.size() > 0) {
    out << "  joint speed limits on the whole motion: largest excess " << verification.max_velocity_violation_dense
        << " (relative, dense resampling)\n";
  }
  out << "  " << result.iterations << " iterations, solve " << result.solve_ms << " ms, setup " << result.setup_ms
      << " ms, path coefficients " << times.build_data_ms << " ms, problem " << times.build_problem_ms << " ms\n";
}

void writeProfiles(const std::string& dir, const PathParameterProblem& problem, const SolveResult& result,
                   const PathVerification& verification, const nlohmann::json& summary) {
  makeOutputFolder(dir);
  const auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  {
    CheckedOutputFile json(path("result.json"));
    json.stream() << summary.dump(2) << "\n";
    json.commit();
  }
  if (!result.hasSolution()) return;
  const PathParameterData& d = problem.data();
  Eigen::VectorXd a, b;
  problem.unpack(result.x, a, b);
  const int nq = d.numJoints(), K = d.numIntervals();
  auto header = [nq](std::ostream& file) {
    file << std::setprecision(12);
    file << "s,t,b,a";
    for (int j = 1; j <= nq; ++j) file << ",tau" << j;
    file << "\n";
  };
  CheckedOutputFile mid_file(path("midpoints.csv"));
  std::ostream& mid = mid_file.stream();
  header(mid);
  double t = 0.0;
  for (int i = 0; i < K; ++i) {
    // t at the midpoint of a constant-a interval: the time to cover half of it.
    const double b_mid = 0.5 * (b[i] + b[i + 1]);
    const double speed_sum = std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b_mid, 0.0));
    const double t_mid = t + (speed_sum > 0.0 ? d.ds / speed_sum : 0.0);
    mid << d.gridPoint(i) + 0.5 * d.ds << "," << t_mid << "," << b_mid << "," << a[i];
    for (int j = 0; j < nq; ++j) mid << "," << verification.tau_mid(j, i);
    mid << "\n";
    t += verification.dt[i];
  }
  mid_file.commit();
  CheckedOutputFile grid_file(path("grid.csv"));
  std::ostream& grid = grid_file.stream();
  header(grid);
  t = 0.0;
  for (int i = 0; i <= K; ++i) {
    grid << d.gridPoint(i) << "," << t << "," << b[i] << "," << a[std::min(i, K - 1)];
    for (int j = 0; j < nq; ++j) grid << "," << verification.tau_grid(j, i);
    grid << "\n";
    if (i < K) t += verification.dt[i];
  }
  grid_file.commit();
}

}  // namespace catchopt::experiments
