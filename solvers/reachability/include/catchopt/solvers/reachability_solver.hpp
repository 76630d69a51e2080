#pragma once
// ReachabilitySolver: the time-optimal path-parameter problem solved exactly
// by reachability analysis (reachability_analysis.hpp) instead of an NLP.
//
// Only "path_parameter/time*" problems with PathObjective::kTime are
// accepted (capabilities().problem_prefixes; the energy objectives are
// refused with kUnsupported). The problem must be a PathParameterProblem:
// its data() is analysed and the answer is returned as problem.pack(a, b),
// so the result has the same fields as any other backend's.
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

class ReachabilitySolver : public Solver {
 public:
  struct Options {
    /// Tolerances of the set computation.
    ReachabilityOptions analysis;
    /// Report kOptimal only when the greedy profile's optimality certificate
    /// holds; otherwise kSolverError with the (feasible) profile in x.
    bool require_certificate = true;

    bool IsValid(std::string* error) const;
  };

  ReachabilitySolver() = default;
  /// Throws InputError if options are invalid.
  explicit ReachabilitySolver(const Options& options);

  std::string name() const override { return "reachability"; }
  SolverCapabilities capabilities() const override;
  /// Keys: interval_tolerance, zero_coefficient_tolerance (numbers),
  /// require_certificate (true/false).
  void setOption(const std::string& key, const std::string& value) override;
  std::map<std::string, std::string> options() const override;

  const Options& settings() const { return options_; }

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override;

 private:
  Options options_;
};

}  // namespace catchopt
