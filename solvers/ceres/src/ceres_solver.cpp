// CeresSolver::solveImpl: the residual blocks, the shared evaluation of the
// problem at each point, and the augmented-Lagrangian outer loop (see the
// header for the method and its references).

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/solvers/ceres_solver.hpp"
#include "ceres_residuals.hpp"

namespace catchopt {

namespace {

using namespace ceres_backend;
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

bool finiteBound(double value) { return std::abs(value) < kInfinity; }

double rowTolerance(double tolerance, double bound) {
  return tolerance * std::max(1.0, finiteBound(bound) ? std::abs(bound) : 1.0);
}

/// Largest violation of bounds and constraint rows at x, scaled by the row
/// tolerances (<= 1: within tolerance).
double scaledViolation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower, const Eigen::VectorXd& x_upper,
                       const Eigen::VectorXd& g, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper,
                       double tolerance) {
  double worst = 0.0;
  auto account = [&](double value, double lower, double upper) {
    if (!std::isfinite(value)) {
      worst = std::numeric_limits<double>::infinity();
      return;
    }
    if (finiteBound(lower)) worst = std::max(worst, (lower - value) / rowTolerance(tolerance, lower));
    if (finiteBound(upper)) worst = std::max(worst, (value - upper) / rowTolerance(tolerance, upper));
  };
  for (int i = 0; i < x.size(); ++i) account(x[i], x_lower[i], x_upper[i]);
  for (int k = 0; k < g.size(); ++k) account(g[k], g_lower[k], g_upper[k]);
  return worst;
}

ceres::LinearSolverType linearSolver(const std::string& name) {
  if (name == "dense_normal_cholesky") return ceres::DENSE_NORMAL_CHOLESKY;
  if (name == "dense_qr") return ceres::DENSE_QR;
  return ceres::SPARSE_NORMAL_CHOLESKY;
}

}  // namespace

SolveResult CeresSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const auto setup_start = Clock::now();
  SolveResult result;
  result.options = options();
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  const int num_residuals = problem.numResiduals();
  if (!(problem.residualScale() > 0.0) || !std::isfinite(problem.residualScale())) {
    result.status = SolveStatus::kInvalidProblem;
    result.message = "residualScale() must be finite and > 0";
    return result;
  }

  Eigen::VectorXd x_lower(n), x_upper(n), g_lower(m), g_upper(m);
  problem.variableBounds(x_lower, x_upper);
  problem.constraintBounds(g_lower, g_upper);
  // Inverted bounds are refused by Solver::solve before solveImpl runs.

  // The callback must outlive the Ceres problem that points to it.
  SharedEvaluation shared(problem);
  shared.x = x0.cwiseMax(x_lower).cwiseMin(x_upper);
  shared.sqrt_scale = std::sqrt(problem.residualScale());
  shared.residuals.resize(num_residuals);
  shared.residual_jacobian.resize(problem.residualJacobianStructure().size());
  shared.constraints.resize(m);
  shared.constraint_jacobian.resize(problem.jacobianStructure().size());
  shared.mu = options_.initial_penalty;
  problem.constraints(shared.x, shared.constraints);
  if (!shared.constraints.allFinite()) {
    result.status = SolveStatus::kInvalidProblem;
    result.message = "constraints are not finite at the start point";
    return result;
  }

  ceres::Problem::Options problem_options;
  problem_options.evaluation_callback = &shared;
  ceres::Problem ceres_problem(problem_options);

  std::vector<SparseRow> residual_rows = rowsOf(problem.residualJacobianStructure(), num_residuals);
  for (int k = 0; k < num_residuals; ++k) {
    SparseRow& row = residual_rows[static_cast<std::size_t>(k)];
    if (row.columns.empty()) continue;  // a constant residual does not move the minimiser
    std::vector<double*> blocks;
    for (int column : row.columns) blocks.push_back(&shared.x[column]);
    ceres_problem.AddResidualBlock(new ObjectiveResidual(shared, k, std::move(row)), nullptr, blocks);
  }
  // Each finite side of each row is one PHR residual with its multiplier. A
  // row with no variables is constant: Ceres cannot change it; it still
  // counts in the violation checked below.
  std::vector<SparseRow> constraint_rows = rowsOf(problem.jacobianStructure(), m);
  std::vector<ConstraintSide> sides;
  for (int k = 0; k < m; ++k) {
    const SparseRow& row = constraint_rows[static_cast<std::size_t>(k)];
    if (row.columns.empty()) continue;
    std::vector<ConstraintSide> row_sides;
    if (g_lower[k] == g_upper[k]) {
      row_sides.push_back({k, Side::kEquality, g_lower[k]});
    } else {
      if (finiteBound(g_upper[k])) row_sides.push_back({k, Side::kUpper, g_upper[k]});
      if (finiteBound(g_lower[k])) row_sides.push_back({k, Side::kLower, g_lower[k]});
    }
    std::vector<double*> blocks;
    for (int column : row.columns) blocks.push_back(&shared.x[column]);
    for (const ConstraintSide& side : row_sides) {
      const int multiplier = static_cast<int>(sides.size());
      sides.push_back(side);
      ceres_problem.AddResidualBlock(new ConstraintResidual(shared, side, multiplier, row), nullptr, blocks);
    }
  }
  shared.lambda = Eigen::VectorXd::Zero(static_cast<int>(sides.size()));
  for (int i = 0; i < n; ++i) {
    double* block = &shared.x[i];
    if (!ceres_problem.HasParameterBlock(block)) continue;  // appears in no residual
    if (x_lower[i] == x_upper[i]) {
      ceres_problem.SetParameterBlockConstant(block);
      continue;
    }
    if (finiteBound(x_lower[i])) ceres_problem.SetParameterLowerBound(block, 0, x_lower[i]);
    if (finiteBound(x_upper[i])) ceres_problem.SetParameterUpperBound(block, 0, x_upper[i]);
  }

  // Gradient of the Ceres cost (objective plus PHR terms) at shared.x, from
  // the same residuals and Jacobians the blocks use.
  const SparsityPattern& residual_pattern = problem.residualJacobianStructure();
  const SparsityPattern& constraint_pattern = problem.jacobianStructure();
  Eigen::VectorXd cost_gradient(n), row_weight(m), objective_gradient(n);
  auto computeCostGradient = [&]() {
    problem.residuals(shared.x, shared.residuals);
    problem.residualJacobianValues(shared.x, shared.residual_jacobian);
    problem.constraints(shared.x, shared.constraints);
    problem.jacobianValues(shared.x, shared.constraint_jacobian);
    cost_gradient.setZero();
    for (int e = 0; e < residual_pattern.size(); ++e) {
      const auto k = static_cast<std::size_t>(e);
      cost_gradient[residual_pattern.cols[k]] +=
          problem.residualScale() * shared.residuals[residual_pattern.rows[k]] * shared.residual_jacobian[e];
    }
    row_weight.setZero();
    for (std::size_t j = 0; j < sides.size(); ++j) {
      const double shifted =
          sides[j].value(shared.constraints[sides[j].row]) + shared.lambda[static_cast<int>(j)] / shared.mu;
      if (sides[j].side == Side::kEquality || shifted > 0.0) row_weight[sides[j].row] += shared.mu * shifted * sides[j].sign();
    }
    for (int e = 0; e < constraint_pattern.size(); ++e) {
      const auto k = static_cast<std::size_t>(e);
      cost_gradient[constraint_pattern.cols[k]] += row_weight[constraint_pattern.rows[k]] * shared.constraint_jacobian[e];
    }
  };
  std::vector<char> held(static_cast<std::size_t>(n), 0);
  auto updateActiveSet = [&]() {
    computeCostGradient();
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      double* block = &shared.x[i];
      if (x_lower[i] == x_upper[i] || !ceres_problem.HasParameterBlock(block)) continue;
      const double scale_lower = 1e-10 * std::max(1.0, std::abs(x_lower[i]));
      const double scale_upper = 1e-10 * std::max(1.0, std::abs(x_upper[i]));
      const bool at_lower = finiteBound(x_lower[i]) && shared.x[i] <= x_lower[i] + scale_lower;
      const bool at_upper = finiteBound(x_upper[i]) && shared.x[i] >= x_upper[i] - scale_upper;
      const double gradient = cost_gradient[i];
      auto& is_held = held[static_cast<std::size_t>(i)];
      if (!is_held && ((at_lower && gradient > 0.0) || (at_upper && gradient < 0.0))) {
        shared.x[i] = at_lower ? x_lower[i] : x_upper[i];
        ceres_problem.SetParameterBlockConstant(block);
        is_held = 1;
        changed = true;
      } else if (is_held && ((at_lower && gradient < 0.0) || (at_upper && gradient > 0.0))) {
        ceres_problem.SetParameterBlockVariable(block);
        is_held = 0;
        changed = true;
      }
    }
    return changed;
  };

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = linearSolver(options_.linear_solver);
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.max_num_iterations = options_.max_inner_iterations;
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.gradient_tolerance = options_.gradient_tolerance;
  solver_options.parameter_tolerance = options_.parameter_tolerance;
  solver_options.num_threads = options_.num_threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  std::string invalid;
  if (!solver_options.IsValid(&invalid)) {
    result.status = SolveStatus::kSolverError;
    result.message = "Ceres options rejected: " + invalid;
    return result;
  }
  result.setup_ms = millisecondsSince(setup_start);

  const auto solve_start = Clock::now();
  int iterations = 0;
  double violation = std::numeric_limits<double>::infinity();
  double previous_violation = violation;
  double last_stationarity = std::numeric_limits<double>::infinity();
  int stalled_at_max_penalty = 0;
  ceres::Solver::Summary summary;
  result.status = SolveStatus::kIterationLimit;
  result.message = "augmented Lagrangian: outer iterations exhausted";
  for (int outer = 0; outer < options_.max_outer_iterations; ++outer) {
    // Ceres' projected trust-region steps stall at a variable that sits on
    // its bound with the gradient pushing outward (e.g. bounded Rosenbrock
    // ends at x1 = 0.2524 instead of 0.25). Such variables are held at the
    // bound (a constant block) and the subproblem re-solved; one whose
    // gradient turns inward is released: an active-set loop on the bounds
    // (the projected-gradient optimality test of More & Toraldo 1991).
    for (int pass = 0; pass < kMaxActiveSetPasses; ++pass) {
      shared.have_values = false;
      shared.have_jacobian = false;
      ceres::Solve(solver_options, &ceres_problem, &summary);
      iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) break;
      if (!updateActiveSet()) break;
    }
    if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
      result.status = SolveStatus::kSolverError;
      result.message = "Ceres failed: " + summary.message;
      break;
    }
    problem.constraints(shared.x, shared.constraints);
    violation = scaledViolation(shared.x, x_lower, x_upper, shared.constraints, g_lower, g_upper,
                                options_.constraint_tolerance);
    // First-order multiplier update (Hestenes 1969, Powell 1969), projected
    // onto lambda >= 0 for the inequality sides (Rockafellar 1973).
    Eigen::VectorXd updated = shared.lambda;
    for (std::size_t j = 0; j < sides.size(); ++j) {
      const int index = static_cast<int>(j);
      const double step = shared.lambda[index] + shared.mu * sides[j].value(shared.constraints[sides[j].row]);
      updated[index] = sides[j].side == Side::kEquality ? step : std::max(0.0, step);
    }
    // Optimality is tested here, not taken from Ceres' termination (which
    // also stops on a stalled trust region): the projected gradient of the
    // Lagrangian with the updated multipliers, which is the gradient of the
    // Ceres cost at x (More & Toraldo 1991), must vanish within
    // optimality_tolerance * max(1, |grad f|_inf) on the free variables.
    computeCostGradient();
    problem.objectiveGradient(shared.x, objective_gradient);
    double stationarity = 0.0;
    for (int i = 0; i < n; ++i) {
      if (x_lower[i] == x_upper[i] || !ceres_problem.HasParameterBlock(&shared.x[i])) continue;
      const double projected = std::clamp(shared.x[i] - cost_gradient[i], finiteBound(x_lower[i]) ? x_lower[i] : -kInfinity,
                                          finiteBound(x_upper[i]) ? x_upper[i] : kInfinity);
      stationarity = std::max(stationarity, std::abs(projected - shared.x[i]));
    }
    const double stationarity_limit =
        options_.optimality_tolerance * std::max(1.0, objective_gradient.lpNorm<Eigen::Infinity>());
    last_stationarity = stationarity;
    const bool stationary = stationarity <= stationarity_limit;
    if (stationary && violation <= 1.0) {
      result.status = SolveStatus::kOptimal;
      result.message = "augmented Lagrangian converged after " + std::to_string(outer + 1) + " outer iterations";
      // Per row, in the convention grad f + J^T multipliers = 0 on the
      // active side: + for an upper bound, - for a lower bound.
      result.multipliers = Eigen::VectorXd::Zero(m);
      for (std::size_t j = 0; j < sides.size(); ++j) {
        result.multipliers[sides[j].row] += sides[j].sign() * updated[static_cast<int>(j)];
      }
      break;
    }
    if (!std::isfinite(violation)) {
      result.status = SolveStatus::kSolverError;
      result.message = "constraints are not finite at the Ceres solution";
      break;
    }
    shared.lambda = updated;
    const bool at_max_penalty = shared.mu >= options_.max_penalty;
    if (at_max_penalty && violation > 1.0 && violation > 0.99 * previous_violation) {
      ++stalled_at_max_penalty;
    } else {
      stalled_at_max_penalty = 0;
    }
    if (stalled_at_max_penalty >= 2) {
      // A violation that stays far above the tolerance under the largest
      // penalty is a stationary point of the violation (local
      // infeasibility); one just above it is the ill-conditioning of a large
      // penalty (seen on the N = 50 time-optimal reference, which Ipopt
      // solves), so it is a solver failure, not an infeasibility claim.
      const bool far = violation > kInfeasibleViolation;
      result.status = far ? SolveStatus::kInfeasible : SolveStatus::kSolverError;
      result.message = std::string(far ? "locally infeasible" : "augmented Lagrangian stalled near feasibility") +
                       ": constraint violation stationary at " + std::to_string(violation) +
                       " x its tolerance under the largest penalty (not a certificate)";
      break;
    }
    // Grow the penalty only when the violation is not falling fast enough; a
    // subproblem that needs more iterations just continues from x.
    if (violation > 1.0 && violation > options_.required_decrease * previous_violation) {
      shared.mu = std::min(shared.mu * options_.penalty_growth, options_.max_penalty);
    }
    previous_violation = violation;
  }
  result.solve_ms = millisecondsSince(solve_start);
  result.iterations = iterations;
  result.solver_status = ceres::TerminationTypeToString(summary.termination_type);
  result.solver_status_code = static_cast<int>(summary.termination_type);
  if (result.status == SolveStatus::kIterationLimit) {
    result.message += ", largest constraint violation " + std::to_string(violation) + " x its tolerance, projected gradient " + std::to_string(last_stationarity);
  }
  if (shared.x.allFinite()) result.x = shared.x;
  return result;
}

}  // namespace catchopt
