// ClosedLoopOptions::IsValid (closed_loop.hpp).
#include <cmath>

#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/control/closed_loop.hpp"

namespace catchopt {

bool ClosedLoopOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!(sample_time >= caps::kMinSampleTime && sample_time <= caps::kMaxSampleTime)) {
    return fail("sample_time must be in [1e-4, 1] s (the caps on the controller's sample time)");
  }
  if (num_points < 3) return fail("num_points must be >= 3");
  if (num_points > caps::kMaxGridPoints) {
    return fail("num_points must be <= " + std::to_string(caps::kMaxGridPoints) + " (the cap on grid points)");
  }
  if (!nonNegative(gamma)) return fail("gamma must be >= 0");
  if (first_b_init && !nonNegative(*first_b_init)) return fail("first_b_init must be >= 0");
  if (!(nonNegative(arrival_margin) && arrival_margin <= 10.0)) return fail("arrival_margin must be in [0, 10] s");
  if (!positive(termination_tolerance)) return fail("termination_tolerance must be > 0");
  if (!nonNegative(b_init_speed_slack)) return fail("b_init_speed_slack must be >= 0");
  std::string inner;
  if (!estimator.IsValid(&inner)) return fail("estimator: " + inner);
  if (!problem.IsValid(&inner)) return fail("problem: " + inner);
  if (!nonNegative(interpolation.slope_floor_b)) return fail("slope_floor_b must be >= 0");
  if (!(nonNegative(time_after_catch) && time_after_catch <= caps::kMaxTimeAfterCatch)) {
    return fail("time_after_catch must be in [0, 60] s (the cap on simulated time after the catch)");
  }
  if (actuation_delay_samples < 0 || actuation_delay_samples > caps::kMaxDelaySamples) {
    return fail("actuation_delay_samples must be in [0, " + std::to_string(caps::kMaxDelaySamples) + "]");
  }
  if (!positive(catch_radius)) return fail("catch_radius must be > 0");
  if (!positive(rest_speed)) return fail("rest_speed must be > 0");
  if (!nonNegative(tool_offset)) return fail("tool_offset must be >= 0");
  if (!positive(regeneration_tolerance)) return fail("regeneration_tolerance must be > 0");
  if (!(positive(retime_window) && retime_window <= 1.0)) return fail("retime_window must be in (0, 1] s");
  if (!nonNegative(regeneration_min_time)) return fail("regeneration_min_time must be >= 0");
  if (!(camera_period >= caps::kMinCameraPeriod && camera_period <= caps::kMaxCameraPeriod)) {
    return fail("camera_period must be in [1e-4, 10] s (the caps on the camera period)");
  }
  return true;
}

}  // namespace catchopt
