#pragma once
// NloptSolver: the NLopt backend (Johnson, "The NLopt nonlinear-optimization
// package", https://github.com/stevengj/nlopt), gradient-based algorithms only.
//
// It reads the same NonlinearProgram as every backend:
//  - fixed variables (x_L == x_U) are eliminated; NLopt sees the free ones;
//  - rows with g_L == g_U become NLopt equality constraints g - g_L = 0
//    (only for algorithms that take them; the others refuse, see
//    capabilities());
//  - a two-sided row g_L <= g <= g_U becomes two inequality rows
//    g - g_U <= 0 and g_L - g <= 0, an infinite side is skipped;
//  - the constraint gradients NLopt wants dense (m x n, row-major) are
//    scattered from the sparse Jacobian into buffers allocated once per solve.
//
// Statuses: SUCCESS / FTOL / XTOL / STOPVAL with every constraint within
// Options::constraint_tolerance -> optimal; MAXEVAL / MAXTIME ->
// iteration_limit; everything else (roundoff-limited, forced stop, failure, or
// a "success" that ends with a violated constraint) -> solver_error. NLopt's
// algorithms are local and have no infeasibility test, so a run that ends
// infeasible is never reported as a proof of infeasibility. NLopt's own
// result code is kept in SolveResult::solver_status(_code).

#include <map>
#include <string>

#include "catchopt/solvers/solver.hpp"

namespace catchopt {

struct NloptOptions : TableOptions<NloptOptions> {
  /// "slsqp" (Kraft 1988, sequential quadratic programming: equalities and
  /// inequalities, dense O(n^3) per iteration), "auglag" (augmented
  /// Lagrangian, Conn et al. 1991 / Birgin & Martinez 2008, both kinds of
  /// constraint in the penalty), "auglag_eq" (only equalities in the
  /// penalty, inequalities passed to the local algorithm), "mma" (Svanberg
  /// 2002) or "ccsaq" (inequalities only).
  std::string algorithm = "slsqp";
  /// The unconstrained / bound-constrained local algorithm of "auglag" and
  /// "auglag_eq": "lbfgs" (takes no constraints), "slsqp", "mma" or "ccsaq".
  std::string local_algorithm = "lbfgs";
  /// Stop when every x_i moves by less than xtol_rel * |x_i|. SLSQP stops
  /// early on the path problems with looser values (1.5 % above the optimum
  /// of the N = 10 time-optimal reference at 1e-8 / 1e-10). For "auglag" /
  /// "auglag_eq" use 1e-8 / 1e-10 instead: at these defaults the outer
  /// AUGLAG loop ends in NLOPT_FAILURE on HS071.
  double xtol_rel = 1e-12;
  /// Stop when f changes by less than ftol_rel * |f|.
  double ftol_rel = 1e-14;
  /// xtol_rel and ftol_rel of the local algorithm inside "auglag" /
  /// "auglag_eq". Tighter values make L-BFGS end in NLOPT_FAILURE (its
  /// line search fails at round-off level; HS071 at 1e-10 / 1e-12).
  double local_xtol_rel = 1e-8;
  double local_ftol_rel = 1e-10;
  /// Per constraint row: the result is checked against tol * max(1, |bound|)
  /// (absolute near zero, relative for large bounds such as torque limits
  /// in N m); NLopt itself is given a tenth of it.
  double constraint_tolerance = 1e-7;
  /// Objective evaluations before giving up (NLopt's maxeval), > 0.
  int max_evaluations = 20000;
  /// Wall-clock limit in seconds; 0 means none.
  double max_time_s = 0.0;

  /// Key (the field's name), field, range and doc of every option (nlopt_options.cpp).
  static const OptionTable<NloptOptions>& table();
};

class NloptSolver : public SolverWithOptions<NloptOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;

  /// Depends on the algorithm: "mma"/"ccsaq" take no equality rows,
  /// "auglag_eq" with "lbfgs" takes no inequality rows.
  SolverCapabilities capabilities() const override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;
};

}  // namespace catchopt
