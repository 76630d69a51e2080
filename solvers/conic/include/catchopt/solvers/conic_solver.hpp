#pragma once
// The conic backend: a primal-dual interior-point method for the second-order
// cone programs of the conic view (problems/conic_program.hpp).
//
// ConicInteriorPoint solves min c^T x s.t. G x + s = h, s in K through the
// homogeneous self-dual embedding (Ye, Todd and Mizuno 1994; as ECOS,
// Domahidi, Chu and Boyd, ECC 2013, and CVXOPT's conelp, Vandenberghe 2010),
// so that an infeasible program ends with a certificate instead of a
// diverging iteration: with tau -> 0 the dual iterate z tends to a Farkas
// ray, z in K, G^T z = 0, h^T z < 0 (primal infeasible), and the primal to a
// ray G x + s = 0, s in K, c^T x < 0 (dual infeasible). Each iteration uses
// Nesterov-Todd scaling and Mehrotra's predictor-corrector (three solves with
// one factorization). The KKT system is reduced to the variables,
// M = G^T W^-1 W^-T G, which is banded in the stage order apart from the
// coupling rows (T_catch), handled by Sherman-Morrison-Woodbury; its banded
// Cholesky costs O(N p^2) (p the bandwidth, 5 for the conic view), its band
// and blocks are laid out once per structure (prepare), and a solve
// allocates nothing.
//
// ConicSolver is the registry's `conic` backend on PathParameterProblem:
// it states the problem's conic view, solves it and maps the result back to
// the problem's layout. Statuses: optimal; primal infeasible -> infeasible
// (with the certificate checked: ConicSolution::certificate_residual); dual
// infeasible, or a numerical failure -> solver_error; max_iter ->
// iteration_limit. Viscous friction: each step of the sequential convex
// programme (sequential_convex.hpp) is a conic program; the backend solves
// one step, solveSequentialConvex() the programme.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "catchopt/problems/conic_program.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {

/// Keys of setOption() follow each field.
struct ConicOptions : TableOptions<ConicOptions> {
  /// "feastol": largest relative primal and dual residual of an optimum, > 0.
  double feasibility_tolerance = 1e-9;
  /// "abstol": largest absolute duality gap s^T z of an optimum, > 0.
  double absolute_tolerance = 1e-10;
  /// "reltol": largest relative duality gap of an optimum, > 0.
  double relative_tolerance = 1e-10;
  /// "reduced_tol": when the iteration cannot go on (the step to the
  /// boundary vanishes or a factorization fails: double precision is spent)
  /// an iterate whose residuals and relative gap are all below this is
  /// returned as optimal (solver_status optimal_reduced_accuracy, as ECOS's
  /// OPTIMAL_INACC), > 0.
  double reduced_tolerance = 1e-7;
  /// "max_iter", >= 0.
  int max_iterations = 100;
  /// "step_fraction": fraction of the step to the cone boundary, in (0, 1).
  double step_fraction = 0.99;
  /// "refinement_steps": iterative refinement of each reduced KKT solve, >= 0.
  int refinement_steps = 0;
  /// "regularization": static regularization of the reduced KKT matrix,
  /// relative to each diagonal entry, > 0.
  double regularization = 1e-13;
  /// "warm_start": start a session's solve from an iterate of the previous
  /// optimal solve (warm_start_ratio; x from the profile given with
  /// setWarmStart() if there is one). Off, a solve keeps no iterates
  /// (hasWarmPoint() is false); a one-off solve (Solver::solve) runs so.
  bool warm_start = true;
  /// "warm_start_push": how far inside its cones a warm start given as a
  /// point (x, z) is pushed (absolute, in the units of s and z), > 0.
  double warm_start_push = 1e-4;
  /// "warm_start_depth": how many of its last iterates a solve keeps as
  /// candidates for the next warm start, >= 1.
  int warm_start_depth = 20;
  /// "warm_start_ratio": the next solve starts from the latest kept iterate
  /// whose residual on the new numbers is at most this many times its own
  /// (the data's change does not dominate it), > 0.
  double warm_start_ratio = 200.0;
  /// "warm_start_centring": a warm start's pairs (s_k, z_k) of a cone or
  /// an orthant row whose complementarity is below this times mu are
  /// lifted onto it (ConeScaling::liftPairs), in [0, 1); 0: the start as it is.
  double warm_start_centring = 0.01;
  /// "spare_rows": spare linear-row slots per interval of a session's conic
  /// view beyond the supporting rows of its first problem (conic_program.hpp),
  /// so that a re-solve whose supporting rows grow by up to this many keeps
  /// its structure and its warm start; a one-off solve (Solver::solve) walks
  /// none, >= 0.
  int spare_row_slots = PathConicView::kDefaultSpareRowSlots;

  /// Key, field, range and doc of every option (conic_options.cpp).
  static const OptionTable<ConicOptions>& table();
};

enum class ConicStatus {
  kOptimal,
  kPrimalInfeasible,
  kDualInfeasible,
  kIterationLimit,
  kNumericalError,
  kOptimalReducedAccuracy,  ///< see ConicOptions::reduced_tolerance
};

/// The names of ConicStatus in results (solver_status).
constexpr std::array<EnumName<ConicStatus>, 6> enumNames(ConicStatus) {
  return {{{ConicStatus::kOptimal, "optimal"},
           {ConicStatus::kOptimalReducedAccuracy, "optimal_reduced_accuracy"},
           {ConicStatus::kPrimalInfeasible, "primal_infeasible"},
           {ConicStatus::kDualInfeasible, "dual_infeasible"},
           {ConicStatus::kIterationLimit, "iteration_limit"},
           {ConicStatus::kNumericalError, "numerical_error"}}};
}

struct ConicSolution {
  ConicStatus status = ConicStatus::kNumericalError;
  int iterations = 0;
  /// kOptimal: the primal-dual optimum (x, s, z). kPrimalInfeasible: z is the
  /// certificate, normalized to h^T z = -1. kDualInfeasible: (x, s) the ray,
  /// normalized to c^T x = -1. Otherwise the last iterate divided by tau.
  Eigen::VectorXd x, s, z;
  double primal_objective = 0.0;  ///< c^T x
  double dual_objective = 0.0;    ///< -h^T z
  double gap = 0.0;               ///< s^T z
  double primal_residual = 0.0;   ///< ||G x + s - h|| / max(1, ||h||)
  double dual_residual = 0.0;     ///< ||G^T z + c|| / max(1, ||c||)
  /// Infeasible: ||G^T z|| of the normalized certificate (||G x + s|| of
  /// the ray); 0 otherwise.
  double certificate_residual = 0.0;
  /// True if the solve started from a warm point (a kept iterate or a given
  /// (x, z)), false if cold.
  bool warm_started = false;
};

/// The interior-point method on a ConicProgram; prepare() once per
/// structure, then solve() any number of programs of that structure.
class ConicInteriorPoint {
 public:
  explicit ConicInteriorPoint(const ConicOptions& options = {});
  ~ConicInteriorPoint();
  ConicInteriorPoint(const ConicInteriorPoint&) = delete;
  ConicInteriorPoint& operator=(const ConicInteriorPoint&) = delete;

  /// Band, blocks and every buffer for program's structure (allocates).
  /// Throws InputError for a malformed program (ConicProgram::invalidReason).
  void prepare(const ConicProgram& program);
  /// True if program has the structure prepare() saw (sizes, cones, pattern).
  bool prepared(const ConicProgram& program) const;
  /// Solves program (of the prepared structure) from the standard cold
  /// start. Allocates nothing.
  const ConicSolution& solve(const ConicProgram& program);
  /// The same from (x, z): s = h - G x and z pushed warm_start_push inside
  /// their cones, pairs far below mu lifted (warm_start_centring).
  /// Allocates nothing.
  const ConicSolution& solve(const ConicProgram& program, const Eigen::VectorXd& x, const Eigen::VectorXd& z);
  /// True if the last solve ended optimal and kept its iterates.
  bool hasWarmPoint() const;
  /// Solves program (of the prepared structure) from a kept iterate of the
  /// last solve (warm_start_ratio): its (s, z, kappa), its x or, if given
  /// (dim n), x. The embedding takes the point's residuals on program's
  /// numbers as they are (a start need not be feasible), so nothing is
  /// pushed; only pairs far below mu are lifted (warm_start_centring). Cold
  /// if there is no kept iterate, or if none fits (on program's numbers
  /// even the earliest has more than warm_start_ratio times its own
  /// residual: the data changed too much for any of them).
  /// Allocates nothing.
  const ConicSolution& solveWarm(const ConicProgram& program, const Eigen::VectorXd* x = nullptr);

  const ConicOptions& options() const { return options_; }

  /// The iteration's state (conic_algorithm.cpp).
  struct Workspace;

 private:
  ConicOptions options_;
  std::unique_ptr<Workspace> workspace_;
};

class ConicSolver : public SolverWithOptions<ConicOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;

  /// Path-parameter problems (every objective); general NLPs are refused.
  SolverCapabilities capabilities() const override;
  /// The conic view, its band and every buffer made once for program's
  /// structure; each solve re-reads the problem's data and allocates
  /// nothing once its result has its sizes.
  std::unique_ptr<SolverSession> prepare(const NonlinearProgram& program) override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;
};

}  // namespace catchopt
