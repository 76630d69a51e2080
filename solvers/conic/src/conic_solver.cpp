// ConicSolver: the `conic` backend on PathParameterProblem, and its session.
#include "catchopt/solvers/conic_solver.hpp"

#include <chrono>
#include <limits>

#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/solvers/solver_session.hpp"

namespace catchopt {

SolverCapabilities ConicSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.problem_families = {ProblemFamily::kPathParameter};
  return capabilities;
}

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

// The conic solution as a SolveResult in the problem's layout. a, b: scratch.
void fillResult(const PathConicView& view, const ConicSolution& solution, const PathParameterProblem& problem,
                Eigen::VectorXd& a, Eigen::VectorXd& b, SolveResult& result) {
  // Keys made once: a map lookup with a long literal would allocate each solve.
  static const std::string kWarm = "conic.warm_start", kGap = "conic.gap", kPres = "conic.primal_residual",
                           kDres = "conic.dual_residual", kCertificate = "conic.certificate_residual";
  static const std::string kMessages[] = {
      "converged", "infeasible: certificate z in K with G^T z = 0, h^T z = -1 (conic.certificate_residual)",
      "dual infeasible (unbounded objective), impossible for a well-posed path problem", "iteration limit",
      "numerical failure (factorization or step length)",
      "converged to conic.reduced_tol: the step to the boundary vanished in double precision"};
  static constexpr SolveStatus kStatus[] = {SolveStatus::kOptimal,        SolveStatus::kInfeasible,
                                            SolveStatus::kSolverError,    SolveStatus::kIterationLimit,
                                            SolveStatus::kSolverError,    SolveStatus::kOptimal};
  const int code = static_cast<int>(solution.status);
  result.status = kStatus[code];
  result.solver_status = toString(solution.status);
  result.solver_status_code = code;
  result.message = kMessages[code];
  result.iterations = solution.iterations;
  const bool has_point = solution.status == ConicStatus::kOptimal || solution.status == ConicStatus::kIterationLimit ||
                         solution.status == ConicStatus::kOptimalReducedAccuracy;
  if (has_point) {
    view.unpack(solution.x, a, b);
    result.x.resize(problem.numVariables());
    problem.packInto(a, b, result.x);
  } else {
    result.x.resize(0);
  }
  result.diagnostics[kWarm] = solution.warm_started ? 1.0 : 0.0;
  result.diagnostics[kGap] = solution.gap;
  result.diagnostics[kPres] = solution.primal_residual;
  result.diagnostics[kDres] = solution.dual_residual;
  result.diagnostics[kCertificate] = solution.certificate_residual;
}

const PathParameterProblem& pathProblem(const NonlinearProgram& program) {
  return *program.structure().path_parameter;  // capabilities() admit only path-parameter problems
}

}  // namespace

SolveResult ConicSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& /*x0*/) {
  const PathParameterProblem& path = pathProblem(problem);
  const auto begin = std::chrono::steady_clock::now();
  // Solved once: no spare row slots (every pass of the solve would walk
  // them) and no iterates kept for a warm start that will not come.
  PathConicView view(path, 0);
  ConicOptions one_off = options_;
  one_off.warm_start = false;
  ConicInteriorPoint method(one_off);
  method.prepare(view.program());
  SolveResult result;
  result.setup_ms = millisecondsSince(begin);
  const auto solve_begin = std::chrono::steady_clock::now();
  const ConicSolution& solution = method.solve(view.program());
  result.solve_ms = millisecondsSince(solve_begin);
  Eigen::VectorXd a, b;
  fillResult(view, solution, path, a, b, result);
  result.options = options();
  return result;
}

namespace {

// Prepared once: the conic view and the interior-point workspace; a solve
// re-reads the problem's data into the view (no allocation) and starts
// from the previous optimum's (x, z) when there is one.
class ConicSession final : public SolverSession {
 public:
  ConicSession(const ConicSolver& solver, const NonlinearProgram& program)
      : SolverSession(program), options_(solver.getOptions()), method_(options_),
        unsupported_(unsupportedReason(solver.capabilities(), program)) {
    result_.solver = solver.name();
    result_.options = solver.options();
    result_.message.reserve(256);
    result_.solver_status.reserve(32);
    if (!unsupported_.empty()) return;
    setUp();
  }

  using SolverSession::setWarmStart;
  void setWarmStart(const Eigen::VectorXd& x, const SolveResult& /*duals*/) override {
    // The primal point in the problem's layout; the duals are the
    // session's own (the cones' z of the last optimum).
    if (unsupported_.empty() && x.size() == program().numVariables() && x.allFinite()) {
      pathProblem(program()).unpack(x, a_, warm_b_);
      warm_from_b_ = true;
    }
  }
  void clearWarmStart() override {
    has_warm_ = false;
    warm_from_b_ = false;
  }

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
    if (!view_->update(path)) setUp();  // a new structure: set up again (allocates)
    const bool warm = options_.warm_start && has_warm_;
    if (warm && warm_from_b_) view_->pack(warm_b_, warm_x_);
    const ConicSolution& solution = !warm                   ? method_.solve(view_->program())
                                    : method_.hasWarmPoint() ? method_.solveWarm(view_->program(), warm_from_b_ ? &warm_x_ : nullptr)
                                                             : method_.solve(view_->program(), warm_x_, last_z_);
    result_.solve_ms = millisecondsSince(begin);
    result_.setup_ms = 0.0;
    fillResult(*view_, solution, path, a_, b_, result_);
    if (result_.hasSolution()) result_.objective_value = program().objective(result_.x);
    if (solution.status == ConicStatus::kOptimal) {
      warm_x_ = solution.x;
      last_z_ = solution.z;
      has_warm_ = true;
    }
    warm_from_b_ = false;
    return result_;
  }

 private:
  void setUp() {
    view_ = std::make_unique<PathConicView>(pathProblem(program()), options_.spare_row_slots);
    method_.prepare(view_->program());
    warm_x_.setZero(view_->program().numVariables());
    last_z_.setZero(view_->program().numRows());
    has_warm_ = false;
    const int N = view_->data().num_points;
    a_.resize(N - 1);
    b_.resize(N);
    warm_b_.resize(N);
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

  ConicOptions options_;
  ConicInteriorPoint method_;
  std::string unsupported_;
  std::unique_ptr<PathConicView> view_;
  Eigen::VectorXd warm_x_, last_z_, a_, b_, warm_b_;
  bool has_warm_ = false, warm_from_b_ = false;
  SolveResult result_;
};

}  // namespace

std::unique_ptr<SolverSession> ConicSolver::prepare(const NonlinearProgram& program) {
  return std::make_unique<ConicSession>(*this, program);
}

}  // namespace catchopt
