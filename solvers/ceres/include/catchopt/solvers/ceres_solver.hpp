#pragma once
// CeresSolver: the Ceres backend (Agarwal, Mierle et al., Ceres Solver),
// for problems whose objective is a sum of squares,
//   f(x) = residualScale() * 1/2 sum_k r_k(x)^2.
//
// Ceres minimises 1/2 ||F(x)||^2 under bounds on its parameters, nothing
// more. The NonlinearProgram is mapped onto it as follows:
//  - objective: one residual block per residual r_k, sqrt(residualScale()) r_k,
//    depending only on the variables in row k of residualJacobianStructure();
//    its Jacobian is the problem's exact sparse Jacobian (no autodiff), and the
//    normal equations are solved by SPARSE_NORMAL_CHOLESKY with SuiteSparse
//    (CHOLMOD) by default;
//  - every variable is its own one-entry parameter block: bounds become
//    Ceres parameter bounds, a fixed variable (x_L == x_U) is a constant block;
//  - general constraints g_L <= g(x) <= g_U (Ceres has none) go through the
//    Powell-Hestenes-Rockafellar augmented Lagrangian (Rockafellar 1973;
//    Nocedal & Wright 2006, Sec. 17.3-17.4, eq. 17.65) with bound-constrained
//    subproblems (as in LANCELOT, Conn, Gould & Toint 1992): each finite side
//    of a row is c_k <= 0 (c = g_k - g_U or g_L - g_k; an equality row is
//    c_k = g_k - g_L = 0) and adds the residual sqrt(mu) max(0, c_k +
//    lambda_k / mu) (no max for equalities), whose square is the PHR term
//    plus a constant. After each subproblem lambda <- max(0, lambda + mu c)
//    (equalities: lambda + mu c), and mu *= penalty_growth when the violation
//    fell by less than required_decrease;
//  - variables that end a subproblem on a bound with the gradient pointing
//    out are held there (constant block) and the subproblem re-solved: an
//    active set on the bounds, because Ceres' projected steps stall there.
//
// Status: optimal only when the projected gradient of the Lagrangian
// vanishes within optimality_tolerance and every bound and constraint holds
// within constraint_tolerance (scaled as in NLopt:
// tol * max(1, |bound|)); kInfeasible when the penalty reached max_penalty and
// the violation stopped decreasing more than 1000 tolerances away from
// feasibility (a local statement: a stationary point of the violation, as
// Ipopt's "locally infeasible"); kSolverError when it stalls closer than that
// (ill-conditioning, not infeasibility) or Ceres failed; kIterationLimit when
// the outer iterations ran out.
// Ceres logs nothing (logging_type SILENT, no progress to stdout).

#include <map>
#include <string>

#include "catchopt/solvers/solver.hpp"

namespace catchopt {

struct CeresOptions : TableOptions<CeresOptions> {
  /// Ceres' linear solver for the Gauss-Newton / LM step:
  /// "sparse_normal_cholesky" (SuiteSparse CHOLMOD, for the sparse path
  /// problems), "dense_normal_cholesky" or "dense_qr" (small dense problems).
  std::string linear_solver = "sparse_normal_cholesky";
  /// Ceres iterations per augmented-Lagrangian subproblem. The time-optimal
  /// reference at N = 40 needs ~1800 in its first subproblem; at 500 the
  /// penalty grows while the subproblem is unsolved and the run stalls.
  int max_inner_iterations = 2000;
  /// Ceres' function_tolerance: |d cost| / cost below it ends a subproblem.
  double function_tolerance = 1e-14;
  /// Ceres' gradient_tolerance (projected gradient, max norm).
  double gradient_tolerance = 1e-12;
  /// Ceres' parameter_tolerance: |dx| / (|x| + tol) below it ends a subproblem.
  double parameter_tolerance = 1e-12;
  /// mu_0 of the augmented Lagrangian.
  double initial_penalty = 10.0;
  /// mu <- penalty_growth * mu when the violation fell by less than required_decrease.
  double penalty_growth = 10.0;
  /// Upper limit of mu (beyond it the subproblems become ill-conditioned).
  double max_penalty = 1e10;
  /// Grow mu unless violation_new <= required_decrease * violation_old
  /// (Nocedal & Wright's eta-test, simplified to a fixed factor), in (0, 1).
  double required_decrease = 0.25;
  /// Outer (multiplier-update) iterations before giving up.
  int max_outer_iterations = 40;
  /// Per row: the constraint holds when violated by at most
  /// constraint_tolerance * max(1, |bound|).
  double constraint_tolerance = 1e-7;
  /// Stationarity: the projected gradient of the Lagrangian (free
  /// variables, max norm) must be below optimality_tolerance *
  /// max(1, |grad f|_inf) for an optimal status. Checked by this backend,
  /// not taken from Ceres' termination, which also stops on a stalled trust
  /// region.
  double optimality_tolerance = 1e-6;
  /// Threads Ceres may use to evaluate residuals and Jacobians.
  int num_threads = 1;

  /// Key (the field's name), field, range and doc of every option (ceres_options.cpp).
  static const OptionTable<CeresOptions>& table();
};

class CeresSolver : public SolverWithOptions<CeresOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;

  /// Least-squares objectives only; every kind of constraint (via the
  /// augmented Lagrangian); uses the residual form, no Hessian.
  SolverCapabilities capabilities() const override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;
};

}  // namespace catchopt
