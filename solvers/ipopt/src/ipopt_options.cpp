// IpoptOptions: the option table (keys are Ipopt's own option names) and the
// backend's registration.
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<IpoptOptions>& IpoptOptions::table() {
  using O = IpoptOptions;
  static const OptionTable<O> table(
      "ipopt",
      {
          {"tol", &O::tolerance, positive(), "relative convergence tolerance of the scaled NLP error"},
          {"acceptable_tol", &O::acceptable_tolerance, positive(),
           "met for 15 iterations, a point is returned as optimal (Solved_To_Acceptable_Level)"},
          {"constr_viol_tol", &O::constraint_violation_tolerance, positive(),
           "largest absolute constraint violation of an optimum (the path verifier checks 1e-7)"},
          {"max_iter", &O::max_iterations, atLeast(0), "iteration limit"},
          {"max_cpu_time", &O::max_cpu_time_s, positive(), "CPU-time limit [s]"},
          {"linear_solver", &O::linear_solver,
           oneOf({"mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso", "wsmp"}),
           "sparse symmetric indefinite solver (Debian's Ipopt has mumps)"},
          {"print_level", &O::print_level, closedInterval(0, 12), "Ipopt's output; 0 prints nothing"},
          {"mu_strategy", &O::mu_strategy, oneOf({"monotone", "adaptive"}), "barrier parameter update"},
          {"hessian_approximation", &O::hessian_approximation, oneOf({"exact", "limited-memory"}),
           "exact Hessian of the Lagrangian or L-BFGS"},
          {"fixed_variable_treatment", &O::fixed_variable_treatment,
           oneOf({"make_parameter", "make_constraint", "relax_bounds"}), "how x_L == x_U variables are handled"},
          {"nlp_scaling_method", &O::nlp_scaling_method, oneOf({"gradient-based", "none"}), "problem scaling"},
          {"warm_start", &O::warm_start, anyValue(),
           "start from the primal-dual point given with setWarmStart(), when there is one"},
          {"warm_start_bound_push", &O::warm_start_bound_push, positive(),
           "how far a warm start is pushed inside its bounds (primal and multipliers)"},
          {"warm_start_mu_init", &O::warm_start_mu_init, positive(), "barrier parameter of a warm start"},
      });
  return table;
}

void registerIpoptBackend(SolverRegistry& registry) {
  registry.add<IpoptSolver>("Ipopt 3.11: interior point, filter line search, exact sparse Hessian, MUMPS");
}

}  // namespace catchopt
