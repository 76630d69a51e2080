#pragma once
// The curvature bounds of the safe discretization (constraint/joint_torque.hpp)
// from the dense samples of the path-dynamics coefficients.
#include <Eigen/Core>

#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt::detail {

/// Safety factor on the sampled derivative bounds (see fillTorqueCurvatureBounds).
inline constexpr double kCurvatureSafetyFactor = 1.25;

/// Fills data.torque_curvature_a/_b/_g and data.torque_jump (nq x (N - 1))
/// from dense (data.dense_samples sub-intervals per interval, the columns of
/// data.m_dense) and the Coulomb friction coulomb (dim nq).
///
/// How the bounds are made: on each interval the derivatives are estimated
/// by central differences of step delta = ds / dense_samples at every sample
/// of the interval, its ends included (one-sided differences at s_begin and
/// s = 1): D1 for c', D2 for m'', c'', g'' (g without its Coulomb step
/// Fs sgn(q'), which is handled as torque_jump). Between two samples a
/// derivative can exceed both by about the change between them (a
/// Lipschitz step of its next derivative over delta), so each bound is
///   kCurvatureSafetyFactor * (max |D| + max |D_{k+1} - D_k|)
/// over the interval's samples. This is a sampled bound, not an interval-
/// arithmetic one; the tests check it against the torque on a grid 100
/// times denser.
void fillTorqueCurvatureBounds(const PathDynamicsCoefficients& dense, const Eigen::VectorXd& coulomb,
                               PathParameterData& data);

}  // namespace catchopt::detail
