// ReducedSolver: the `reduced` backend on PathParameterProblem, and its
// session; a solve that does not end optimal goes to the conic backend.
#include "catchopt/solvers/reduced_solver.hpp"

#include <chrono>
#include <limits>

#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "reduced_internal.hpp"

namespace catchopt {

SolverCapabilities ReducedSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.problem_families = {ProblemFamily::kPathParameter};
  return capabilities;
}

namespace {

using detail::reduced::ReducedInteriorPoint;
using detail::reduced::ReducedProgram;
using detail::reduced::ReducedReader;
using detail::reduced::ReducedSolution;

double millisecondsSince(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

const PathParameterProblem& pathProblem(const NonlinearProgram& program) {
  return *program.structure().path_parameter;  // capabilities() admit only path-parameter problems
}

// Prepared once: the reader (the rows), the reduced programme and the
// interior-point workspace; a solve re-reads the problem's data (no
// allocation) and starts from the previous optimum when there is one.
class ReducedSession final : public SolverSession {
 public:
  ReducedSession(const ReducedSolver& solver, const NonlinearProgram& program)
      : SolverSession(program), options_(solver.getOptions()), method_(options_),
        unsupported_(unsupportedReason(solver.capabilities(), program)) {
    result_.solver = solver.name();
    result_.options = solver.options();
    result_.message.reserve(256);
    result_.solver_status.reserve(64);
    if (!unsupported_.empty()) return;
    setUp();
  }

  using SolverSession::setWarmStart;
  void setWarmStart(const Eigen::VectorXd& x, const SolveResult& /*duals*/) override {
    // The primal point in the problem's layout; the multipliers are the
    // session's own (those of the last optimum).
    if (unsupported_.empty() && x.size() == program().numVariables() && x.allFinite()) {
      pathProblem(program()).unpack(x, a_, b_);
      for (int j = 0; j < reduced_.n; ++j) warm_x_[j] = b_[reduced_.point[static_cast<std::size_t>(j)]];
      has_warm_ = true;
    }
  }
  void clearWarmStart() override { has_warm_ = false; }

  const SolveResult& solve(const Eigen::VectorXd& x0) override {
    reset();
    if (!unsupported_.empty()) return fail(SolveStatus::kUnsupported, unsupported_);
    if (x0.size() != 0 && x0.size() != program().numVariables()) {
      return fail(SolveStatus::kInvalidProblem, "start point has the wrong size");
    }
    const PathParameterProblem& path = pathProblem(program());
    if (const std::string& reason = path.knownInfeasibility(); !reason.empty()) {
      return fail(SolveStatus::kInfeasible, reason);
    }
    const auto begin = std::chrono::steady_clock::now();
    if (!reader_.refill(path.data(), reduced_)) setUp();  // a new structure: set up again (allocates)
    const bool warm = options_.warm_start && has_warm_ && method_.hasDuals();
    if (reduced_.crossed) return crossedBounds(begin);
    const ReducedSolution* solution = &(warm ? method_.solveWarm(reduced_, warm_x_) : method_.solve(reduced_));
    cold_retry_ = false;
    warm_iterations_ = 0;
    if (warm && solution->status != ReducedStatus::kOptimal) {
      // A warm start far from the new optimum (a regenerated path, a jump
      // in b_init) starts with a small mu off the central path, where the
      // divergence test or the iteration limit can end a feasible problem:
      // the cold start decides.
      warm_iterations_ = solution->iterations;
      solution = &method_.solve(reduced_);
      cold_retry_ = true;
    }
    if (solution->status != ReducedStatus::kOptimal && options_.conic_fallback) return fallBack(*solution, begin);
    result_.solve_ms = millisecondsSince(begin);
    fillResult(*solution, warm);
    if (solution->status == ReducedStatus::kOptimal) {
      warm_x_ = method_.x();
      has_warm_ = true;
    }
    return result_;
  }

 private:
  void setUp() {
    const PathParameterProblem& path = pathProblem(program());
    reader_.build(path.data(), path.objectiveSpec(), path.pathConstraints(), reduced_);
    method_.prepare(reduced_);
    const int N = path.data().num_points;
    a_.resize(N - 1);
    b_.resize(N);
    warm_x_.setZero(reduced_.n);
    has_warm_ = false;
    result_.x.resize(program().numVariables());
  }
  void reset() {
    result_.status = SolveStatus::kSolverError;
    result_.objective_value = std::numeric_limits<double>::quiet_NaN();
    result_.iterations = -1;
    result_.setup_ms = result_.solve_ms = std::numeric_limits<double>::quiet_NaN();
  }
  const SolveResult& fail(SolveStatus status, const std::string& message) {
    result_.status = status;
    result_.message = message;
    result_.x.resize(0);
    return result_;
  }
  // The profile b from the iterate: the free points, the constants b_0, b_end.
  void profileFromIterate() {
    const PathParameterData& data = pathProblem(program()).data();
    b_[0] = data.b_init;
    if (data.b_end) b_[data.num_points - 1] = *data.b_end;
    for (int j = 0; j < reduced_.n; ++j) b_[reduced_.point[static_cast<std::size_t>(j)]] = method_.x()[j];
    for (int i = 0; i + 1 < data.num_points; ++i) a_[i] = (b_[i + 1] - b_[i]) / (2.0 * data.ds);
  }
  void fillResult(const ReducedSolution& solution, bool warm);
  const SolveResult& crossedBounds(std::chrono::steady_clock::time_point begin);
  const SolveResult& fallBack(const ReducedSolution& solution, std::chrono::steady_clock::time_point begin);

  ReducedOptions options_;
  ReducedInteriorPoint method_;
  std::string unsupported_;
  ReducedReader reader_;
  ReducedProgram reduced_;
  Eigen::VectorXd warm_x_, a_, b_;
  bool has_warm_ = false, cold_retry_ = false;
  int warm_iterations_ = 0;  ///< of a warm start retried cold (counted in the result's)
  SolveResult result_;
  // The conic backend for what the iteration cannot settle (made on first use).
  ConicSolver conic_;
  std::unique_ptr<SolverSession> conic_session_;
};

void ReducedSession::fillResult(const ReducedSolution& solution, bool warm) {
  // Keys made once: a map lookup with a long literal would allocate each solve.
  static const std::string kWarm = "reduced.warm_start", kGap = "reduced.complementarity",
                           kPres = "reduced.primal_residual", kDres = "reduced.dual_residual",
                           kFallback = "reduced.conic_fallback", kObjective = "reduced.objective",
                           kRetry = "reduced.cold_retry";
  static const std::string kMessages[] = {
      "converged", "iteration limit", "numerical failure (a pivot of the Newton matrix not positive)",
      "infeasible: crossed bounds",
      "diverging: mu grew 1e8-fold, as on an infeasible problem (no certificate; conic_fallback gives one)"};
  static constexpr SolveStatus kStatus[] = {SolveStatus::kOptimal, SolveStatus::kIterationLimit,
                                            SolveStatus::kSolverError, SolveStatus::kInfeasible,
                                            SolveStatus::kSolverError};
  const int code = static_cast<int>(solution.status);
  result_.status = kStatus[code];
  result_.solver_status = toString(solution.status);
  result_.solver_status_code = code;
  result_.message = kMessages[code];
  result_.iterations = warm_iterations_ + solution.iterations;
  result_.setup_ms = 0.0;
  if (solution.status == ReducedStatus::kOptimal || solution.status == ReducedStatus::kIterationLimit) {
    profileFromIterate();
    result_.x.resize(program().numVariables());
    pathProblem(program()).packInto(a_, b_, result_.x);
    result_.objective_value = program().objective(result_.x);
  } else {
    result_.x.resize(0);
  }
  result_.diagnostics[kWarm] = warm ? 1.0 : 0.0;
  result_.diagnostics[kGap] = solution.complementarity;
  result_.diagnostics[kPres] = solution.primal_residual;
  result_.diagnostics[kDres] = solution.dual_residual;
  result_.diagnostics[kFallback] = 0.0;
  result_.diagnostics[kRetry] = cold_retry_ ? 1.0 : 0.0;
  result_.diagnostics[kObjective] = solution.objective;
}

const SolveResult& ReducedSession::crossedBounds(std::chrono::steady_clock::time_point begin) {
  // Two rows of one b_j, c b_j <= r and -c' b_j <= -r' with r / c < r' / c'
  // (c, c' > 0): their combination (1/c, 1/c') gives 0 <= r/c - r'/c' < 0,
  // a Farkas certificate of the linear rows alone.
  fail(SolveStatus::kInfeasible,
       "infeasible: the rows of one b_i bound it from below above their bound from above (Farkas)");
  result_.solver_status = toString(ReducedStatus::kCrossedBounds);
  result_.solver_status_code = static_cast<int>(ReducedStatus::kCrossedBounds);
  result_.iterations = 0;
  result_.solve_ms = millisecondsSince(begin);
  has_warm_ = false;
  return result_;
}

const SolveResult& ReducedSession::fallBack(const ReducedSolution& solution,
                                            std::chrono::steady_clock::time_point begin) {
  // The conic backend settles it: its optimum, or its infeasibility with
  // the checked certificate, or its own failure (allocates: rare).
  if (!conic_session_) conic_session_ = conic_.prepare(program());
  conic_session_->clearWarmStart();
  const SolveResult& conic = conic_session_->solve();
  result_.status = conic.status;
  result_.x = conic.x;
  result_.objective_value = conic.objective_value;
  result_.iterations = warm_iterations_ + solution.iterations + conic.iterations;
  result_.solver_status = "conic_" + conic.solver_status;
  result_.solver_status_code = conic.solver_status_code;
  result_.message = std::string("reduced iteration ended ") + std::string(toString(solution.status)) +
                    "; conic backend: " + conic.message;
  result_.diagnostics = conic.diagnostics;
  result_.diagnostics["reduced.conic_fallback"] = 1.0;
  result_.setup_ms = 0.0;
  result_.solve_ms = millisecondsSince(begin);
  has_warm_ = false;
  return result_;
}

}  // namespace

SolveResult ReducedSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const auto begin = std::chrono::steady_clock::now();
  ReducedSession session(*this, problem);
  const double setup_ms = millisecondsSince(begin);
  SolveResult result = session.solve(x0);
  result.setup_ms = setup_ms;
  return result;
}

std::unique_ptr<SolverSession> ReducedSolver::prepare(const NonlinearProgram& program) {
  return std::make_unique<ReducedSession>(*this, program);
}

}  // namespace catchopt
