#pragma once
// The reduced backend: the convex path-parameter problems solved in the
// space of b = (b_1 .. b_N) alone.
//
// With a_i = (b_{i+1} - b_i) / (2 ds) substituted and
// sig_i = sqrt(b_i) + sqrt(b_{i+1}), the interval time and energy are
//   dt_i = 2 ds / sig_i,   E_i = 2 ds ||tau_i(b_i, b_{i+1}) / tau_max||^2 / sig_i,
// with tau_i affine in (b_i, b_{i+1}) (the conic view's energy torque: the
// midpoint torque, or with viscous data its tangent at the reference).
// ||x||^2 / y is jointly convex and non-increasing in y > 0 and sig_i is
// concave, so every term is convex in (b_i, b_{i+1}) (Boyd and
// Vandenberghe, sec. 3.2.4, composition), and
//   min alpha T(b) + beta E(b)
//   s.t. the interval rows c0 b_i + c1 b_{i+1} <= r (linear in b),
//        lower <= b <= upper,   T(b) <= T_catch (one convex coupling row)
// is a smooth convex programme in N unknowns. A primal-dual interior-point
// method (Mehrotra predictor-corrector, fraction to the boundary) on it has
// a tridiagonal Newton matrix (each term and each row couples b_i, b_{i+1}
// only), bordered by the one dense row of T_catch: O(N) per iteration with
// a small constant, against the conic view's rows and cones
// (docs/backends.md, "Reduced").
//
// The rows are the canonical interval rows of the problem's constraint
// kinds (constraint.hpp) with a_i substituted, pruned to those that can be
// active exactly as the conic view prunes them (conic_program.hpp), and the
// energy torque is the NLP and conic views' (the midpoint torque, or with
// viscous data its tangent at the reference), so the three views state one
// programme. An iteration that does not end optimal (iteration limit,
// numerical failure, or an infeasible problem, which never converges) hands
// the problem to the conic backend and returns its status (infeasible with
// its checked Farkas certificate); rows that bound one b_i from below above
// their bound from above are a certificate of their own and return
// infeasible at once.

#include <array>
#include <memory>

#include "catchopt/solvers/solver.hpp"

namespace catchopt {

/// Keys of setOption() follow each field.
struct ReducedOptions : TableOptions<ReducedOptions> {
  /// "feastol": largest primal residual (relative to max(1, |r|)) and dual
  /// residual (relative to max(1, ||grad f||)) of an optimum, > 0.
  double feasibility_tolerance = 1e-9;
  /// "reltol": largest complementarity sum(s z) relative to max(1e-2, |f|), > 0.
  double relative_tolerance = 1e-11;
  /// "max_iter": iteration limit (then the conic fallback, if on), >= 0.
  int max_iterations = 60;
  /// "step_fraction": fraction of the step to the boundary, in (0, 1).
  double step_fraction = 0.99;
  /// "regularization": added to each diagonal entry of the Newton matrix,
  /// relative to the entry, > 0.
  double regularization = 1e-14;
  /// "warm_start": start a session's solve from the previous optimum (or
  /// the profile given with setWarmStart()).
  bool warm_start = true;
  /// "warm_start_push": a warm start's complementarity products are raised
  /// to at least this times |f| over their number (the start then lies
  /// inside, near the central path of a small barrier parameter), > 0.
  double warm_start_push = 1e-3;
  /// "conic_fallback": a solve that does not end optimal is handed to the
  /// conic backend, whose status (and infeasibility certificate) is returned.
  bool conic_fallback = true;

  /// Key, field, range and doc of every option (reduced_options.cpp).
  static const OptionTable<ReducedOptions>& table();
};

enum class ReducedStatus {
  kOptimal,
  kIterationLimit,
  kNumericalError,
  kCrossedBounds,  ///< lower > upper at one b_i from its own rows: infeasible
  kDiverging,      ///< mu grew 1e8-fold: the mark of an infeasible problem, no certificate
};

/// The names of ReducedStatus in results (solver_status).
constexpr std::array<EnumName<ReducedStatus>, 5> enumNames(ReducedStatus) {
  return {{{ReducedStatus::kOptimal, "optimal"},
           {ReducedStatus::kIterationLimit, "iteration_limit"},
           {ReducedStatus::kNumericalError, "numerical_error"},
           {ReducedStatus::kCrossedBounds, "crossed_bounds"},
           {ReducedStatus::kDiverging, "diverging"}}};
}

class ReducedSolver : public SolverWithOptions<ReducedOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;

  /// Path-parameter problems (every objective); general NLPs are refused.
  SolverCapabilities capabilities() const override;
  /// The conic view, the reduced programme and every buffer made once for
  /// program's structure; a solve re-reads the problem's data and
  /// allocates nothing once its result has its sizes (unless it falls back
  /// to the conic backend).
  std::unique_ptr<SolverSession> prepare(const NonlinearProgram& program) override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;
};

}  // namespace catchopt
