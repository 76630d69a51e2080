#include "catchopt/solvers/solver.hpp"

#include <chrono>
#include <cmath>
#include <exception>

namespace catchopt {

std::string unsupportedReason(const SolverCapabilities& capabilities, const NonlinearProgram& problem) {
  const std::string prefix = "backend cannot solve '" + problem.name() + "': ";
  if (!capabilities.problem_prefixes.empty()) {
    bool matches = false;
    for (const auto& p : capabilities.problem_prefixes) {
      if (problem.name().rfind(p, 0) == 0) matches = true;
    }
    if (!matches) return prefix + "it only solves problems of kind " + capabilities.problem_prefixes.front();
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
