#pragma once
// InteriorPointSolver: a sparse primal-dual interior-point method for a
// general smooth NonlinearProgram, after Waechter and Biegler, "On the
// implementation of an interior-point filter line-search algorithm for
// large-scale nonlinear programming" (Math. Prog. 106, 2006; "WB06" below)
// and Nocedal and Wright, "Numerical Optimization", 2nd ed., ch. 19.
//
// Inequality rows get slacks s (g(x) - s = 0, g_L <= s <= g_U), bounds a
// log barrier, and each Newton step solves the symmetric quasi-definite KKT
// system [[W + Sigma + delta_w I, A^T], [A, -delta_c I]] with Eigen's
// SimplicialLDLT (pattern analysed once per problem structure, kept across
// solves by prepare(); inertia from D). The
// step is globalized by WB06's filter line search with a second-order
// correction, and a line search that cannot progress enters WB06's
// feasibility restoration phase (minimum l1 violation near the current
// point, solved by the same iteration). The barrier parameter follows
// WB06's monotone rule. Why our own: on the online loop's small, very
// sparse problems Ipopt's per-iteration cost (mostly inside MUMPS) is
// several milliseconds; this backend's whole warm-started solve is below
// one millisecond at N = 15 (docs/backends.md has the measurements).
//
// Statuses: converged -> optimal; the restoration phase converged to a
// point of locally minimal violation above the tolerance -> infeasible
// (a local certificate, as Ipopt's); max_iter or max_cpu_time ->
// iteration_limit; a failed factorization, a restoration phase that does
// not converge, a line search that cannot progress, or non-finite values
// -> solver_error. It prints nothing.

#include <map>
#include <memory>
#include <string>

#include "catchopt/solvers/solver.hpp"

namespace catchopt {

/// Keys of setOption() follow each field.
struct InteriorPointOptions : TableOptions<InteriorPointOptions> {
  /// "tol": tolerance of the scaled optimality error (WB06 eq. 5), > 0.
  double tolerance = 1e-8;
  /// "constr_viol_tol": largest absolute constraint violation of an
  /// optimum, > 0 (as the Ipopt backend: the path verifier checks 1e-7).
  double constraint_violation_tolerance = 1e-8;
  /// "max_iter", >= 0.
  int max_iterations = 500;
  /// "max_cpu_time" [s], > 0 (wall time of the solve call).
  double max_cpu_time_s = 60.0;
  /// "mu_init": barrier parameter of a cold start, > 0.
  double mu_init = 0.1;
  /// "bound_push": a cold start is pushed at least this far (relative)
  /// inside its bounds (WB06 sec. 3.6, kappa_1 = kappa_2), in (0, 0.5).
  double bound_push = 1e-2;
  /// "nlp_scaling": scale the objective and constraint rows so that no
  /// gradient entry at the start exceeds 100 (WB06 sec. 3.8).
  bool nlp_scaling = true;
  /// "warm_start": when a previous result was given with setWarmStart(),
  /// start from its primal point and multipliers with warm_start_mu_init.
  bool warm_start = true;
  /// "warm_start_bound_push": how far a warm start is pushed inside its
  /// bounds (absolute), > 0.
  double warm_start_bound_push = 1e-6;
  /// "warm_start_mu_init": barrier parameter of a warm start, > 0.
  double warm_start_mu_init = 1e-6;

  /// Key, field, range and doc of every option (ipm_options.cpp).
  static const OptionTable<InteriorPointOptions>& table();
};

class InteriorPointSolver : public SolverWithOptions<InteriorPointOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;
  InteriorPointSolver() = default;
  InteriorPointSolver(const InteriorPointSolver&) = delete;
  InteriorPointSolver& operator=(const InteriorPointSolver&) = delete;

  /// Solver::setWarmStart, used when Options::warm_start.
  void setWarmStart(const SolveResult& previous) override;
  void clearWarmStart() override;

  SolverCapabilities capabilities() const override;

  /// The slack layout, KKT pattern, AMD ordering and symbolic factorization
  /// and every vector of the iteration, made once for program's structure;
  /// each solve() re-reads the program's numbers and allocates nothing once
  /// its result has its sizes. Results are bit for bit those of solve() on
  /// the same numbers and warm start. Uses the options as they are now.
  std::unique_ptr<SolverSession> prepare(const NonlinearProgram& program) override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;

 private:
  SolveResult warm_start_;  ///< empty x: none
};

}  // namespace catchopt
