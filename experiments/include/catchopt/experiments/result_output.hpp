#pragma once
// Output of a path-parameter solve: one JSON object, a short human summary,
// and the profiles as CSV. Shared by the commands that solve and by reproduce.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/problems/solve_result.hpp"

namespace catchopt::experiments {

/// Timings of the stages before the solve [ms].
struct StageTimes {
  double build_data_ms = 0.0;     ///< path coefficients (buildPathParameterData)
  double build_problem_ms = 0.0;  ///< makePathParameterProblem
};

/// {"status", "solver", "solver_status", "objective", "N", "b_init",
/// "duration_s", "energy", "objective_value", "iterations", "solve_ms",
/// "max_torque_violation", "min_b", ...verifier figures, timings, options}.
nlohmann::json resultJson(const PathParameterProblem& problem, const SolveResult& result,
                          const PathVerification& verification, const StageTimes& times);

/// A few lines for a person.
void printSummary(std::ostream& out, const PathParameterProblem& problem, const SolveResult& result,
                  const PathVerification& verification, const StageTimes& times);

/// Writes DIR/midpoints.csv (s, t, b, a, tau per joint at s_{i+1/2}),
/// DIR/grid.csv (s, t, b, a, tau per joint at s_i) and DIR/result.json.
/// Creates DIR. Throws InputError if it cannot write.
void writeProfiles(const std::string& dir, const PathParameterProblem& problem, const SolveResult& result,
                   const PathVerification& verification, const nlohmann::json& summary);

}  // namespace catchopt::experiments
