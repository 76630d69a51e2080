#pragma once
// Solver: the base class of every backend (one folder per backend under
// solvers/, each registered in solver_registry.hpp; `catchopt solvers` lists
// the ones built).
//
// A backend reads a NonlinearProgram and returns a SolveResult. It declares
// what it can solve (SolverCapabilities); solve() checks the problem against
// them and returns kUnsupported with a clear message rather than a wrong
// answer. Its options are an Options struct described by an OptionTable
// (option_table.hpp); deriving from SolverWithOptions<Options> gives
// setOption(), options() and optionInfo() from that table. Third-party
// headers stay in the backend's .cpp files.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/solve_result.hpp"
#include "catchopt/solvers/option_table.hpp"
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
  /// Non-empty: the backend only solves problems whose structure().family is
  /// one of these (the reachability backend: kPathParameter).
  std::vector<ProblemFamily> problem_families;
  /// Non-empty: of path-parameter problems, only those with one of these
  /// objectives (the reachability backend: kTime).
  std::vector<PathObjective> path_objectives;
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
  /// Key, type, default, range and doc of every option (help texts, `catchopt solvers`).
  virtual std::vector<OptionInfo> optionInfo() const { return {}; }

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

/// A backend whose options are an Options struct with a table: Options
/// derives from TableOptions<Options> (IsValid) and has
/// `static const OptionTable<Options>& table()`. The backend reads its
/// options as options_.
template <class O>
class SolverWithOptions : public Solver {
 public:
  using Options = O;

  /// Default options; a backend takes both constructors with
  /// `using SolverWithOptions::SolverWithOptions;`.
  SolverWithOptions() = default;
  /// Throws InputError if !options.IsValid().
  explicit SolverWithOptions(const Options& options) { setOptions(options); }

  /// The command-line name: the table's backend name.
  std::string name() const override { return Options::table().backend(); }

  const Options& getOptions() const { return options_; }
  /// Throws InputError if !options.IsValid().
  void setOptions(const Options& options) {
    if (std::string error; !options.IsValid(&error)) throw InputError(Options::table().backend() + " options: " + error);
    options_ = options;
  }

  /// Keys, types and ranges: Options::table() (optionInfo(), `catchopt solvers`).
  void setOption(const std::string& key, const std::string& value) override {
    Options::table().set(options_, key, value);
  }
  std::map<std::string, std::string> options() const override { return Options::table().text(options_); }
  std::vector<OptionInfo> optionInfo() const override { return Options::table().describe(); }

 protected:
  Options options_;
};

/// "" if the problem fits the capabilities, otherwise one line saying why not.
std::string unsupportedReason(const SolverCapabilities& capabilities, const NonlinearProgram& problem);

/// The backends registered (solver_registry.hpp), by name.
std::vector<std::string> availableSolvers();
/// A new backend with default options. Throws InputError for an unknown name,
/// listing the available ones.
std::unique_ptr<Solver> makeSolver(const std::string& name);

}  // namespace catchopt
