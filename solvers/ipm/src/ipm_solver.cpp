// InteriorPointSolver: options, warm start and the mapping of the
// iteration's outcome onto SolveResult.
#include "catchopt/solvers/ipm_solver.hpp"

#include <chrono>

#include "catchopt/core/error.hpp"
#include "ipm_internal.hpp"

namespace catchopt {

InteriorPointSolver::InteriorPointSolver() = default;

InteriorPointSolver::InteriorPointSolver(const Options& options) : SolverWithOptions(options) {}

InteriorPointSolver::~InteriorPointSolver() = default;

void InteriorPointSolver::setWarmStart(const SolveResult& previous) { warm_start_ = previous; }

void InteriorPointSolver::clearWarmStart() { warm_start_ = SolveResult{}; }

SolverCapabilities InteriorPointSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.uses_hessian = true;
  return capabilities;
}

SolveResult InteriorPointSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const int n = problem.numVariables(), m = problem.numConstraints();
  ipm::IpmSettings settings;
  settings.options = options_;
  const SolveResult& warm = warm_start_;
  settings.warm = options_.warm_start && warm.x.size() == n && warm.x.allFinite() && warm.multipliers.size() == m &&
                  warm.multipliers.allFinite() && warm.lower_bound_multipliers.size() == n &&
                  warm.upper_bound_multipliers.size() == n && warm.lower_bound_multipliers.allFinite() &&
                  warm.upper_bound_multipliers.allFinite();
  settings.mu_init = settings.warm ? options_.warm_start_mu_init : options_.mu_init;

  const auto begin = std::chrono::steady_clock::now();
  const ipm::IpmOutcome outcome =
      settings.warm ? ipm::runInteriorPoint(problem, settings, warm.x, warm.multipliers, warm.lower_bound_multipliers,
                                            warm.upper_bound_multipliers)
                    : ipm::runInteriorPoint(problem, settings, x0, Eigen::VectorXd(), Eigen::VectorXd(),
                                            Eigen::VectorXd());
  const auto end = std::chrono::steady_clock::now();

  SolveResult result;
  result.options = options();
  result.solve_ms = std::chrono::duration<double, std::milli>(end - begin).count();
  result.setup_ms = 0.0;
  result.iterations = outcome.iterations;
  result.message = outcome.message;
  switch (outcome.kind) {
    case ipm::IpmOutcome::Kind::kOptimal:
      result.status = SolveStatus::kOptimal;
      result.solver_status = "converged";
      result.solver_status_code = 0;
      break;
    case ipm::IpmOutcome::Kind::kInfeasible:
      result.status = SolveStatus::kInfeasible;
      result.solver_status = "infeasible";
      result.solver_status_code = 1;
      break;
    case ipm::IpmOutcome::Kind::kIterationLimit:
      result.status = SolveStatus::kIterationLimit;
      result.solver_status = "iteration_limit";
      result.solver_status_code = 2;
      break;
    case ipm::IpmOutcome::Kind::kTimeLimit:
      result.status = SolveStatus::kIterationLimit;
      result.solver_status = "time_limit";
      result.solver_status_code = 3;
      break;
    case ipm::IpmOutcome::Kind::kError:
      result.status = SolveStatus::kSolverError;
      result.solver_status = "error";
      result.solver_status_code = 4;
      break;
  }
  result.x = outcome.x;
  result.multipliers = outcome.multipliers;
  result.lower_bound_multipliers = outcome.lower_bound_multipliers;
  result.upper_bound_multipliers = outcome.upper_bound_multipliers;
  result.diagnostics["ipm.warm_start"] = settings.warm ? 1.0 : 0.0;
  result.diagnostics["ipm.restoration_iterations"] = outcome.restoration_iterations;
  return result;
}

}  // namespace catchopt
