#pragma once
// The exact feasibility verdict of a scenario's grid and b_init by
// reachability analysis (docs/reachability.md): what `catchopt feasibility
// --json` prints and catchopt.feasibility() returns. With viscous friction
// the verdict comes from re-linearized analyses
// (computeRelinearizedTimeOptimalProfile): "feasible" is proven, an
// infeasible verdict and the interval's ends are conservative.
#include <nlohmann/json.hpp>

#include "catchopt/experiments/scenario.hpp"

namespace catchopt::experiments {

/// {"feasible" (true, false or null: open), "b_init", "b_init_interval"
/// ([lower, upper or null] or null when empty), "first_empty_stage",
/// "limiting_joint", "limiting_joint_index", "t_min", "t_min_certified",
/// "t_catch", "N", "s_begin", "friction", "viscous_linearizations",
/// "message", "timing_ms": {"coefficients", "analysis"}}. The analysis
/// tolerances come from the scenario's reachability: section. Throws
/// InputError for bad settings.
nlohmann::json scenarioFeasibility(const Scenario& scenario);

}  // namespace catchopt::experiments
