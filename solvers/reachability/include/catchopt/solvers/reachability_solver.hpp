#pragma once
// ReachabilitySolver: the time-optimal path-parameter problem solved exactly
// by reachability analysis (reachability_analysis.hpp) instead of an NLP.
//
// Only path-parameter problems with the time objective are accepted
// (capabilities(): problem_families = {kPathParameter}, path_objectives =
// {kTime}; energy and time-energy problems are refused with kUnsupported by
// Solver::solve()). The problem's structure().path_parameter gives its data(),
// which is analysed, and the answer is returned as pack(a, b), so the result
// has the same fields as any other backend's.
//
// Statuses:
//  * kOptimal: the greedy profile, certified time-optimal for the discrete
//    problem; with T_catch, T_min <= T_catch (the time-optimal answer does
//    not change).
//  * kInfeasible: b_init outside the controllable set K_0 (the message names
//    the first stage that empties and the limiting joint), or T_min > T_catch
//    (certified), or no motion of finite duration.
//  * kSolverError: the profile is feasible but its optimality is not
//    certified (x is still returned) while Options::require_certificate, or
//    the problem is unbounded.

#include <map>
#include <string>

#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {

struct ReachabilitySolverOptions : TableOptions<ReachabilitySolverOptions> {
  /// Tolerances of the set computation (keys interval_tolerance,
  /// zero_coefficient_tolerance).
  ReachabilityOptions analysis;
  /// Report kOptimal only when the greedy profile's optimality certificate
  /// holds; otherwise kSolverError with the (feasible) profile in x.
  bool require_certificate = true;

  /// Key, field, range and doc of every option (reachability_solver.cpp).
  static const OptionTable<ReachabilitySolverOptions>& table();
};

class ReachabilitySolver : public SolverWithOptions<ReachabilitySolverOptions> {
 public:
  using SolverWithOptions::SolverWithOptions;

  SolverCapabilities capabilities() const override;

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;
};

}  // namespace catchopt
