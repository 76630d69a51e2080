// ConicOptions: the option table and the backend's registration.
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<ConicOptions>& ConicOptions::table() {
  using O = ConicOptions;
  static const OptionTable<O> table(
      "conic",
      {
          {"feastol", &O::feasibility_tolerance, positive(), "largest relative primal and dual residual of an optimum"},
          {"abstol", &O::absolute_tolerance, positive(), "largest absolute duality gap s^T z of an optimum"},
          {"reltol", &O::relative_tolerance, positive(), "largest relative duality gap of an optimum"},
          {"reduced_tol", &O::reduced_tolerance, positive(),
           "residuals and relative gap below which an iterate that cannot be improved is optimal (reduced accuracy)"},
          {"max_iter", &O::max_iterations, atLeast(0), "iteration limit"},
          {"step_fraction", &O::step_fraction, openInterval(0.0, 1.0), "fraction of the step to the cone boundary"},
          {"refinement_steps", &O::refinement_steps, atLeast(0),
           "iterative refinement steps of each reduced KKT solve"},
          {"regularization", &O::regularization, positive(),
           "static regularization of the reduced KKT matrix, relative to each diagonal entry"},
          {"warm_start", &O::warm_start, anyValue(),
           "start a session's solve from an iterate of the previous optimal solve (x from setWarmStart() if given)"},
          {"warm_start_push", &O::warm_start_push, positive(),
           "how far inside its cones a warm start given as a point (x, z) is pushed"},
          {"warm_start_depth", &O::warm_start_depth, atLeast(1),
           "how many of its last iterates a solve keeps as candidates for the next warm start"},
          {"warm_start_ratio", &O::warm_start_ratio, positive(),
           "a warm start is the latest kept iterate whose residual on the new numbers is at most this times its own"},
          {"warm_start_centring", &O::warm_start_centring, halfOpenInterval(0.0, 1.0),
           "a warm start's cone and orthant pairs whose complementarity is below this times mu are lifted onto it "
           "(0: none)"},
          {"spare_rows", &O::spare_row_slots, atLeast(0),
           "spare row slots per interval of a session's conic view, so that re-solves keep the structure (one-off "
           "solves use none)"},
      });
  return table;
}

void registerConicBackend(SolverRegistry& registry) {
  registry.add<ConicSolver>(
      "own second-order cone interior point on the conic view (self-dual embedding, NT scaling, Mehrotra), "
      "O(N) banded KKT");
}

}  // namespace catchopt
