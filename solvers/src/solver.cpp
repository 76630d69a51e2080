#include "catchopt/solvers/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "catchopt/problems/path_objective.hpp"

namespace catchopt {

namespace {

template <class T>
bool listed(const std::vector<T>& accepted, T value) {
  return accepted.empty() || std::find(accepted.begin(), accepted.end(), value) != accepted.end();
}

template <class T>
std::string listText(const std::vector<T>& values) {
  std::string text;
  for (const T value : values) text += (text.empty() ? "" : ", ") + std::string(toString(value));
  return text;
}

// The typed structure test: families, then the path objective (a
// time-energy problem is a path-parameter problem but not a time-optimal one).
std::string structureReason(const SolverCapabilities& capabilities, const ProblemStructure& structure) {
  if (!listed(capabilities.problem_families, structure.family)) {
    return "it only solves " + listText(capabilities.problem_families) + " problems, this one is " +
           toString(structure.family);
  }
  if (structure.family == ProblemFamily::kPathParameter &&
      !listed(capabilities.path_objectives, structure.path_objective)) {
    return "it only solves path-parameter problems with the " + listText(capabilities.path_objectives) +
           " objective, this one has " + std::string(toString(structure.path_objective));
  }
  return "";
}

}  // namespace

std::string unsupportedReason(const SolverCapabilities& capabilities, const NonlinearProgram& problem) {
  const std::string prefix = "backend cannot solve '" + problem.name() + "': ";
  if (const std::string reason = structureReason(capabilities, problem.structure()); !reason.empty()) {
    return prefix + reason;
  }
  if (!capabilities.general_objective && problem.objectiveKind() != ObjectiveKind::kLeastSquares) {
    return prefix + "it needs a least-squares objective";
  }
  const int m = problem.numConstraints();
  if (m > 0) {
    Eigen::VectorXd lower(m), upper(m);
    problem.constraintBounds(lower, upper);
    const std::vector<bool> linear = problem.linearConstraints();
    for (int k = 0; k < m; ++k) {
      const bool equality = lower[k] == upper[k];
      if (equality && !capabilities.equality_constraints) return prefix + "it takes no equality constraints";
      if (!equality && !capabilities.inequality_constraints) return prefix + "it takes no inequality constraints";
      if (!linear[static_cast<std::size_t>(k)] && !capabilities.nonlinear_constraints) {
        return prefix + "it takes no nonlinear constraints";
      }
    }
  }
  return "";
}

namespace {

// The session of a backend without one of its own: every solve is a full
// Solver::solve() (setup included), with the warm start handed over through
// Solver::setWarmStart().
class OneShotSession final : public SolverSession {
 public:
  OneShotSession(Solver& solver, const NonlinearProgram& program) : SolverSession(program), solver_(solver) {}

  using SolverSession::setWarmStart;
  void setWarmStart(const Eigen::VectorXd& x, const SolveResult& duals) override {
    warm_ = duals;
    warm_.x = x;
    has_warm_ = true;
  }
  void clearWarmStart() override { has_warm_ = false; }

  const SolveResult& solve(const Eigen::VectorXd& x0) override {
    // A backend without a dual warm start ignores setWarmStart() and starts
    // from the x it is given: the warm start's primal point.
    if (has_warm_) {
      solver_.setWarmStart(warm_);
      result_ = solver_.solve(program(), warm_.x);
    } else {
      solver_.clearWarmStart();
      result_ = solver_.solve(program(), x0);
    }
    if (result_.isOptimal()) setWarmStart(result_);
    return result_;
  }

 private:
  Solver& solver_;
  bool has_warm_ = false;
  SolveResult warm_;
  SolveResult result_;
};

}  // namespace

std::unique_ptr<SolverSession> Solver::prepare(const NonlinearProgram& program) {
  return std::make_unique<OneShotSession>(*this, program);
}

SolveResult Solver::solve(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  SolveResult result;
  result.solver = name();
  result.options = options();
  const int n = problem.numVariables();
  if (x0.size() != 0 && x0.size() != n) {
    result.status = SolveStatus::kInvalidProblem;
    result.message = "start point has " + std::to_string(x0.size()) + " entries, problem has " + std::to_string(n) +
                     " variables";
    return result;
  }
  if (!x0.allFinite()) {
    result.status = SolveStatus::kInvalidProblem;
    result.message = "start point is not finite";
    return result;
  }
  // A program that knows it is infeasible (a fixed b_init above its speed
  // bound) is answered here, for every backend, without calling it.
  if (const std::string& reason = problem.knownInfeasibility(); !reason.empty()) {
    result.status = SolveStatus::kInfeasible;
    result.solver_status = "known_infeasible";
    result.message = reason;
    return result;
  }
  // Inverted bounds make a problem invalid for every backend: checked once here.
  {
    const int m = problem.numConstraints();
    Eigen::VectorXd x_lower(n), x_upper(n), g_lower(m), g_upper(m);
    problem.variableBounds(x_lower, x_upper);
    problem.constraintBounds(g_lower, g_upper);
    for (int i = 0; i < n; ++i) {
      if (x_lower[i] > x_upper[i]) {
        result.status = SolveStatus::kInvalidProblem;
        result.message = "variable " + std::to_string(i) + " has lower bound above upper bound";
        return result;
      }
    }
    for (int k = 0; k < m; ++k) {
      if (g_lower[k] > g_upper[k]) {
        result.status = SolveStatus::kInvalidProblem;
        result.message = "constraint " + std::to_string(k) + " has lower bound above upper bound";
        return result;
      }
    }
  }
  if (const std::string reason = unsupportedReason(capabilities(), problem); !reason.empty()) {
    result.status = SolveStatus::kUnsupported;
    result.message = reason;
    return result;
  }
  Eigen::VectorXd start = x0;
  if (start.size() == 0) {
    start.resize(n);
    problem.startingPoint(start);
  }
  try {
    result = solveImpl(problem, start);
  } catch (const std::exception& error) {
    // A backend that throws is a failed solve, not a crash of the caller.
    result = SolveResult{};
    result.status = SolveStatus::kSolverError;
    result.message = std::string("backend threw: ") + error.what();
  }
  result.solver = name();
  if (result.options.empty()) result.options = options();
  if (result.hasSolution() && result.x.size() == n && result.x.allFinite()) {
    result.objective_value = problem.objective(result.x);
  }
  return result;
}

}  // namespace catchopt
