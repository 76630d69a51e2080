#pragma once
// Private to control: the drag-aware ball fit (Ceres), used by ball_estimator.cpp.

#include <vector>

#include "catchopt/control/ball_estimator.hpp"

namespace catchopt::detail {

/// Nonlinear least squares over (p_ref, v_ref) at start.t through the RK4
/// flight with drag; start is the initial guess (the drag-free estimate).
BallEstimate fitWithDrag(const std::vector<BallObservation>& observations, const BallState& start,
                         const BallEstimatorOptions& options);

}  // namespace catchopt::detail
