// ReducedOptions: the option table and the backend's registration.
#include "catchopt/solvers/reduced_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<ReducedOptions>& ReducedOptions::table() {
  using O = ReducedOptions;
  static const OptionTable<O> table(
      "reduced",
      {
          {"feastol", &O::feasibility_tolerance, positive(),
           "largest relative primal residual and dual residual (times |x|, over |f|) of an optimum"},
          {"reltol", &O::relative_tolerance, positive(), "largest complementarity sum(s z) over max(1e-2, |f|)"},
          {"max_iter", &O::max_iterations, atLeast(0), "iteration limit (then the conic fallback, if on)"},
          {"step_fraction", &O::step_fraction, openInterval(0.0, 1.0), "fraction of the step to the boundary"},
          {"regularization", &O::regularization, positive(),
           "added to each diagonal entry of the tridiagonal Newton matrix, relative to the entry"},
          {"warm_start", &O::warm_start, anyValue(),
           "start a session's solve from the previous optimum (x from setWarmStart() if given)"},
          {"warm_start_push", &O::warm_start_push, positive(),
           "a warm start's complementarity products are raised to this times |f| over their number"},
          {"conic_fallback", &O::conic_fallback, anyValue(),
           "hand a solve that does not end optimal to the conic backend (its status and certificate)"},
      });
  return table;
}

void registerReducedBackend(SolverRegistry& registry) {
  registry.add<ReducedSolver>(
      "own primal-dual interior point in b alone (T and E as convex functions of b), tridiagonal Newton matrix "
      "bordered by T_catch; conic fallback for infeasible problems");
}

}  // namespace catchopt
