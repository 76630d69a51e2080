// InteriorPointSolver: options, warm start and the mapping of the
// iteration's outcome onto SolveResult.
#include "catchopt/solvers/ipm_solver.hpp"

#include <chrono>

#include "catchopt/core/error.hpp"
#include "ipm_internal.hpp"

namespace catchopt {

void InteriorPointSolver::setWarmStart(const SolveResult& previous) { warm_start_ = previous; }

void InteriorPointSolver::clearWarmStart() { warm_start_ = SolveResult{}; }

SolverCapabilities InteriorPointSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.uses_hessian = true;
  return capabilities;
}

namespace detail::ipm {

namespace {

void clearPoint(SolveResult& result) {
  for (Eigen::VectorXd* v : {&result.x, &result.multipliers, &result.lower_bound_multipliers,
                             &result.upper_bound_multipliers}) {
    v->resize(0);
  }
}

// The iteration's outcome as a SolveResult (statuses: ipm_solver.hpp).
void fillResult(const IpmOutcome& outcome, bool warm, double solve_ms, SolveResult& result) {
  // Keys made once: a lookup with a literal longer than the short-string
  // buffer would allocate on every solve.
  static const std::string kWarmKey = "ipm.warm_start", kRestorationKey = "ipm.restoration_iterations";
  result.solve_ms = solve_ms;
  result.setup_ms = 0.0;
  result.iterations = outcome.iterations;
  result.message = outcome.message;
  // Per IpmOutcome::Kind, in its order: status, solver_status, solver_status_code.
  struct StatusText {
    SolveStatus status;
    const char* text;
  };
  static constexpr StatusText kStatus[] = {{SolveStatus::kOptimal, "converged"},
                                           {SolveStatus::kInfeasible, "infeasible"},
                                           {SolveStatus::kIterationLimit, "iteration_limit"},
                                           {SolveStatus::kIterationLimit, "time_limit"},
                                           {SolveStatus::kSolverError, "error"}};
  const int code = static_cast<int>(outcome.kind);
  result.status = kStatus[code].status;
  result.solver_status = kStatus[code].text;
  result.solver_status_code = code;
  if (outcome.has_point) {
    result.x = outcome.x;
    result.multipliers = outcome.multipliers;
    result.lower_bound_multipliers = outcome.lower_bound_multipliers;
    result.upper_bound_multipliers = outcome.upper_bound_multipliers;
  } else {
    clearPoint(result);
  }
  result.diagnostics[kWarmKey] = warm ? 1.0 : 0.0;
  result.diagnostics[kRestorationKey] = outcome.restoration_iterations;
}

bool usableWarmStart(const InteriorPointSolver::Options& options, const SolveResult* warm, int n, int m) {
  return options.warm_start && warm != nullptr && warm->x.size() == n && warm->x.allFinite() &&
         warm->multipliers.size() == m && warm->multipliers.allFinite() && warm->lower_bound_multipliers.size() == n &&
         warm->upper_bound_multipliers.size() == n && warm->lower_bound_multipliers.allFinite() &&
         warm->upper_bound_multipliers.allFinite();
}

bool invalid(SolveResult& result, SolveStatus status, const std::string& message) {
  result.status = status;
  result.message = message;
  clearPoint(result);
  result.diagnostics.clear();
  return false;
}

}  // namespace

void solveOnWorkspace(IpmWorkspace& workspace, const InteriorPointSolver::Options& options, const SolveResult* warm,
                      const Eigen::VectorXd& x0, SolveResult& result) {
  IpmSettings settings;
  settings.options = options;
  settings.warm = usableWarmStart(options, warm, workspace.p.n, workspace.p.m);
  settings.mu_init = settings.warm ? options.warm_start_mu_init : options.mu_init;
  static const Eigen::VectorXd kNone;
  const auto begin = std::chrono::steady_clock::now();
  const IpmOutcome& outcome =
      settings.warm ? runInteriorPoint(workspace, settings, warm->x, warm->multipliers, warm->lower_bound_multipliers,
                                       warm->upper_bound_multipliers)
                    : runInteriorPoint(workspace, settings, x0, kNone, kNone, kNone);
  const auto end = std::chrono::steady_clock::now();
  fillResult(outcome, settings.warm, std::chrono::duration<double, std::milli>(end - begin).count(), result);
}

bool checkStartAndBounds(const NonlinearProgram& program, const Eigen::VectorXd& x0, IpmWorkspace& workspace,
                         const std::string& unsupported, SolveResult& result) {
  // The checks of Solver::solve(), in its order, on the workspace's bounds.
  const int n = program.numVariables();
  if (x0.size() != 0 && x0.size() != n) {
    return invalid(result, SolveStatus::kInvalidProblem,
                   "start point has " + std::to_string(x0.size()) + " entries, problem has " + std::to_string(n) +
                       " variables");
  }
  if (!x0.allFinite()) return invalid(result, SolveStatus::kInvalidProblem, "start point is not finite");
  if (const std::string& reason = program.knownInfeasibility(); !reason.empty()) {
    return invalid(result, SolveStatus::kInfeasible, reason);
  }
  workspace.refresh(0);
  const SlackProblem& p = workspace.p;
  for (int i = 0; i < n; ++i) {
    if (p.x_lower[i] > p.x_upper[i]) {
      return invalid(result, SolveStatus::kInvalidProblem,
                     "variable " + std::to_string(i) + " has lower bound above upper bound");
    }
  }
  for (int k = 0; k < p.m; ++k) {
    if (p.g_lower[k] > p.g_upper[k]) {
      return invalid(result, SolveStatus::kInvalidProblem,
                     "constraint " + std::to_string(k) + " has lower bound above upper bound");
    }
  }
  if (!unsupported.empty()) return invalid(result, SolveStatus::kUnsupported, unsupported);
  return true;
}

}  // namespace detail::ipm

SolveResult InteriorPointSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  detail::ipm::IpmWorkspace workspace;
  workspace.prepare(problem, options_.max_iterations);
  SolveResult result;
  result.options = options();
  detail::ipm::solveOnWorkspace(workspace, options_, &warm_start_, x0, result);
  return result;
}

}  // namespace catchopt
