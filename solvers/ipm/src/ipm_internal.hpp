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
#include <string>
#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/solvers/ipm_solver.hpp"

namespace catchopt::ipm {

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

  /// Reads sizes, bounds and structure; no evaluation.
  void setup(const NonlinearProgram& problem);
  /// Objective and row scales from the gradients at x (dim n), WB06 eq. (26).
  void computeScaling(const Eigen::VectorXd& x);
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

/// K = [[W + Sigma + delta_w I, A^T], [A, -delta_c I]] (lower triangle),
/// the pattern built and analysed once, values scattered through
/// precomputed slots each iteration.
class KktSystem {
 public:
  void setup(const SlackProblem& problem);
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
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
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
  Eigen::VectorXd x, multipliers, lower_bound_multipliers, upper_bound_multipliers;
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

/// The primal-dual iteration from x0 (dim n); multipliers (dim m) and bound
/// multipliers (dim n) are read when settings.warm (unscaled, Ipopt's signs).
IpmOutcome runInteriorPoint(const NonlinearProgram& problem, const IpmSettings& settings, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& multipliers, const Eigen::VectorXd& lower_bound_multipliers,
                            const Eigen::VectorXd& upper_bound_multipliers);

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

}  // namespace catchopt::ipm
