#pragma once
// One verified solve of a scenario, as a JSON result: what a sweep cell
// runs. The robot model is loaded once per process and URDF path.
#include <nlohmann/json.hpp>

#include "catchopt/experiments/scenario.hpp"

namespace catchopt::cli {

struct ScenarioRunOptions {
  /// Also run the reachability oracle on the same PathParameterData and
  /// record its exact verdict ("oracle_feasible", "oracle_b_init_interval").
  bool with_oracle = true;
};

/// resultJson() of the solve (see result_output.hpp), plus "torque_limits",
/// "oracle_*" and "oracle_ms". Throws InputError for a bad scenario.
nlohmann::json solveScenario(const experiments::Scenario& scenario, const ScenarioRunOptions& options = {});

}  // namespace catchopt::cli
