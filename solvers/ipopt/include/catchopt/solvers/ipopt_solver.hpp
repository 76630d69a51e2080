#pragma once
// IpoptSolver: the Ipopt backend (Waechter and Biegler, "On the
// implementation of an interior-point filter line-search algorithm for
// large-scale nonlinear programming", Math. Prog. 106, 2006), Ipopt 3.11.
//
// It hands the NonlinearProgram to Ipopt unchanged through a TNLP adapter:
// bounds, the sparse Jacobian and the exact sparse Hessian of the Lagrangian
// in the problem's own triplet order (lower triangle, as Ipopt wants).
//
// Statuses (Ipopt's ApplicationReturnStatus -> SolveStatus):
//   Solve_Succeeded, Solved_To_Acceptable_Level            -> optimal
//   Infeasible_Problem_Detected                            -> infeasible
//   Maximum_Iterations_Exceeded, Maximum_CpuTime_Exceeded  -> iteration_limit
//   Not_Enough_Degrees_Of_Freedom, Invalid_Problem_Definition -> invalid_problem
//   everything else (restoration failed, step too small, diverging, invalid
//   number, exceptions)                                    -> solver_error
// Ipopt's own status name and code are kept in SolveResult::solver_status(_code),
// its SolverReturn in message and diagnostics["ipopt.solver_return"].
//
// Ipopt never prints unless print_level > 0: the console journal is not even
// created, the banner is suppressed (sb = yes) and no ipopt.opt file is read.

#include <map>
#include <memory>
#include <string>

#include "catchopt/solvers/solver.hpp"

namespace catchopt {

/// Defaults chosen by measurement on the reference scenario (see
/// benchmarks/solvers/ipopt and docs/formulation.md); keys of setOption()
/// are Ipopt's own option names, given after each field.
struct IpoptOptions : TableOptions<IpoptOptions> {
  /// Ipopt "tol": relative convergence tolerance of the scaled NLP error, > 0.
  double tolerance = 1e-8;
  /// Ipopt "acceptable_tol": a point that meets it for acceptable_iter (15)
  /// iterations is returned as optimal (Solved_To_Acceptable_Level), > 0.
  double acceptable_tolerance = 1e-6;
  /// Ipopt "constr_viol_tol": largest absolute constraint violation of an
  /// optimum, > 0. Ipopt's default 1e-4 would leave b_{i+1} - b_i - 2 a_i ds
  /// off by up to 1e-4 and fail the verifier (1e-7); 1e-8 passes it.
  double constraint_violation_tolerance = 1e-8;
  /// Ipopt "max_iter", >= 0. These problems converge in 10-40 iterations.
  int max_iterations = 500;
  /// Ipopt "max_cpu_time" [s], > 0.
  double max_cpu_time_s = 60.0;
  /// Ipopt "linear_solver": "mumps" (the one Debian's Ipopt is built with),
  /// or an HSL name ("ma27", "ma57", ...) where those are installed.
  std::string linear_solver = "mumps";
  /// Ipopt "print_level", 0..12. 0 prints nothing at all.
  int print_level = 0;
  /// Ipopt "mu_strategy": "monotone" (Fiacco-McCormick) or "adaptive"
  /// (Nocedal, Waechter and Waltz 2008).
  std::string mu_strategy = "adaptive";
  /// Ipopt "hessian_approximation": "exact" (the problem's Hessian) or
  /// "limited-memory" (L-BFGS, the Hessian is not evaluated).
  std::string hessian_approximation = "exact";
  /// Ipopt "fixed_variable_treatment": "make_parameter" (fixed variables
  /// such as b_0 = b_init are removed), "make_constraint" or "relax_bounds".
  std::string fixed_variable_treatment = "make_parameter";
  /// Ipopt "nlp_scaling_method": "gradient-based" or "none".
  std::string nlp_scaling_method = "gradient-based";
  /// "warm_start": when a previous result was given with setWarmStart(),
  /// start from its primal point and multipliers (Ipopt
  /// warm_start_init_point = yes). Without one the start is cold.
  bool warm_start = true;
  /// Ipopt "warm_start_bound_push" and "warm_start_mult_bound_push": how far
  /// a warm start is pushed inside the bounds, > 0 (Ipopt's default 1e-3
  /// undoes most of the warm start).
  double warm_start_bound_push = 1e-6;
  /// Ipopt "mu_init" of a warm start, > 0 (a cold start uses Ipopt's 0.1).
  double warm_start_mu_init = 1e-6;

  /// Key, field, range and doc of every option (ipopt_options.cpp).
  static const OptionTable<IpoptOptions>& table();
};

class IpoptSolver : public SolverWithOptions<IpoptOptions> {
 public:
  IpoptSolver();
  /// Throws InputError if !options.IsValid().
  explicit IpoptSolver(const Options& options);
  ~IpoptSolver() override;
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  /// Solver::setWarmStart, used when Options::warm_start.
  void setWarmStart(const SolveResult& previous) override;
  void clearWarmStart() override;

  SolverCapabilities capabilities() const override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catchopt
