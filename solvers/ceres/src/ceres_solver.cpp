// CeresSolver::solveImpl: the Ceres problem on the shared evaluation of the
// program (AugmentedLagrangian), the active-set passes on the bounds and the
// augmented-Lagrangian outer loop (see the header for the method and its
// references).

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/problems/bound_violation.hpp"
#include "catchopt/solvers/ceres_solver.hpp"
#include "ceres_residuals.hpp"

namespace catchopt {

namespace {

using namespace detail::ceres;
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Re-solves of one subproblem after changes of the set of variables held at
/// their bounds.
constexpr int kMaxActiveSetPasses = 8;

/// A violation stalled above this many row tolerances under max_penalty is
/// reported as local infeasibility; below it, as a stalled solver.
constexpr double kInfeasibleViolation = 1e3;

ceres::LinearSolverType linearSolver(const std::string& name) {
  if (name == "dense_normal_cholesky") return ceres::DENSE_NORMAL_CHOLESKY;
  if (name == "dense_qr") return ceres::DENSE_QR;
  return ceres::SPARSE_NORMAL_CHOLESKY;
}

ceres::Solver::Options subproblemOptions(const CeresSolver::Options& options) {
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = linearSolver(options.linear_solver);
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.max_num_iterations = options.max_inner_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  return solver_options;
}

bool ceresFailed(const ceres::Solver::Summary& summary) {
  return summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE;
}

ceres::Problem::Options problemOptions(ceres::EvaluationCallback* callback) {
  ceres::Problem::Options options;
  options.evaluation_callback = callback;
  return options;
}

/// The program as one Ceres problem: a residual block per objective residual
/// and per finite side of each constraint row (ConstraintSide), every
/// variable its own parameter block with the program's bounds, all reading
/// one SharedEvaluation. Holds the multipliers and the penalty between
/// subproblems and the set of variables held at their bounds.
class AugmentedLagrangian {
 public:
  AugmentedLagrangian(const NonlinearProgram& problem, const Eigen::VectorXd& x0, double initial_penalty)
      : problem_(problem),
        n_(problem.numVariables()),
        m_(problem.numConstraints()),
        x_lower_(n_),
        x_upper_(n_),
        g_lower_(m_),
        g_upper_(m_),
        shared_(problem),
        ceres_problem_(problemOptions(&shared_)),
        cost_gradient_(n_),
        row_weight_(m_),
        objective_gradient_(n_),
        held_(static_cast<std::size_t>(n_), 0) {
    problem.variableBounds(x_lower_, x_upper_);
    problem.constraintBounds(g_lower_, g_upper_);
    // Inverted bounds are refused by Solver::solve before solveImpl runs.
    shared_.x = x0.cwiseMax(x_lower_).cwiseMin(x_upper_);
    shared_.sqrt_scale = std::sqrt(problem.residualScale());
    shared_.residuals.resize(problem.numResiduals());
    shared_.residual_jacobian.resize(problem.residualJacobianStructure().size());
    shared_.constraints.resize(m_);
    shared_.constraint_jacobian.resize(problem.jacobianStructure().size());
    shared_.mu = initial_penalty;
  }

  bool constraintsFiniteAtStart() {
    problem_.constraints(shared_.x, shared_.constraints);
    return shared_.constraints.allFinite();
  }

  /// The residual blocks and the variable bounds.
  void build() {
    addObjectiveBlocks();
    addConstraintBlocks();
    shared_.lambda = Eigen::VectorXd::Zero(static_cast<int>(sides_.size()));
    setVariableBounds();
  }

  /// Ceres' projected trust-region steps stall at a variable that sits on
  /// its bound with the gradient pushing outward (e.g. bounded Rosenbrock
  /// ends at x1 = 0.2524 instead of 0.25). Such variables are held at the
  /// bound (a constant block) and the subproblem re-solved; one whose
  /// gradient turns inward is released: an active-set loop on the bounds
  /// (the projected-gradient optimality test of More & Toraldo 1991).
  /// Returns the Ceres iterations taken.
  int solveSubproblem(const ceres::Solver::Options& solver_options, ceres::Solver::Summary& summary) {
    int iterations = 0;
    for (int pass = 0; pass < kMaxActiveSetPasses; ++pass) {
      shared_.have_values = false;
      shared_.have_jacobian = false;
      ceres::Solve(solver_options, &ceres_problem_, &summary);
      iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      if (ceresFailed(summary)) break;
      if (!updateActiveSet()) break;
    }
    return iterations;
  }

  /// Scaled violation (<= 1: within tolerance) at the current point.
  double violation(double tolerance) {
    problem_.constraints(shared_.x, shared_.constraints);
    return scaledViolation(shared_.x, x_lower_, x_upper_, shared_.constraints, g_lower_, g_upper_, tolerance);
  }

  /// First-order multiplier update (Hestenes 1969, Powell 1969), projected
  /// onto lambda >= 0 for the inequality sides (Rockafellar 1973).
  Eigen::VectorXd updatedMultipliers() const {
    Eigen::VectorXd updated = shared_.lambda;
    for (std::size_t j = 0; j < sides_.size(); ++j) {
      const int index = static_cast<int>(j);
      const double step = shared_.lambda[index] + shared_.mu * sides_[j].value(shared_.constraints[sides_[j].row]);
      updated[index] = sides_[j].side == Side::kEquality ? step : std::max(0.0, step);
    }
    return updated;
  }

  /// Optimality is tested here, not taken from Ceres' termination (which
  /// also stops on a stalled trust region): the projected gradient of the
  /// Lagrangian with the updated multipliers, which is the gradient of the
  /// Ceres cost at x (More & Toraldo 1991), on the free variables (max
  /// norm), and its limit optimality_tolerance * max(1, |grad f|_inf).
  std::pair<double, double> stationarity(double optimality_tolerance) {
    computeCostGradient();
    problem_.objectiveGradient(shared_.x, objective_gradient_);
    double stationarity = 0.0;
    for (int i = 0; i < n_; ++i) {
      if (x_lower_[i] == x_upper_[i] || !ceres_problem_.HasParameterBlock(&shared_.x[i])) continue;
      const double projected =
          std::clamp(shared_.x[i] - cost_gradient_[i], isFiniteBound(x_lower_[i]) ? x_lower_[i] : -kInfinity,
                     isFiniteBound(x_upper_[i]) ? x_upper_[i] : kInfinity);
      stationarity = std::max(stationarity, std::abs(projected - shared_.x[i]));
    }
    return {stationarity, optimality_tolerance * std::max(1.0, objective_gradient_.lpNorm<Eigen::Infinity>())};
  }

  /// Per row, in the convention grad f + J^T multipliers = 0 on the active
  /// side: + for an upper bound, - for a lower bound.
  Eigen::VectorXd rowMultipliers(const Eigen::VectorXd& side_multipliers) const {
    Eigen::VectorXd multipliers = Eigen::VectorXd::Zero(m_);
    for (std::size_t j = 0; j < sides_.size(); ++j) {
      multipliers[sides_[j].row] += sides_[j].sign() * side_multipliers[static_cast<int>(j)];
    }
    return multipliers;
  }

  void setMultipliers(const Eigen::VectorXd& lambda) { shared_.lambda = lambda; }
  double penalty() const { return shared_.mu; }
  void setPenalty(double mu) { shared_.mu = mu; }
  const Eigen::VectorXd& x() const { return shared_.x; }

 private:
  void addObjectiveBlocks() {
    const int num_residuals = problem_.numResiduals();
    std::vector<SparseRow> residual_rows = rowsOf(problem_.residualJacobianStructure(), num_residuals);
    for (int k = 0; k < num_residuals; ++k) {
      SparseRow& row = residual_rows[static_cast<std::size_t>(k)];
      if (row.columns.empty()) continue;  // a constant residual does not move the minimiser
      const std::vector<double*> blocks = blocksOf(row);
      ceres_problem_.AddResidualBlock(new ObjectiveResidual(shared_, k, std::move(row)), nullptr, blocks);
    }
  }

  /// Each finite side of each row is one PHR residual with its multiplier. A
  /// row with no variables is constant: Ceres cannot change it; it still
  /// counts in the violation checked after each subproblem.
  void addConstraintBlocks() {
    std::vector<SparseRow> constraint_rows = rowsOf(problem_.jacobianStructure(), m_);
    for (int k = 0; k < m_; ++k) {
      const SparseRow& row = constraint_rows[static_cast<std::size_t>(k)];
      if (row.columns.empty()) continue;
      std::vector<ConstraintSide> row_sides;
      if (g_lower_[k] == g_upper_[k]) {
        row_sides.push_back({k, Side::kEquality, g_lower_[k]});
      } else {
        if (isFiniteBound(g_upper_[k])) row_sides.push_back({k, Side::kUpper, g_upper_[k]});
        if (isFiniteBound(g_lower_[k])) row_sides.push_back({k, Side::kLower, g_lower_[k]});
      }
      const std::vector<double*> blocks = blocksOf(row);
      for (const ConstraintSide& side : row_sides) {
        const int multiplier = static_cast<int>(sides_.size());
        sides_.push_back(side);
        ceres_problem_.AddResidualBlock(new ConstraintResidual(shared_, side, multiplier, row), nullptr, blocks);
      }
    }
  }

  void setVariableBounds() {
    for (int i = 0; i < n_; ++i) {
      double* block = &shared_.x[i];
      if (!ceres_problem_.HasParameterBlock(block)) continue;  // appears in no residual
      if (x_lower_[i] == x_upper_[i]) {
        ceres_problem_.SetParameterBlockConstant(block);
        continue;
      }
      if (isFiniteBound(x_lower_[i])) ceres_problem_.SetParameterLowerBound(block, 0, x_lower_[i]);
      if (isFiniteBound(x_upper_[i])) ceres_problem_.SetParameterUpperBound(block, 0, x_upper_[i]);
    }
  }

  std::vector<double*> blocksOf(const SparseRow& row) {
    std::vector<double*> blocks;
    for (int column : row.columns) blocks.push_back(&shared_.x[column]);
    return blocks;
  }

  /// Gradient of the Ceres cost (objective plus PHR terms) at x, from the
  /// same residuals and Jacobians the blocks use.
  void computeCostGradient() {
    const SparsityPattern& residual_pattern = problem_.residualJacobianStructure();
    const SparsityPattern& constraint_pattern = problem_.jacobianStructure();
    problem_.residuals(shared_.x, shared_.residuals);
    problem_.residualJacobianValues(shared_.x, shared_.residual_jacobian);
    problem_.constraints(shared_.x, shared_.constraints);
    problem_.jacobianValues(shared_.x, shared_.constraint_jacobian);
    cost_gradient_.setZero();
    for (int e = 0; e < residual_pattern.size(); ++e) {
      const auto k = static_cast<std::size_t>(e);
      cost_gradient_[residual_pattern.cols[k]] +=
          problem_.residualScale() * shared_.residuals[residual_pattern.rows[k]] * shared_.residual_jacobian[e];
    }
    row_weight_.setZero();
    for (std::size_t j = 0; j < sides_.size(); ++j) {
      const double shifted =
          sides_[j].value(shared_.constraints[sides_[j].row]) + shared_.lambda[static_cast<int>(j)] / shared_.mu;
      if (sides_[j].side == Side::kEquality || shifted > 0.0) {
        row_weight_[sides_[j].row] += shared_.mu * shifted * sides_[j].sign();
      }
    }
    for (int e = 0; e < constraint_pattern.size(); ++e) {
      const auto k = static_cast<std::size_t>(e);
      cost_gradient_[constraint_pattern.cols[k]] +=
          row_weight_[constraint_pattern.rows[k]] * shared_.constraint_jacobian[e];
    }
  }

  /// Holds the variables on a bound whose gradient points out and releases
  /// the held ones whose gradient points in; true if the set changed.
  bool updateActiveSet() {
    computeCostGradient();
    bool changed = false;
    for (int i = 0; i < n_; ++i) {
      double* block = &shared_.x[i];
      if (x_lower_[i] == x_upper_[i] || !ceres_problem_.HasParameterBlock(block)) continue;
      const double scale_lower = 1e-10 * std::max(1.0, std::abs(x_lower_[i]));
      const double scale_upper = 1e-10 * std::max(1.0, std::abs(x_upper_[i]));
      const bool at_lower = isFiniteBound(x_lower_[i]) && shared_.x[i] <= x_lower_[i] + scale_lower;
      const bool at_upper = isFiniteBound(x_upper_[i]) && shared_.x[i] >= x_upper_[i] - scale_upper;
      const double gradient = cost_gradient_[i];
      auto& is_held = held_[static_cast<std::size_t>(i)];
      if (!is_held && ((at_lower && gradient > 0.0) || (at_upper && gradient < 0.0))) {
        shared_.x[i] = at_lower ? x_lower_[i] : x_upper_[i];
        ceres_problem_.SetParameterBlockConstant(block);
        is_held = 1;
        changed = true;
      } else if (is_held && ((at_lower && gradient < 0.0) || (at_upper && gradient > 0.0))) {
        ceres_problem_.SetParameterBlockVariable(block);
        is_held = 0;
        changed = true;
      }
    }
    return changed;
  }

  const NonlinearProgram& problem_;
  const int n_, m_;
  Eigen::VectorXd x_lower_, x_upper_, g_lower_, g_upper_;
  // The callback must outlive the Ceres problem that points to it.
  SharedEvaluation shared_;
  ceres::Problem ceres_problem_;
  std::vector<ConstraintSide> sides_;
  Eigen::VectorXd cost_gradient_, row_weight_, objective_gradient_;
  std::vector<char> held_;  ///< 1: variable held at its bound by the active set
};

/// What the outer loop leaves behind for the result.
struct OuterLoopState {
  int iterations = 0;
  double violation = std::numeric_limits<double>::infinity();
  double previous_violation = std::numeric_limits<double>::infinity();
  double last_stationarity = std::numeric_limits<double>::infinity();
  int stalled_at_max_penalty = 0;
  ceres::Solver::Summary summary;
};

/// Counts outer iterations whose violation stays above tolerance and stops
/// falling under the largest penalty; after two, ends the run. A violation
/// far above the tolerance is a stationary point of the violation (local
/// infeasibility); one just above it is the ill-conditioning of a large
/// penalty (seen on the N = 50 time-optimal reference, which Ipopt solves),
/// so it is a solver failure, not an infeasibility claim.
bool stalledAtMaxPenalty(OuterLoopState& state, bool at_max_penalty, SolveResult& result) {
  if (at_max_penalty && state.violation > 1.0 && state.violation > 0.99 * state.previous_violation) {
    ++state.stalled_at_max_penalty;
  } else {
    state.stalled_at_max_penalty = 0;
  }
  if (state.stalled_at_max_penalty < 2) return false;
  const bool far = state.violation > kInfeasibleViolation;
  result.status = far ? SolveStatus::kInfeasible : SolveStatus::kSolverError;
  result.message = std::string(far ? "locally infeasible" : "augmented Lagrangian stalled near feasibility") +
                   ": constraint violation stationary at " + std::to_string(state.violation) +
                   " x its tolerance under the largest penalty (not a certificate)";
  return true;
}

/// The augmented-Lagrangian outer iterations: solve the subproblem, test
/// optimality, update the multipliers and, where the violation did not fall
/// enough, the penalty. Sets result's status and message.
OuterLoopState runOuterLoop(AugmentedLagrangian& lagrangian, const CeresSolver::Options& options,
                            const ceres::Solver::Options& solver_options, SolveResult& result) {
  OuterLoopState state;
  result.status = SolveStatus::kIterationLimit;
  result.message = "augmented Lagrangian: outer iterations exhausted";
  for (int outer = 0; outer < options.max_outer_iterations; ++outer) {
    state.iterations += lagrangian.solveSubproblem(solver_options, state.summary);
    if (ceresFailed(state.summary)) {
      result.status = SolveStatus::kSolverError;
      result.message = "Ceres failed: " + state.summary.message;
      break;
    }
    state.violation = lagrangian.violation(options.constraint_tolerance);
    const Eigen::VectorXd updated = lagrangian.updatedMultipliers();
    const auto [stationarity, stationarity_limit] = lagrangian.stationarity(options.optimality_tolerance);
    state.last_stationarity = stationarity;
    if (stationarity <= stationarity_limit && state.violation <= 1.0) {
      result.status = SolveStatus::kOptimal;
      result.message = "augmented Lagrangian converged after " + std::to_string(outer + 1) + " outer iterations";
      result.multipliers = lagrangian.rowMultipliers(updated);
      break;
    }
    if (!std::isfinite(state.violation)) {
      result.status = SolveStatus::kSolverError;
      result.message = "constraints are not finite at the Ceres solution";
      break;
    }
    lagrangian.setMultipliers(updated);
    if (stalledAtMaxPenalty(state, lagrangian.penalty() >= options.max_penalty, result)) break;
    // Grow the penalty only when the violation is not falling fast enough; a
    // subproblem that needs more iterations just continues from x.
    if (state.violation > 1.0 && state.violation > options.required_decrease * state.previous_violation) {
      lagrangian.setPenalty(std::min(lagrangian.penalty() * options.penalty_growth, options.max_penalty));
    }
    state.previous_violation = state.violation;
  }
  return state;
}

SolveResult invalidProblem(SolveResult result, const char* message) {
  result.status = SolveStatus::kInvalidProblem;
  result.message = message;
  return result;
}

}  // namespace

SolveResult CeresSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const auto setup_start = Clock::now();
  SolveResult result;
  result.options = options();
  if (!(problem.residualScale() > 0.0) || !std::isfinite(problem.residualScale())) {
    return invalidProblem(std::move(result), "residualScale() must be finite and > 0");
  }
  AugmentedLagrangian lagrangian(problem, x0, options_.initial_penalty);
  if (!lagrangian.constraintsFiniteAtStart()) {
    return invalidProblem(std::move(result), "constraints are not finite at the start point");
  }
  lagrangian.build();
  const ceres::Solver::Options solver_options = subproblemOptions(options_);
  if (std::string invalid; !solver_options.IsValid(&invalid)) {
    result.status = SolveStatus::kSolverError;
    result.message = "Ceres options rejected: " + invalid;
    return result;
  }
  result.setup_ms = millisecondsSince(setup_start);

  const auto solve_start = Clock::now();
  const OuterLoopState state = runOuterLoop(lagrangian, options_, solver_options, result);
  result.solve_ms = millisecondsSince(solve_start);
  result.iterations = state.iterations;
  result.solver_status = ceres::TerminationTypeToString(state.summary.termination_type);
  result.solver_status_code = static_cast<int>(state.summary.termination_type);
  if (result.status == SolveStatus::kIterationLimit) {
    result.message += ", largest constraint violation " + std::to_string(state.violation) +
                      " x its tolerance, projected gradient " + std::to_string(state.last_stationarity);
  }
  if (lagrangian.x().allFinite()) result.x = lagrangian.x();
  return result;
}

}  // namespace catchopt
