#pragma once
// One verified solve of a scenario: what `catchopt solve` prints and what a
// sweep cell stores. The robot model is loaded once per process and URDF.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/problems/solve_result.hpp"
#include "catchopt/problems/time_trajectory.hpp"
#include "catchopt/experiments/result_output.hpp"

namespace catchopt::experiments {

struct ScenarioRunOptions {
  /// Also run the reachability oracle on the same PathParameterData and
  /// record its exact verdict ("oracle_feasible", "oracle_b_init_interval").
  bool with_oracle = true;
  /// Backend options "key=value" applied after the scenario's own section.
  std::vector<std::string> solver_options;
  /// Set: resample a verified optimum in time (sampleTrajectory) into
  /// ScenarioSolve::trajectory.
  std::optional<TrajectorySamplingOptions> trajectory;
};

struct ScenarioSolve {
  std::unique_ptr<PathParameterProblem> problem;
  SolveResult result;
  PathVerification verification;
  StageTimes times;
  /// resultJson() plus "torque_limits", "t_catch_active", "q_catch", the
  /// ball's figures for a ball scenario, and the oracle's "oracle_*".
  nlohmann::json summary;
  /// The motion in time when ScenarioRunOptions::trajectory asked for it and
  /// the result is optimal (verified); otherwise empty, and
  /// trajectory_message says why.
  std::optional<TimeTrajectory> trajectory;
  std::string trajectory_message;
};

/// Throws InputError for a bad scenario or solver option (or sampling
/// options, or a trajectory above their sample cap); a failed solve is a
/// result with its status.
ScenarioSolve solveScenario(const Scenario& scenario, const ScenarioRunOptions& options = {});

}  // namespace catchopt::experiments
