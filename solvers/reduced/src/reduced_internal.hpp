#pragma once
// The reduced backend's internals: the programme in b alone read from the
// conic view (reduced_program.cpp), the per-interval terms with their exact
// derivatives, and the interior-point method (reduced_algorithm.cpp).

#include <Eigen/Core>
#include <vector>

#include "catchopt/problems/conic_program.hpp"
#include "catchopt/solvers/reduced_solver.hpp"

namespace catchopt::detail::reduced {

/// Interval i's term in its two end values u = (b_i, b_{i+1}). The energy's
/// normalized torque v = tau / tau_max is affine in u, so q = ||v||^2 is the
/// quadratic q0 + 2 l^T u + u^T Q u (coefficients per solve, O(1) per
/// evaluation instead of O(nq)). An end that is a constant (b_0 = b_init, a
/// set b_end) has var -1: its value is fixed_b, its l and Q entries are 0.
struct Interval {
  int var[2] = {-1, -1};
  double fixed_b[2] = {0.0, 0.0};
  double q0 = 0.0, l[2] = {0.0, 0.0}, Q[3] = {0.0, 0.0, 0.0};  ///< Q = (Q00, Q01, Q11)
};

/// A value with its gradient and Hessian (h00, h01, h11) in u.
struct TermDerivatives {
  double value = 0.0;
  double g[2] = {0.0, 0.0};
  double h[3] = {0.0, 0.0, 0.0};
};

/// phi(u) = 2 ds (alpha + beta q(u)) / sig(u), sig = sqrt(u0) + sqrt(u1),
/// with exact gradient and Hessian (derivation in reduced_program.cpp).
/// u: the end values (the constant ones included; free ones > 0).
/// beta = 0, alpha = 1: the interval time dt_i.
TermDerivatives intervalTerm(const Interval& interval, const double u[2], double ds, double alpha, double beta);

/// One linear row c0 x_{var0} + c1 x_{var1} <= rhs (var1 may be -1).
struct Row {
  int var0 = -1, var1 = -1;
  double c0 = 0.0, c1 = 0.0, rhs = 0.0;
};

/// min alpha T(x) + beta E(x) s.t. rows, lower <= x <= upper, T(x) <= t_catch;
/// x = the free b_i in grid order (free index j is grid point point[j]).
struct ReducedProgram {
  int n = 0;
  double ds = 0.0, alpha = 0.0, beta = 0.0;
  bool has_t_catch = false;
  double t_catch = 0.0;
  std::vector<int> point;      ///< dim n
  std::vector<Interval> intervals;
  std::vector<Row> rows;       ///< rows with two free b (or one, kept as a row)
  Eigen::VectorXd lower, upper;  ///< dim n; upper may be +inf
  /// A row 0 <= rhs < 0, or lower > upper at some point: infeasible by the
  /// rows alone (no interior-point iteration needed).
  bool crossed = false;
};

/// Reads a PathConicView's programme into the reduced form: the structure
/// once (build), the numbers on every update (refill, no allocation).
class ReducedReader {
 public:
  /// Lays out program's structure (allocates).
  void build(const PathConicView& view, ReducedProgram& out);
  /// The view's current numbers into out (same structure). Allocates nothing.
  void refill(const PathConicView& view, ReducedProgram& out) const;

 private:
  enum class RowKind { kSkip, kOneVar, kTwoVars, kTCatch };
  struct LinearRow {
    RowKind kind = RowKind::kSkip;
    int row = 0;
  };
  /// The energy rows (cone rows 2 .. q-1) of interval i's energy cone.
  struct EnergyCone {
    int interval = 0, first_row = 0, num_rows = 0;
  };
  std::vector<int> column_var_;  ///< conic column -> free b index (-1: not a b column)
  std::vector<LinearRow> linear_;
  std::vector<EnergyCone> energy_;
};

/// The iteration's outcome.
struct ReducedSolution {
  ReducedStatus status = ReducedStatus::kNumericalError;
  int iterations = 0;
  double objective = 0.0, complementarity = 0.0, primal_residual = 0.0, dual_residual = 0.0;
};

/// The primal-dual interior-point method on a ReducedProgram (file comment
/// of reduced_algorithm.cpp). prepare() sizes everything; solve() allocates
/// nothing.
class ReducedInteriorPoint {
 public:
  explicit ReducedInteriorPoint(const ReducedOptions& options = {}) : options_(options) {}
  void prepare(const ReducedProgram& program);
  /// Cold start.
  const ReducedSolution& solve(const ReducedProgram& program);
  /// From the primal point x (dim n; clipped inside the bounds) and the
  /// multipliers of the last solve (pushed inside by warm_start_push).
  const ReducedSolution& solveWarm(const ReducedProgram& program, const Eigen::VectorXd& x);
  /// The last iterate: the optimum after an optimal solve.
  const Eigen::VectorXd& x() const { return x_; }
  bool hasDuals() const { return has_duals_; }

 private:
  struct Evaluation;
  void coldStart(const ReducedProgram& p);
  void warmStart(const ReducedProgram& p, const Eigen::VectorXd& x);
  const ReducedSolution& iterate(const ReducedProgram& p);
  /// f, grad f, T, grad T, the tridiagonal Hessian of the Lagrangian's smooth part.
  void evaluate(const ReducedProgram& p, const Eigen::VectorXd& x, bool derivatives);
  void residuals(const ReducedProgram& p);
  double complementarity(const ReducedProgram& p) const;
  bool factor(const ReducedProgram& p);
  /// The Newton step for the complementarity targets rc_* (in d*).
  void direction(const ReducedProgram& p);
  double stepToBoundary(const ReducedProgram& p) const;
  void tridiagonalSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) const;

  ReducedOptions options_;
  bool has_duals_ = false;
  // Primal-dual point: x, row slacks s and multipliers z, lower / upper
  // bound multipliers, the T_catch slack and multiplier.
  Eigen::VectorXd x_, s_, z_, zl_, zu_;
  double st_ = 0.0, zt_ = 0.0;
  // Directions and complementarity targets.
  Eigen::VectorXd dx_, ds_, dz_, dzl_, dzu_, rc_, rcl_, rcu_;
  double dst_ = 0.0, dzt_ = 0.0, rct_ = 0.0;
  // Residuals and evaluations at x.
  Eigen::VectorXd rd_, rp_, grad_f_, grad_t_;
  double rpt_ = 0.0, f_ = 0.0, t_ = 0.0;
  // The Newton matrix: diagonal, off-diagonal, LDL^T factors, solves.
  Eigen::VectorXd hd_, he_, md_, me_, ld_, le_, rhs_, y_, v_, x_trial_;
  double v_dot_g_ = 0.0;  ///< g^T M^-1 g, g = grad T (the T_catch border)
  ReducedSolution solution_;
};

}  // namespace catchopt::detail::reduced
