// The ipm backend's session: the workspace (slack layout, KKT pattern,
// AMD ordering and symbolic factorization, every vector of the iteration)
// prepared once; each solve re-reads the program's bounds and runs the
// iteration on it, allocating nothing once the result has its sizes.
#include <chrono>

#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "ipm_internal.hpp"

namespace catchopt {

namespace {

class IpmSession final : public SolverSession {
 public:
  IpmSession(const InteriorPointSolver& solver, const NonlinearProgram& program)
      : SolverSession(program), options_(solver.getOptions()), unsupported_(unsupportedReason(solver.capabilities(), program)) {
    result_.solver = solver.name();
    result_.options = solver.options();
    if (unsupported_.empty()) workspace_.prepare(program, options_.max_iterations);
    const int n = program.numVariables(), m = program.numConstraints();
    start_.resize(n);
    // Sized now, so that neither the first warm start nor the first result
    // allocates on a later solve.
    for (Eigen::VectorXd* v : {&warm_.x, &warm_.lower_bound_multipliers, &warm_.upper_bound_multipliers}) v->resize(n);
    warm_.multipliers.resize(m);
    result_.message.reserve(512);
  }

  using SolverSession::setWarmStart;
  void setWarmStart(const Eigen::VectorXd& x, const SolveResult& duals) override {
    warm_.x = x;
    warm_.multipliers = duals.multipliers;
    warm_.lower_bound_multipliers = duals.lower_bound_multipliers;
    warm_.upper_bound_multipliers = duals.upper_bound_multipliers;
    has_warm_ = true;
  }
  void clearWarmStart() override { has_warm_ = false; }

  const SolveResult& solve(const Eigen::VectorXd& x0) override {
    resetResult();
    if (!detail::ipm::checkStartAndBounds(program(), x0, workspace_, unsupported_, result_)) return result_;
    if (x0.size() == 0) {
      program().startingPoint(start_);
    } else {
      start_ = x0;
    }
    try {
      detail::ipm::solveOnWorkspace(workspace_, options_, has_warm_ ? &warm_ : nullptr, start_, result_);
    } catch (const std::exception& error) {
      // A program that throws is a failed solve, not a crash of the caller.
      resetResult();
      result_.x.resize(0);
      result_.status = SolveStatus::kSolverError;
      result_.message = std::string("backend threw: ") + error.what();
    }
    const int n = program().numVariables();
    if (result_.hasSolution() && result_.x.size() == n && result_.x.allFinite()) {
      result_.objective_value = program().objective(result_.x);
    }
    if (result_.isOptimal()) setWarmStart(result_);  // copies into storage of the same sizes
    return result_;
  }

 private:
  void resetResult() {
    result_.status = SolveStatus::kSolverError;
    result_.objective_value = std::numeric_limits<double>::quiet_NaN();
    result_.iterations = -1;
    result_.setup_ms = result_.solve_ms = std::numeric_limits<double>::quiet_NaN();
  }

  InteriorPointSolver::Options options_;
  std::string unsupported_;
  detail::ipm::IpmWorkspace workspace_;
  bool has_warm_ = false;
  SolveResult warm_;
  Eigen::VectorXd start_;
  SolveResult result_;
};

}  // namespace

std::unique_ptr<SolverSession> InteriorPointSolver::prepare(const NonlinearProgram& program) {
  return std::make_unique<IpmSession>(*this, program);
}

}  // namespace catchopt
