#pragma once
// The arrays a sweep cell stores with `store: profiles` / `trajectory`
// (sweep_spec.hpp), and their passage from a worker process to the parent.
//
// Grid arrays (N points, s_i = s_begin + i ds):
//   s   1 x N        the grid
//   b   1 x N        b_i = s'^2 at s_i [1/s^2]
//   a   1 x (N - 1)  a_i = s'' on interval i [1/s^2]
//   tau nq x N       torque at s_i with the acceleration of the interval that
//                    starts there (PathVerification::tau_grid) [Nm]
// and with `store: trajectory` the motion resampled in time (TimeTrajectory):
//   trajectory.t, .s, .sdot, .sddot (1 x K) and .q, .qd, .qdd, .tau (nq x K).
// A cell without a solution stores none; one that is not a verified optimum
// stores no trajectory.
#include <nlohmann/json.hpp>
#include <vector>

#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario_run.hpp"

namespace catchopt::experiments {

/// The arrays of a solved scenario; trajectory arrays only when it has one.
std::vector<ProfileArray> cellProfiles(const ScenarioSolve& solve);

/// {"name": {"rows", "cols", "values"}}: the field "profiles" of a worker's
/// answer (the parent moves it into the profiles table). Doubles go through
/// nlohmann's shortest round-trip text, so they arrive bit for bit;
/// non-finite values (none in a solution) arrive as NaN.
nlohmann::json profilesToJson(const std::vector<ProfileArray>& arrays);
/// Throws InputError for a malformed object.
std::vector<ProfileArray> profilesFromJson(const nlohmann::json& object);

}  // namespace catchopt::experiments
