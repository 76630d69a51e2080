// CeresOptions: the option table, capabilities and the backend's registration.
#include "catchopt/solvers/ceres_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<CeresOptions>& CeresOptions::table() {
  using O = CeresOptions;
  static const OptionTable<O> table(
      "ceres",
      {
          {"linear_solver", &O::linear_solver, oneOf({"sparse_normal_cholesky", "dense_normal_cholesky", "dense_qr"}),
           "Ceres' linear solver of the Gauss-Newton / LM step"},
          {"max_inner_iterations", &O::max_inner_iterations, atLeast(1),
           "Ceres iterations per augmented-Lagrangian subproblem"},
          {"function_tolerance", &O::function_tolerance, nonNegative(),
           "|d cost| / cost below it ends a subproblem"},
          {"gradient_tolerance", &O::gradient_tolerance, nonNegative(),
           "projected gradient (max norm) below it ends a subproblem"},
          {"parameter_tolerance", &O::parameter_tolerance, nonNegative(),
           "|dx| / (|x| + tol) below it ends a subproblem"},
          {"initial_penalty", &O::initial_penalty, positive(), "mu_0 of the augmented Lagrangian"},
          {"penalty_growth", &O::penalty_growth, greaterThan(1.0),
           "mu <- penalty_growth * mu when the violation fell too little"},
          {"max_penalty", &O::max_penalty, positive(), "upper limit of mu"},
          {"required_decrease", &O::required_decrease, openInterval(0.0, 1.0),
           "grow mu unless violation_new <= required_decrease * violation_old"},
          {"max_outer_iterations", &O::max_outer_iterations, atLeast(1), "multiplier updates before giving up"},
          {"constraint_tolerance", &O::constraint_tolerance, positive(),
           "a row holds when violated by at most tol * max(1, |bound|)"},
          {"optimality_tolerance", &O::optimality_tolerance, positive(),
           "projected Lagrangian gradient below tol * max(1, |grad f|_inf) for an optimal status"},
          {"num_threads", &O::num_threads, atLeast(1), "threads evaluating residuals and Jacobians"},
      },
      {{"max_penalty >= initial_penalty",
        [](const O& options) { return options.max_penalty >= options.initial_penalty; }}});
  return table;
}

SolverCapabilities CeresSolver::capabilities() const {
  // Ceres is a least-squares solver: a general f has no residual form. Every
  // kind of row and no Hessian: the defaults.
  SolverCapabilities capabilities;
  capabilities.general_objective = false;
  capabilities.uses_residuals = true;
  return capabilities;
}

void registerCeresBackend(SolverRegistry& registry) {
  registry.add<CeresSolver>(
      "Ceres: bounded least squares (LM, CHOLMOD) with an augmented Lagrangian for the constraints");
}

}  // namespace catchopt
