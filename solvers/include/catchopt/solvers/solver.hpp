#pragma once
// Solver: the base class of every backend (one folder per backend beside
// this header's module: solvers/ipopt, solvers/nlopt, solvers/ceres,
// solvers/reachability).
//
// A backend reads a NonlinearProgram and returns a SolveResult. It declares
// what it can solve (SolverCapabilities); solve() checks the problem against
// them and returns kUnsupported with a clear message rather than a wrong
// answer. Third-party headers stay in the backend's .cpp files.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/solve_result.hpp"
#include "catchopt/solvers/solver_session.hpp"

namespace catchopt {

/// What a backend can solve and which derivatives it uses.
struct SolverCapabilities {
  bool general_objective = true;        ///< any smooth f (false: least squares only)
  bool equality_constraints = true;     ///< rows with g_L == g_U
  bool inequality_constraints = true;   ///< rows with g_L < g_U
  bool nonlinear_constraints = true;    ///< rows whose g_k is not affine
  bool uses_hessian = false;            ///< reads hessianValues()
  bool uses_residuals = false;          ///< reads the residual form
  /// Non-empty: the backend only solves problems whose name() starts with one
  /// of these prefixes (e.g. the reachability backend: "path_parameter/time").
  std::vector<std::string> problem_prefixes;
};

class Solver {
 public:
  virtual ~Solver() = default;

  /// The backend's name as used on the command line ("ipopt", ...).
  virtual std::string name() const = 0;
  virtual SolverCapabilities capabilities() const = 0;

  /// Sets one option from text (YAML config, --solver-option key=value).
  /// Throws InputError naming the key for an unknown key or a bad value.
  virtual void setOption(const std::string& key, const std::string& value) = 0;
  /// Every option with its current value, as text (recorded in results).
  virtual std::map<std::string, std::string> options() const = 0;

  /// Primal-dual warm start for the next solve: previous.x is the start
  /// point (solve()'s x0 is then ignored) and its multipliers seed the
  /// duals, when the backend can use them and the sizes match the next
  /// problem. A shrinking-horizon loop re-solves nearly the same problem
  /// every sample, and an interior-point method started at mu ~ 0 from the
  /// previous primal-dual point needs a few iterations instead of a cold
  /// start's tens. Backends without a dual warm start ignore it (the
  /// default) and use x0 as usual.
  virtual void setWarmStart(const SolveResult& previous) { (void)previous; }
  /// Forgets a warm start given with setWarmStart().
  virtual void clearWarmStart() {}

  /// Solves problem from x0 (dim problem.numVariables(); empty: the
  /// problem's own starting point). Checks the problem against
  /// capabilities() first; never throws for a solver failure.
  SolveResult solve(const NonlinearProgram& problem, const Eigen::VectorXd& x0 = Eigen::VectorXd());

  /// A session for program's structure (solver_session.hpp): set up once,
  /// solved many times as the program's numbers change, warm-started. The
  /// program and this solver must outlive it; it uses the options as they
  /// are now. The default session calls solve() each time (setup included);
  /// a backend with a real session (ipm) overrides this.
  virtual std::unique_ptr<SolverSession> prepare(const NonlinearProgram& program);

 protected:
  /// Called with a supported problem and a start point of the right size.
  virtual SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) = 0;
};

/// "" if the problem fits the capabilities, otherwise one line saying why not.
std::string unsupportedReason(const SolverCapabilities& capabilities, const NonlinearProgram& problem);

/// The backends built into this binary, by name.
std::vector<std::string> availableSolvers();
/// A new backend with default options. Throws InputError for an unknown name,
/// listing the available ones.
std::unique_ptr<Solver> makeSolver(const std::string& name);

}  // namespace catchopt
