// NloptSolver::solveImpl: the adapter from a NonlinearProgram to NLopt's
// dense callbacks (fixed variables eliminated, rows split into equalities
// and one-sided inequalities), the run, and the mapping of NLopt's results
// onto SolveStatus.

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "catchopt/problems/bound_violation.hpp"
#include "catchopt/solvers/nlopt_solver.hpp"

namespace catchopt {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// NLopt is given this share of Options::constraint_tolerance, so that a
/// point it accepts (MMA/CCSAQ stop right at their tolerance) passes the
/// check of the result against the full tolerance.
constexpr double kNloptToleranceShare = 0.1;

/// One nonzero of the sparse Jacobian copied into a dense NLopt gradient.
struct Scatter {
  int entry;   ///< index into jacobianValues()
  int offset;  ///< row * num_free + reduced column in NLopt's row-major gradient
  double sign;
};

/// Everything the NLopt callbacks touch, allocated once per solve so that no
/// callback allocates (the dense gradients are NLopt's own arrays).
struct Adapter {
  const NonlinearProgram& problem;
  int num_full = 0;
  std::vector<int> free_variables;  ///< reduced index -> full index
  Eigen::VectorXd x_full, gradient_full, g_values, jacobian_values;

  std::vector<int> equality_rows;
  std::vector<double> equality_targets;
  std::vector<Scatter> equality_scatter;

  std::vector<int> inequality_rows;       ///< row of g for each NLopt inequality
  std::vector<double> inequality_signs;   ///< +1: g - bound <= 0, -1: bound - g <= 0
  std::vector<double> inequality_bounds;
  std::vector<Scatter> inequality_scatter;

  // The equality and inequality callbacks come at the same x; g and its
  // Jacobian are evaluated once per point.
  Eigen::VectorXd cached_x;
  bool cached_values = false;
  bool cached_jacobian = false;

  std::string failure;  ///< why a callback stopped the run

  explicit Adapter(const NonlinearProgram& p) : problem(p) {}

  void setPoint(const double* x) {
    for (std::size_t j = 0; j < free_variables.size(); ++j) x_full[free_variables[j]] = x[j];
  }

  void evaluateConstraints(const double* x, bool with_jacobian) {
    setPoint(x);
    const bool same_point = cached_values && x_full == cached_x;
    if (!same_point) {
      cached_x = x_full;
      cached_values = false;
      cached_jacobian = false;
    }
    if (!cached_values) {
      problem.constraints(x_full, g_values);
      if (!g_values.allFinite()) stop("constraint values are not finite");
      cached_values = true;
    }
    if (with_jacobian && !cached_jacobian) {
      problem.jacobianValues(x_full, jacobian_values);
      if (!jacobian_values.allFinite()) stop("constraint Jacobian is not finite");
      cached_jacobian = true;
    }
  }

  [[noreturn]] void stop(const std::string& why) {
    failure = why;
    throw nlopt::forced_stop();
  }
};

double objectiveCallback(unsigned n, const double* x, double* gradient, void* data) {
  auto& adapter = *static_cast<Adapter*>(data);
  adapter.setPoint(x);
  const double f = adapter.problem.objective(adapter.x_full);
  if (!std::isfinite(f)) adapter.stop("objective is not finite");
  if (gradient != nullptr) {
    adapter.problem.objectiveGradient(adapter.x_full, adapter.gradient_full);
    for (unsigned j = 0; j < n; ++j) gradient[j] = adapter.gradient_full[adapter.free_variables[j]];
    for (unsigned j = 0; j < n; ++j) {
      if (!std::isfinite(gradient[j])) adapter.stop("objective gradient is not finite");
    }
  }
  return f;
}

void equalityCallback(unsigned m, double* result, unsigned n, const double* x, double* gradient, void* data) {
  auto& adapter = *static_cast<Adapter*>(data);
  adapter.evaluateConstraints(x, gradient != nullptr);
  for (unsigned r = 0; r < m; ++r) {
    result[r] = adapter.g_values[adapter.equality_rows[r]] - adapter.equality_targets[r];
  }
  if (gradient != nullptr) {
    std::fill(gradient, gradient + static_cast<std::size_t>(m) * n, 0.0);
    for (const Scatter& s : adapter.equality_scatter) gradient[s.offset] += s.sign * adapter.jacobian_values[s.entry];
  }
}

void inequalityCallback(unsigned m, double* result, unsigned n, const double* x, double* gradient, void* data) {
  auto& adapter = *static_cast<Adapter*>(data);
  adapter.evaluateConstraints(x, gradient != nullptr);
  for (unsigned r = 0; r < m; ++r) {
    result[r] = adapter.inequality_signs[r] * (adapter.g_values[adapter.inequality_rows[r]] - adapter.inequality_bounds[r]);
  }
  if (gradient != nullptr) {
    std::fill(gradient, gradient + static_cast<std::size_t>(m) * n, 0.0);
    for (const Scatter& s : adapter.inequality_scatter) {
      gradient[s.offset] += s.sign * adapter.jacobian_values[s.entry];
    }
  }
}

nlopt::algorithm localAlgorithm(const std::string& name) {
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "ccsaq") return nlopt::LD_CCSAQ;
  return nlopt::LD_LBFGS;
}

nlopt::algorithm mainAlgorithm(const std::string& name) {
  if (name == "auglag") return nlopt::AUGLAG;
  if (name == "auglag_eq") return nlopt::AUGLAG_EQ;
  return localAlgorithm(name);
}

std::string resultName(int code) {
  switch (code) {
    case NLOPT_SUCCESS: return "NLOPT_SUCCESS";
    case NLOPT_STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED: return "NLOPT_FTOL_REACHED";
    case NLOPT_XTOL_REACHED: return "NLOPT_XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
    case NLOPT_FAILURE: return "NLOPT_FAILURE";
    case NLOPT_INVALID_ARGS: return "NLOPT_INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: return "NLOPT_FORCED_STOP";
    default: return "NLOPT_UNKNOWN";
  }
}

/// Fixed variables (x_L == x_U, e.g. b_0 = b_init) are eliminated: NLopt's
/// MMA/CCSAQ divide by the box width, and it keeps the dense blocks small.
/// Sets the adapter's full point and free variables; returns, per full
/// index, the reduced index (-1 for a fixed variable).
std::vector<int> eliminateFixedVariables(Adapter& adapter, const Eigen::VectorXd& x0, const Eigen::VectorXd& x_lower,
                                         const Eigen::VectorXd& x_upper) {
  const int n = static_cast<int>(x0.size());
  adapter.num_full = n;
  adapter.x_full = x0.cwiseMax(x_lower).cwiseMin(x_upper);
  adapter.gradient_full.resize(n);
  std::vector<int> reduced_of_full(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (x_lower[i] == x_upper[i]) {
      adapter.x_full[i] = x_lower[i];
    } else {
      reduced_of_full[static_cast<std::size_t>(i)] = static_cast<int>(adapter.free_variables.size());
      adapter.free_variables.push_back(i);
    }
  }
  return reduced_of_full;
}

/// Where each row of g went: its NLopt equality, upper and lower inequality
/// (-1: none), and the tolerance NLopt gets for each of them.
struct RowSplit {
  std::vector<int> equality_position, upper_position, lower_position;
  std::vector<double> equality_tolerances, inequality_tolerances;
};

/// An equality row is one NLopt equality; each finite side of another row
/// is one NLopt inequality c <= 0.
RowSplit splitRows(Adapter& adapter, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper,
                   double constraint_tolerance) {
  const int m = static_cast<int>(g_lower.size());
  const double tolerance = kNloptToleranceShare * constraint_tolerance;
  adapter.g_values.resize(m);
  RowSplit split;
  split.equality_position.assign(static_cast<std::size_t>(m), -1);
  split.upper_position.assign(static_cast<std::size_t>(m), -1);
  split.lower_position.assign(static_cast<std::size_t>(m), -1);
  auto addInequality = [&](int k, double sign, double bound) {
    adapter.inequality_rows.push_back(k);
    adapter.inequality_signs.push_back(sign);
    adapter.inequality_bounds.push_back(bound);
    split.inequality_tolerances.push_back(rowTolerance(tolerance, bound));
  };
  for (int k = 0; k < m; ++k) {
    const auto index = static_cast<std::size_t>(k);
    if (g_lower[k] == g_upper[k]) {
      split.equality_position[index] = static_cast<int>(adapter.equality_rows.size());
      adapter.equality_rows.push_back(k);
      adapter.equality_targets.push_back(g_lower[k]);
      split.equality_tolerances.push_back(rowTolerance(tolerance, g_lower[k]));
      continue;
    }
    if (isFiniteBound(g_upper[k])) {
      split.upper_position[index] = static_cast<int>(adapter.inequality_rows.size());
      addInequality(k, 1.0, g_upper[k]);
    }
    if (isFiniteBound(g_lower[k])) {
      split.lower_position[index] = static_cast<int>(adapter.inequality_rows.size());
      addInequality(k, -1.0, g_lower[k]);
    }
  }
  return split;
}

/// Where each nonzero of the sparse Jacobian goes in NLopt's dense,
/// row-major constraint gradients (derivatives by fixed variables dropped).
void scatterJacobian(Adapter& adapter, const RowSplit& split, const std::vector<int>& reduced_of_full) {
  const SparsityPattern& jacobian = adapter.problem.jacobianStructure();
  const int num_free = static_cast<int>(adapter.free_variables.size());
  adapter.jacobian_values.resize(jacobian.size());
  for (int entry = 0; entry < jacobian.size(); ++entry) {
    const auto e = static_cast<std::size_t>(entry);
    const int column = reduced_of_full[static_cast<std::size_t>(jacobian.cols[e])];
    if (column < 0) continue;  // derivative with respect to a fixed variable
    const auto r = static_cast<std::size_t>(jacobian.rows[e]);
    if (split.equality_position[r] >= 0) {
      adapter.equality_scatter.push_back({entry, split.equality_position[r] * num_free + column, 1.0});
    }
    if (split.upper_position[r] >= 0) {
      adapter.inequality_scatter.push_back({entry, split.upper_position[r] * num_free + column, 1.0});
    }
    if (split.lower_position[r] >= 0) {
      adapter.inequality_scatter.push_back({entry, split.lower_position[r] * num_free + column, -1.0});
    }
  }
}

/// The free variables' start point and box, with NLopt's HUGE_VAL for an
/// absent bound.
struct FreeBox {
  std::vector<double> x, lower, upper;
};

FreeBox freeBox(const Adapter& adapter, const Eigen::VectorXd& x_lower, const Eigen::VectorXd& x_upper) {
  const std::size_t num_free = adapter.free_variables.size();
  FreeBox box{std::vector<double>(num_free), std::vector<double>(num_free), std::vector<double>(num_free)};
  for (std::size_t j = 0; j < num_free; ++j) {
    const int i = adapter.free_variables[j];
    box.x[j] = adapter.x_full[i];
    box.lower[j] = isFiniteBound(x_lower[i]) ? x_lower[i] : -HUGE_VAL;
    box.upper[j] = isFiniteBound(x_upper[i]) ? x_upper[i] : HUGE_VAL;
  }
  return box;
}

void configureOptimizer(nlopt::opt& optimizer, const NloptSolver::Options& options, Adapter& adapter,
                        const RowSplit& split, const FreeBox& box) {
  optimizer.set_lower_bounds(box.lower);
  optimizer.set_upper_bounds(box.upper);
  optimizer.set_min_objective(objectiveCallback, &adapter);
  if (!adapter.equality_rows.empty()) {
    optimizer.add_equality_mconstraint(equalityCallback, &adapter, split.equality_tolerances);
  }
  if (!adapter.inequality_rows.empty()) {
    optimizer.add_inequality_mconstraint(inequalityCallback, &adapter, split.inequality_tolerances);
  }
  optimizer.set_xtol_rel(options.xtol_rel);
  optimizer.set_ftol_rel(options.ftol_rel);
  optimizer.set_maxeval(options.max_evaluations);
  if (options.max_time_s > 0.0) optimizer.set_maxtime(options.max_time_s);
  if (options.algorithm == "auglag" || options.algorithm == "auglag_eq") {
    nlopt::opt local(localAlgorithm(options.local_algorithm), optimizer.get_dimension());
    local.set_xtol_rel(options.local_xtol_rel);
    local.set_ftol_rel(options.local_ftol_rel);
    optimizer.set_local_optimizer(local);
  }
}

/// How NLopt's run ended: its result code and, where it threw, the text.
struct NloptOutcome {
  int code = NLOPT_FAILURE;
  std::string thrown;
  int evaluations = 0;
};

/// Runs the optimizer from x; x holds the last point NLopt reported (its
/// best point on a stop).
NloptOutcome optimize(nlopt::opt& optimizer, std::vector<double>& x) {
  NloptOutcome outcome;
  double f = 0.0;
  try {
    outcome.code = optimizer.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    outcome.code = NLOPT_ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    outcome.code = NLOPT_FORCED_STOP;
  } catch (const std::invalid_argument& error) {
    outcome.code = NLOPT_INVALID_ARGS;
    outcome.thrown = error.what();
  } catch (const std::bad_alloc&) {
    outcome.code = NLOPT_OUT_OF_MEMORY;
  } catch (const std::exception& error) {  // nlopt throws std::runtime_error for NLOPT_FAILURE
    outcome.code = optimizer.last_optimize_result();
    if (outcome.code >= 0) outcome.code = NLOPT_FAILURE;
    outcome.thrown = error.what();
  }
  outcome.evaluations = optimizer.get_numevals();
  return outcome;
}

/// SolveStatus from NLopt's code and the scaled violation at the result;
/// why: the callback's or NLopt's reason for a failure, if any.
void classify(SolveResult& result, int code, double violation, const std::string& why) {
  const bool converged = code == NLOPT_SUCCESS || code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED ||
                         code == NLOPT_STOPVAL_REACHED;
  const std::string violation_text =
      "largest constraint violation " + std::to_string(violation) + " x its tolerance";
  if (converged && violation <= 1.0) {
    result.status = SolveStatus::kOptimal;
    result.message = "converged (" + result.solver_status + ")";
  } else if (converged) {
    // A local method that stops at an infeasible point proves nothing about
    // the problem; it is reported as a failure, not as infeasibility.
    result.status = SolveStatus::kSolverError;
    result.message = "stopped (" + result.solver_status + ") at an infeasible point, " + violation_text +
                     " (NLopt does not certify infeasibility)";
  } else if (code == NLOPT_MAXEVAL_REACHED || code == NLOPT_MAXTIME_REACHED) {
    result.status = SolveStatus::kIterationLimit;
    result.message = "stopped by " + result.solver_status + ", " + violation_text;
  } else {
    result.status = SolveStatus::kSolverError;
    result.message = result.solver_status + (why.empty() ? "" : ": " + why) + ", " + violation_text;
  }
}

}  // namespace

SolveResult NloptSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const auto setup_start = Clock::now();
  SolveResult result;
  result.options = options();
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  Eigen::VectorXd x_lower(n), x_upper(n), g_lower(m), g_upper(m);
  problem.variableBounds(x_lower, x_upper);
  problem.constraintBounds(g_lower, g_upper);
  // Inverted bounds are refused by Solver::solve before solveImpl runs.

  Adapter adapter(problem);
  const std::vector<int> reduced_of_full = eliminateFixedVariables(adapter, x0, x_lower, x_upper);
  const RowSplit split = splitRows(adapter, g_lower, g_upper, options_.constraint_tolerance);
  scatterJacobian(adapter, split, reduced_of_full);
  FreeBox box = freeBox(adapter, x_lower, x_upper);

  NloptOutcome outcome;
  if (box.x.empty()) {
    // Nothing to optimise: the point is fixed by its bounds.
    outcome.code = NLOPT_SUCCESS;
    result.setup_ms = millisecondsSince(setup_start);
    result.solve_ms = 0.0;
  } else {
    nlopt::opt optimizer(mainAlgorithm(options_.algorithm), static_cast<unsigned>(box.x.size()));
    configureOptimizer(optimizer, options_, adapter, split, box);
    result.setup_ms = millisecondsSince(setup_start);
    const auto solve_start = Clock::now();
    outcome = optimize(optimizer, box.x);
    result.solve_ms = millisecondsSince(solve_start);
  }

  adapter.setPoint(box.x.data());
  result.x = adapter.x_full;
  result.iterations = outcome.evaluations;
  result.solver_status_code = outcome.code;
  result.solver_status = resultName(outcome.code);
  const double violation = result.x.allFinite() ? scaledViolation(problem, result.x, options_.constraint_tolerance)
                                                : std::numeric_limits<double>::infinity();
  classify(result, outcome.code, violation, !adapter.failure.empty() ? adapter.failure : outcome.thrown);
  if (!result.x.allFinite()) result.x.resize(0);
  return result;
}

}  // namespace catchopt
