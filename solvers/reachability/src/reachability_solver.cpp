#include "catchopt/solvers/reachability_solver.hpp"

#include <chrono>
#include <cmath>

#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<ReachabilitySolverOptions>& ReachabilitySolverOptions::table() {
  using O = ReachabilitySolverOptions;
  static const OptionTable<O> table(
      "reachability",
      {
          {"interval_tolerance", &O::analysis, &ReachabilityOptions::interval_tolerance,
           halfOpenInterval(0.0, 1e-3),
           "interval ends closer than this (relative, in b = s'^2) touch; slack of b_init in K_0"},
          {"zero_coefficient_tolerance", &O::analysis, &ReachabilityOptions::zero_coefficient_tolerance,
           halfOpenInterval(0.0, 1e-3),
           "a scaled half-plane coefficient below this counts as zero"},
          {"require_certificate", &O::require_certificate, anyValue(),
           "report optimal only with the greedy profile's optimality certificate"},
      });
  return table;
}

SolverCapabilities ReachabilitySolver::capabilities() const {
  SolverCapabilities capabilities;
  // The sets are computed on the (a, b) structure of a path-parameter problem;
  // the greedy profile is optimal for T only (it maximizes every b_i).
  capabilities.problem_families = {ProblemFamily::kPathParameter};
  capabilities.path_objectives = {PathObjective::kTime};
  return capabilities;
}

void registerReachabilityBackend(SolverRegistry& registry) {
  registry.add<ReachabilitySolver>(
      "exact reachability sets of the path-parameter problem: feasibility oracle and time-optimal profile");
}

SolveResult ReachabilitySolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& /*x0*/) {
  SolveResult result;
  // solve() has matched structure() against capabilities(): a time-optimal
  // path-parameter problem, whose typed accessor is set.
  const PathParameterProblem* path_problem = problem.structure().path_parameter;
  if (path_problem == nullptr) {
    result.status = SolveStatus::kUnsupported;
    result.message = "problem '" + problem.name() + "' declares the path-parameter family but no path-parameter view";
    return result;
  }
  const PathParameterData& data = path_problem->data();

  const auto start = std::chrono::steady_clock::now();
  const TimeOptimalProfile profile = computeTimeOptimalProfile(path_problem->pathConstraints(), data, options_.analysis);
  result.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.setup_ms = 0.0;
  result.iterations = 1;  // one backward and two forward passes, no iteration
  result.message = profile.message;

  if (!profile.report.feasible) {
    result.status = SolveStatus::kInfeasible;
    result.solver_status = "infeasible";
    return result;
  }
  if (profile.b.size() == 0) {  // unbounded, or a numerical loss of controllability
    result.status = SolveStatus::kSolverError;
    result.solver_status = "no_profile";
    return result;
  }
  if (!std::isfinite(profile.duration)) {
    result.status = SolveStatus::kInfeasible;
    result.solver_status = "infinite_duration";
    return result;
  }
  result.x = path_problem->pack(profile.a, profile.b);
  if (!profile.optimality_certified && options_.require_certificate) {
    result.status = SolveStatus::kSolverError;
    result.solver_status = "uncertified";
    return result;
  }
  if (profile.exceeds_t_catch) {
    result.status = profile.optimality_certified ? SolveStatus::kInfeasible : SolveStatus::kSolverError;
    result.solver_status = "exceeds_t_catch";
    if (profile.optimality_certified) result.x.resize(0);  // no point satisfies T <= T_catch
    return result;
  }
  result.status = SolveStatus::kOptimal;
  result.solver_status = profile.optimality_certified ? "certified" : "uncertified";
  return result;
}

}  // namespace catchopt
