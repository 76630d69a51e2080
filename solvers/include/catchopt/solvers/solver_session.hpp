#pragma once
// SolverSession: one backend set up once for one problem structure, then
// solved many times as the problem's numbers change (OSQP's osqp_setup /
// osqp_update_* / osqp_solve split).
//
//   auto session = solver.prepare(program);   // structure: pattern, ordering, workspace
//   for (...) {
//     problem.update(new_data);               // the caller changes numbers in place
//     const SolveResult& result = session->solve();  // warm: from the previous optimum
//   }
//
// As OSQP's warm start, a solve that returns an optimum becomes the start
// of the next one (its primal point and multipliers); setWarmStart() puts
// another start in its place (a shrinking horizon shifts the previous
// profile onto the new grid), clearWarmStart() makes the next solve cold.
//
// prepare() reads the program's structure (sizes, sparsity patterns, which
// rows are equalities, which variables are fixed) and allocates everything a
// solve needs; solve() reads the program's current numbers (bounds, values)
// and, for a backend with a real session (ipm), allocates nothing once the
// first solve has sized the result. If an update changed the structure
// after all, solve() notices and sets itself up again (allocating) rather
// than answer wrongly. The program must outlive the session.
//
// Statuses and results are those of Solver::solve() on the same program
// and start point: a session is an optimisation, not another algorithm.

#include <Eigen/Core>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/solve_result.hpp"

namespace catchopt {

class SolverSession {
 public:
  explicit SolverSession(const NonlinearProgram& program) : program_(program) {}
  virtual ~SolverSession() = default;
  SolverSession(const SolverSession&) = delete;
  SolverSession& operator=(const SolverSession&) = delete;

  /// The program this session was prepared for.
  const NonlinearProgram& program() const { return program_; }

  /// Primal-dual start of the next solve: x (dim program().numVariables())
  /// and the multipliers of duals (dim numConstraints(), bound multipliers
  /// dim numVariables()), as Solver::setWarmStart() with duals.x replaced by
  /// x. Copied into storage of the session: after the first call with these
  /// sizes it allocates nothing. Backends without a dual warm start use x
  /// as the start point and ignore the multipliers.
  virtual void setWarmStart(const Eigen::VectorXd& x, const SolveResult& duals) = 0;
  /// The same with x = previous.x.
  void setWarmStart(const SolveResult& previous) { setWarmStart(previous.x, previous); }
  /// The next solve starts cold (from x0, or the program's starting point).
  virtual void clearWarmStart() = 0;

  /// Solves the program with its current numbers, from the warm start if
  /// there is one (the last optimum or setWarmStart()), else from x0 (dim
  /// numVariables(); empty: the program's own starting point). An optimum
  /// becomes the next solve's warm start. The result lives in the session
  /// until the next solve. Never throws for a solver failure.
  virtual const SolveResult& solve(const Eigen::VectorXd& x0 = Eigen::VectorXd()) = 0;

 private:
  const NonlinearProgram& program_;
};

}  // namespace catchopt
