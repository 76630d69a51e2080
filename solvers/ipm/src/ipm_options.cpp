// InteriorPointOptions: the option table and the backend's registration.
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<InteriorPointOptions>& InteriorPointOptions::table() {
  using O = InteriorPointOptions;
  static const OptionTable<O> table(
      "ipm",
      {
          {"tol", &O::tolerance, positive(), "tolerance of the scaled optimality error (WB06 eq. 5)"},
          {"constr_viol_tol", &O::constraint_violation_tolerance, positive(),
           "largest absolute constraint violation of an optimum (the path verifier checks 1e-7)"},
          {"max_iter", &O::max_iterations, atLeast(0), "iteration limit"},
          {"max_cpu_time", &O::max_cpu_time_s, positive(), "wall-time limit of one solve [s]"},
          {"mu_init", &O::mu_init, positive(), "barrier parameter of a cold start"},
          {"bound_push", &O::bound_push, openInterval(0.0, 0.5),
           "relative push of a cold start inside its bounds (WB06 sec. 3.6)"},
          {"nlp_scaling", &O::nlp_scaling, anyValue(),
           "scale objective and rows so no gradient entry at the start exceeds 100 (WB06 sec. 3.8)"},
          {"warm_start", &O::warm_start, anyValue(),
           "start from the primal-dual point given with setWarmStart(), when there is one"},
          {"warm_start_bound_push", &O::warm_start_bound_push, positive(),
           "absolute push of a warm start inside its bounds"},
          {"warm_start_mu_init", &O::warm_start_mu_init, positive(), "barrier parameter of a warm start"},
      });
  return table;
}

void registerIpmBackend(SolverRegistry& registry) {
  registry.add<InteriorPointSolver>(
      "own sparse primal-dual interior point (WB06 filter line search, restoration), Eigen SimplicialLDLT");
}

}  // namespace catchopt
