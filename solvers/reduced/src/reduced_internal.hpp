#pragma once
// The reduced backend's internals: the per-interval terms with their exact
// derivatives (reduced_terms.cpp), the programme in b alone read from a
// problem's numbers (reduced_reader.cpp), and the interior-point method
// (reduced_algorithm.cpp, reduced_iteration.cpp).

#include <Eigen/Core>
#include <vector>

#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/half_plane_polygon.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/problems/path_parameter_data.hpp"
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
  /// Rows with two free b (capacity: every row side; no allocation on refill).
  std::vector<Row> rows;
  /// Per row: its interval and the index of its side among the interval's
  /// (the identity a warm start maps multipliers by).
  std::vector<int> row_interval, row_side;
  int sides_per_interval = 0;  ///< row sides an interval can have
  Eigen::VectorXd lower, upper;  ///< dim n; upper may be +inf
  /// A row 0 <= rhs < 0, or lower > upper at some point: infeasible by the
  /// rows alone (no interior-point iteration needed).
  bool crossed = false;
};

/// Reads a path-parameter problem's numbers into the reduced form: the
/// canonical interval rows of its constraint kinds (constraint.hpp) with
/// a_i substituted, as half-planes in (b_i, b_{i+1}), pruned to those that
/// support the interval's polygon (as the conic view does,
/// conic_program.hpp), the point bounds, T_catch and the energy torque.
/// build() sizes everything once; refill() allocates nothing.
class ReducedReader {
 public:
  void build(const PathParameterData& data, const PathObjectiveSpec& objective, const PathConstraintSet& constraints,
             ReducedProgram& out);
  /// data's numbers into out. False if data's structure is not the built one
  /// (N, nq, rows per interval): build again.
  bool refill(const PathParameterData& data, ReducedProgram& out);

 private:
  struct HalfPlane {
    double c0 = 0.0, c1 = 0.0, rhs = 0.0;
  };
  using Vertex = PlaneVertex;
  /// Interval i's present row sides into planes_ (unit norm).
  void intervalPlanes(const PathParameterData& data, int i);
  /// Which of planes_ support interval i's polygon (all if it is empty or
  /// unbounded), into supporting_.
  void supportingPlanes(int i, const double lo[2], const double hi[2], const bool artificial[2]);
  /// Clips polygon_ by plane; false if nothing is left.
  bool clip(const HalfPlane& plane);
  double polygonExtent() const;
  std::size_t sides() const { return static_cast<std::size_t>(2 * rows_per_interval_); }
  /// supporting_ as interval i's flags in supported_ (the next refill's first group).
  void rememberSupport(int i);
  /// The supporting planes as rows or bounds of the free ends.
  void emitPlanes(int i, const Interval& interval, ReducedProgram& out);
  void energyTerms(const PathParameterData& data, int i, Interval& interval) const;

  PathObjectiveSpec objective_;
  PathConstraintSet constraints_;
  int num_points_ = 0, num_joints_ = 0, rows_per_interval_ = 0;
  std::vector<IntervalRow> interval_rows_;
  std::vector<HalfPlane> planes_;
  std::vector<Vertex> polygon_, clipped_;
  std::vector<int> supporting_, undecided_;
  std::vector<char> supported_;  ///< per interval and side: supported the last polygon
  mutable Eigen::MatrixXd tau_coef_;
  mutable Eigen::VectorXd tau_offset_;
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
  /// Forgets the last solve's multipliers (the next warm start is cold).
  void clearDuals() { has_duals_ = false; }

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
  /// The largest steps along the direction that keep the primal (x, s, st)
  /// and the dual (z, zl, zu, zt) point inside, each at most 1.
  struct Steps {
    double primal = 1.0, dual = 1.0;
  };
  Steps stepToBoundary(const ReducedProgram& p) const;
  /// The sum of the complementarity products after the affine step.
  double affineGap(const ReducedProgram& p, const Steps& affine) const;
  /// The corrector's right-hand side: target (sigma mu) and the affine
  /// direction's second-order term times second (reduced_iteration.cpp).
  void correctorTargets(const ReducedProgram& p, double target, double second);
  void tridiagonalSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) const;
  /// The optimum's row multipliers by row identity (interval, side), for
  /// the next warm start, whose pruned rows may differ.
  void keepRowMultipliers(const ReducedProgram& p);
  int rowKey(const ReducedProgram& p, std::size_t k) const {
    return p.row_interval[k] * p.sides_per_interval + p.row_side[k];
  }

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
  Eigen::VectorXd kept_z_;      ///< by row key; zero but at kept_keys_
  std::vector<int> kept_keys_;  ///< the keys written by the last optimum
  ReducedSolution solution_;
};

}  // namespace catchopt::detail::reduced
