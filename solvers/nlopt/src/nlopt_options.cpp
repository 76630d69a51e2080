// NloptOptions: the option table, capabilities and the backend's registration.
#include "catchopt/solvers/nlopt_solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

const OptionTable<NloptOptions>& NloptOptions::table() {
  using O = NloptOptions;
  static const OptionTable<O> table(
      "nlopt",
      {
          {"algorithm", &O::algorithm, oneOf({"slsqp", "auglag", "auglag_eq", "mma", "ccsaq"}),
           "NLopt algorithm (mma and ccsaq take no equality rows)"},
          {"local_algorithm", &O::local_algorithm, oneOf({"lbfgs", "slsqp", "mma", "ccsaq"}),
           "the local algorithm of auglag and auglag_eq"},
          {"xtol_rel", &O::xtol_rel, nonNegative(), "stop when every x_i moves by less than xtol_rel * |x_i|"},
          {"ftol_rel", &O::ftol_rel, nonNegative(), "stop when f changes by less than ftol_rel * |f|"},
          {"local_xtol_rel", &O::local_xtol_rel, nonNegative(), "xtol_rel of the local algorithm of auglag"},
          {"local_ftol_rel", &O::local_ftol_rel, nonNegative(), "ftol_rel of the local algorithm of auglag"},
          {"constraint_tolerance", &O::constraint_tolerance, positive(),
           "a row holds when violated by at most tol * max(1, |bound|)"},
          {"max_evaluations", &O::max_evaluations, atLeast(1), "objective evaluations before giving up"},
          {"max_time_s", &O::max_time_s, nonNegative(), "wall-time limit [s]; 0: none"},
      },
      {{"xtol_rel > 0 or ftol_rel > 0 (a stopping test)",
        [](const O& options) { return options.xtol_rel > 0.0 || options.ftol_rel > 0.0; }}});
  return table;
}

SolverCapabilities NloptSolver::capabilities() const {
  // Any f and every kind of row, no Hessian, no residual form (the defaults)
  // but for the algorithms below.
  SolverCapabilities capabilities;
  const std::string& algorithm = options_.algorithm;
  // MMA and CCSAQ (Svanberg 2002) are conservative convex approximations of
  // inequality constraints only; NLopt rejects equality constraints for them.
  if (algorithm == "mma" || algorithm == "ccsaq") capabilities.equality_constraints = false;
  // AUGLAG_EQ leaves inequalities to the local algorithm; L-BFGS takes none.
  if (algorithm == "auglag_eq" && options_.local_algorithm == "lbfgs") capabilities.inequality_constraints = false;
  return capabilities;
}

void registerNloptBackend(SolverRegistry& registry) {
  registry.add<NloptSolver>("NLopt: SLSQP, AUGLAG, MMA or CCSAQ, gradient-based, dense constraint gradients");
}

}  // namespace catchopt
