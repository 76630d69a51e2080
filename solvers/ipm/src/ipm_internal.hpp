#pragma once
// Internal to the ipm backend: the NLP in slack form and its KKT system.
//
// Slack form (WB06 sec. 3.1, Nocedal-Wright 19.1): w = (x, s) with one slack
// per inequality row, and with the objective and rows scaled (WB06 sec. 3.8)
//
//   min  sigma_f f(x)   s.t.  c_k(w) = d_k g_k(x) - s_k = 0    (inequality k)
//                              c_k(w) = d_k (g_k(x) - g_L,k) = 0 (equality k)
//                              w_L <= w <= w_U  (s bounds d_k g_L,k, d_k g_U,k)
//
// Fixed variables (x_L == x_U) stay at their value and drop out of the
// Newton system (their KKT row is the identity).

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <chrono>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/solvers/ipm_solver.hpp"

namespace catchopt::detail::ipm {

struct SlackProblem {
  const NonlinearProgram* nlp = nullptr;
  int n = 0;   ///< original variables
  int m = 0;   ///< constraint rows
  int ns = 0;  ///< slacks (inequality rows)
  int nw = 0;  ///< n + ns
  Eigen::VectorXd w_lower, w_upper;       ///< dim nw; +-inf where absent
  std::vector<char> has_lower, has_upper;  ///< dim nw: finite bound, not fixed
  std::vector<char> fixed;                 ///< dim nw: x_L == x_U
  std::vector<int> slack_of_row;           ///< dim m: index into w of the slack, -1 for an equality
  Eigen::VectorXd equality_target;         ///< dim m: g_L,k of an equality row (unscaled)
  double objective_scale = 1.0;            ///< sigma_f
  Eigen::VectorXd row_scale;               ///< d, dim m

  // Workspace, sized once.
  mutable Eigen::VectorXd g, gradient_x, jacobian_values, hessian_values, unscaled_multipliers;
  Eigen::VectorXd x_lower, x_upper, g_lower, g_upper, row_max;  ///< the bounds as read, dims n, n, m, m, m

  /// Reads sizes and structure (which rows are equalities), sizes the
  /// workspace, then readBounds(); no evaluation. Allocates.
  void setup(const NonlinearProgram& problem);
  /// Re-reads every bound (a problem updated in place) without allocating:
  /// fixed variables, finite bounds, equality targets, unit scales. False
  /// (and the bounds half read) if a row changed between equality and
  /// inequality: the slack layout no longer fits, setup() again.
  bool readBounds();
  /// Objective and row scales from the gradients at x (dim n; empty: unit
  /// scales), WB06 eq. (26), and the slack bounds that carry them.
  void computeScaling(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// sigma_f f(x).
  double objective(const Eigen::VectorXd& w) const;
  /// Gradient of sigma_f f w.r.t. w (zero on slacks and fixed variables), dim nw.
  void objectiveGradient(const Eigen::VectorXd& w, Eigen::VectorXd& gradient) const;
  /// c(w), dim m.
  void residual(const Eigen::VectorXd& w, Eigen::VectorXd& c) const;
  /// Scaled Jacobian values into jacobian_values (the problem's order).
  void evaluateJacobian(const Eigen::VectorXd& w) const;
  /// Hessian of sigma_f f + y^T c into hessian_values (the problem's order).
  void evaluateHessian(const Eigen::VectorXd& w, const Eigen::VectorXd& y) const;
  /// out = A^T y (A = dc/dw from jacobian_values), dim nw; fixed entries 0.
  void jacobianTransposeTimes(const Eigen::VectorXd& y, Eigen::VectorXd& out) const;
};

/// The iterate (w, y, z_L, z_U) and the quantities evaluated at it.
struct Iterate {
  Eigen::VectorXd w, y, z_lower, z_upper;
  double objective = 0.0;
  Eigen::VectorXd gradient, c, jty;  // dim nw, m, nw
};

/// Distance of w to each bound (inf where absent), dim nw.
void slacks(const SlackProblem& p, const Eigen::VectorXd& w, Eigen::VectorXd& to_lower, Eigen::VectorXd& to_upper);
/// Weight kappa_d of the linear damping term of a one-sided bound (WB06
/// sec. 3.7): without it the barrier of a variable bounded on one side only
/// pushes it away without limit along directions of zero curvature.
constexpr double kBoundDamping = 1e-5;
/// d/dw_i of the damping term: +kappa_d mu (lower bound only), -kappa_d mu
/// (upper bound only), 0 otherwise.
double boundDamping(const SlackProblem& p, int i, double mu);
/// Barrier objective phi_mu(w) = sigma_f f - mu sum log(distances) + the
/// damping of one-sided bounds; +inf outside the bounds or where f is not
/// finite.
double barrierObjective(const SlackProblem& p, const Eigen::VectorXd& w, double objective, double mu);
/// Largest alpha in (0, 1] with v + alpha dv >= (1 - tau) v (WB06 eq. 15), v > 0.
double fractionToBoundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv, double tau);
/// A start value pushed inside its bounds: relative push (cold, WB06 eqs. 14)
/// or absolute (warm).
double pushInside(double value, double lower, double upper, bool has_lower, bool has_upper, double push,
                  bool relative);

/// Result of one factorization attempt.
enum class FactorStatus { kOk, kWrongInertia, kSingular };

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Eigen's SimplicialLDLT with its numeric phase and solves on buffers
/// sized once. Eigen's factorize() builds the permuted matrix P K P^T
/// afresh on every call and its solve() permutes in place through a
/// temporary mask: two heap allocations per Newton step. This class builds
/// P K P^T once, exactly as factorize() would (same routine, so the same
/// entry order and bit-identical pivots), keeps where each of its entries
/// comes from, and refills only the values.
class ReusableLdlt : public Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> {
 public:
  /// Ordering and symbolic factorization of lower's pattern (allocates).
  void analyse(const SparseMatrix& lower);
  /// Numeric factorization of lower (the pattern given to analyse()).
  void factorizeValues(const SparseMatrix& lower);
  /// sol = K^-1 rhs (dims of K); sol must not alias rhs.
  void solveInto(const Eigen::VectorXd& rhs, Eigen::VectorXd& sol);
  /// D of K = L D L^T (in the permuted order), by reference: Eigen's
  /// vectorD() returns a copy.
  const Eigen::VectorXd& pivots() const { return m_diag; }

 private:
  SparseMatrix permuted_;         ///< upper triangle of P K P^T
  std::vector<int> source_slot_;  ///< value e of permuted_ is value source_slot_[e] of K
  Eigen::VectorXd work_;
};

/// K = [[W + Sigma + delta_w I, A^T], [A, -delta_c I]] (lower triangle),
/// the pattern built and analysed once, values scattered through
/// precomputed slots each iteration.
class KktSystem {
 public:
  /// Pattern, slots and ordering for problem's structure (allocates).
  void setup(const SlackProblem& problem);
  /// Which Hessian and Jacobian entries enter K (not those of fixed
  /// variables), after readBounds() found other fixed variables; the
  /// pattern stays. No allocation.
  void refreshUsage(const SlackProblem& problem);
  /// Refills the values from problem.hessian_values / jacobian_values and
  /// sigma (dim nw), factorizes and checks the inertia (nw positive, m
  /// negative pivots).
  FactorStatus factorize(const SlackProblem& problem, const Eigen::VectorXd& sigma, double delta_w, double delta_c);
  /// Solves K sol = rhs (dim nw + m) with two steps of iterative refinement.
  void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& sol);
  /// v^T K v for v = (dw, 0): the curvature of the primal step.
  double primalCurvature(const Eigen::VectorXd& dw);

 private:
  int nw_ = 0, m_ = 0;
  SparseMatrix matrix_;
  ReusableLdlt ldlt_;
  std::vector<int> hessian_slot_, jacobian_slot_, slack_slot_, diagonal_slot_;
  std::vector<char> hessian_used_, jacobian_used_;
  Eigen::VectorXd residual_, correction_, product_;
};

/// Everything the iteration returns.
struct IpmOutcome {
  enum class Kind { kOptimal, kInfeasible, kIterationLimit, kTimeLimit, kError };
  Kind kind = Kind::kError;
  std::string message;
  int iterations = 0;
  int restoration_iterations = 0;  ///< inside restoration phases, not in iterations
  /// False when the iteration stopped before it had a point (non-finite
  /// start): x and the multipliers below are then meaningless.
  bool has_point = false;
  Eigen::VectorXd x, multipliers, lower_bound_multipliers, upper_bound_multipliers;  ///< dims n, m, n, n
};

/// The user's options plus what one run of the iteration needs besides.
struct IpmSettings {
  InteriorPointSolver::Options options;
  bool warm = false;     ///< start from given multipliers (warm_start_* options apply)
  double mu_init = 0.1;  ///< options.mu_init or options.warm_start_mu_init
  /// A failed line search enters the restoration phase (off inside it).
  bool allow_restoration = true;
  /// Restoration phases allowed per solve before the iteration gives up.
  int max_restorations = 10;
};

/// The state of one run of the iteration besides the iterate: barrier
/// parameter, filter bookkeeping, counters, and the current step's figures
/// that the line search, restoration and step acceptance share.
struct IpmLoopState {
  std::chrono::steady_clock::time_point start_time;
  double mu = 0.1, mu_min = 0.0, tau = 0.99;
  double theta_reference = -1.0;  ///< max(1, theta at the start)
  double delta_w_last = 0.0;
  int failed_line_searches = 0, restorations = 0;
  double best_violation = std::numeric_limits<double>::infinity();
  int best_violation_iteration = 0;
  // The current Newton step and its line search.
  double alpha_max = 1.0, alpha_z = 1.0, alpha = 1.0;
  double theta = 0.0, phi_now = 0.0, slope = 0.0, theta_min = 0.0, theta_max = 0.0;
  bool accepted = false, f_type_step = false, restored = false;
};

/// Everything the iteration touches, sized by prepare() for one problem
/// structure (as OSQP's workspace): a solve on a prepared workspace
/// allocates nothing (the restoration phase aside, which builds a problem
/// of its own).
struct IpmWorkspace {
  const NonlinearProgram* problem = nullptr;
  SlackProblem p;
  KktSystem kkt;
  Iterate it;
  int bound_count = 0;  ///< finite bounds of w
  // Dims nw unless noted.
  Eigen::VectorXd to_lower, to_upper, sigma, barrier_gradient, dw, dzl, dzu, dual_residual, trial_w, trial_lower,
      trial_upper, step;
  Eigen::VectorXd dy, trial_c;             ///< dim m
  Eigen::VectorXd rhs, sol, soc_rhs, soc_sol;  ///< dim nw + m
  Eigen::VectorXd full_gradient;           ///< dim n
  std::vector<std::pair<double, double>> filter;  ///< (theta, phi) pairs, WB06 sec. 2.3
  IpmLoopState state;
  IpmOutcome outcome;

  /// Structure, KKT pattern and ordering, every vector (allocates).
  void prepare(const NonlinearProgram& program, int max_iterations);
  /// Reads the program's current bounds; prepares again if its structure
  /// changed (allocating then only).
  void refresh(int max_iterations);
};

/// The primal-dual iteration on a prepared workspace from x0 (dim n);
/// multipliers (dim m) and bound multipliers (dim n) are read when
/// settings.warm (unscaled, Ipopt's signs). The outcome lands in
/// workspace.outcome.
const IpmOutcome& runInteriorPoint(IpmWorkspace& workspace, const IpmSettings& settings,
                                   const Eigen::Ref<const Eigen::VectorXd>& x0, const Eigen::VectorXd& multipliers,
                                   const Eigen::VectorXd& lower_bound_multipliers,
                                   const Eigen::VectorXd& upper_bound_multipliers);
/// The same on a workspace of its own (one solve).
IpmOutcome runInteriorPoint(const NonlinearProgram& problem, const IpmSettings& settings, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& multipliers, const Eigen::VectorXd& lower_bound_multipliers,
                            const Eigen::VectorXd& upper_bound_multipliers);

/// One solve on a prepared (and refreshed) workspace from x0 (dim n), or
/// from warm when it is usable (options.warm_start, sizes, finite values);
/// the outcome mapped onto result (statuses: ipm_solver.hpp). Allocates
/// nothing once result has its sizes.
void solveOnWorkspace(IpmWorkspace& workspace, const InteriorPointSolver::Options& options, const SolveResult* warm,
                      const Eigen::VectorXd& x0, SolveResult& result);
/// Solver::solve()'s checks for a session: x0's size and values, then
/// (after refreshing the workspace from the program) inverted bounds, then
/// unsupported (non-empty: the reason). False with result set if one fails.
bool checkStartAndBounds(const NonlinearProgram& program, const Eigen::VectorXd& x0, IpmWorkspace& workspace,
                         const std::string& unsupported, SolveResult& result);

/// Largest violation of the rows g_L <= g(x) <= g_U (unscaled).
double rowViolation(const NonlinearProgram& problem, const Eigen::VectorXd& x);

/// The restoration phase's result (ipm_restoration.cpp).
struct RestorationOutcome {
  enum class Kind { kFeasiblePoint, kLocallyInfeasible, kFailed };
  Kind kind = Kind::kFailed;
  std::string message;
  int iterations = 0;
  Eigen::VectorXd x;       ///< dim n: the restored point (inside the bounds)
  double violation = 0.0;  ///< rowViolation at x
};

/// Minimizes the l1 violation of the rows (scaled by row_scale) near x
/// (dim n, inside the bounds), WB06 eq. (30), with barrier parameter mu.
RestorationOutcome restoreFeasibility(const NonlinearProgram& problem, const Eigen::VectorXd& row_scale,
                                      const Eigen::VectorXd& x, double mu, const IpmSettings& settings);

}  // namespace catchopt::detail::ipm
