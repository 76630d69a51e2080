#pragma once
// SolveResult: what every backend returns, in one status set.
//
// A solver failure is a result, never an exception or an abort: the status
// says what happened, the backend's own status is kept beside it, and the
// verifier (path_verifier.hpp) may downgrade a claimed optimum that does not hold
// up when its constraints are recomputed from the returned variables.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <map>
#include <string>

#include "catchopt/core/enum_text.hpp"

namespace catchopt {

enum class SolveStatus {
  kOptimal,             ///< converged to the tolerance; verified unless noted
  kInfeasible,          ///< the backend (or an oracle) found no feasible point
  kIterationLimit,      ///< stopped by an iteration or time limit
  kSolverError,         ///< numerical trouble or an internal failure
  kInvalidProblem,      ///< the problem itself is malformed (NaN data, bad sizes)
  kUnsupported,         ///< the backend cannot express this problem (capabilities)
  kVerificationFailed,  ///< the backend claimed success but the verifier disagrees
};

/// The names of SolveStatus in results and output (enum_text.hpp: toString,
/// parseEnum).
constexpr std::array<EnumName<SolveStatus>, 7> enumNames(SolveStatus) {
  return {{
      {SolveStatus::kOptimal, "optimal"},
      {SolveStatus::kInfeasible, "infeasible"},
      {SolveStatus::kIterationLimit, "iteration_limit"},
      {SolveStatus::kSolverError, "solver_error"},
      {SolveStatus::kInvalidProblem, "invalid_problem"},
      {SolveStatus::kUnsupported, "unsupported"},
      {SolveStatus::kVerificationFailed, "verification_failed"},
  }};
}

struct SolveResult {
  SolveStatus status = SolveStatus::kSolverError;
  std::string message;  ///< one line: why this status

  std::string solver;                 ///< backend name, e.g. "ipopt"
  std::string solver_status;          ///< the backend's own status name
  int solver_status_code = 0;         ///< the backend's own status code
  std::map<std::string, std::string> options;  ///< every backend option in force, as text

  Eigen::VectorXd x;            ///< primal solution, dim problem.numVariables() (empty if none)
  Eigen::VectorXd multipliers;  ///< constraint multipliers where the backend gives them (may be empty)
  /// Multipliers of the lower and upper variable bounds (>= 0, dim
  /// numVariables()) where the backend gives them (may be empty); with
  /// multipliers they make a warm start possible.
  Eigen::VectorXd lower_bound_multipliers, upper_bound_multipliers;
  double objective_value = std::numeric_limits<double>::quiet_NaN();  ///< f(x) recomputed by the problem

  int iterations = -1;
  double setup_ms = std::numeric_limits<double>::quiet_NaN();  ///< building backend structures
  double solve_ms = std::numeric_limits<double>::quiet_NaN();  ///< inside the backend's solve call

  /// Named figures of an independent check of the solution (e.g. the path
  /// verifier's "verify.max_torque_violation"); empty if none was run.
  std::map<std::string, double> diagnostics;

  bool hasSolution() const { return x.size() > 0; }
  bool isOptimal() const { return status == SolveStatus::kOptimal; }
};

}  // namespace catchopt
