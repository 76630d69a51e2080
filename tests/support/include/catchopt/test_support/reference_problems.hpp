#pragma once
// The reference path-parameter problems every backend is compared on: the
// IRB 120 (shipped URDF) along the joint-space straight line (a Hermite
// cubic with q'(0) = q'(1) = q_end - q_start) from q = 0 to
// (0.5, 0.6, -0.3, 0.3, -0.5, 0.2), at rest at both ends (b_init = b_end = 0),
// torque limits -/+ the URDF effort limits.

#include <Eigen/Core>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt::testing {

inline Eigen::VectorXd referenceEnd() {
  Eigen::VectorXd q(6);
  q << 0.5, 0.6, -0.3, 0.3, -0.5, 0.2;
  return q;
}

/// The reference path from q = 0 to referenceEnd(). curvature 0: tangents
/// q_end at both ends (the straight line); otherwise
/// q'(0) = (1 - curvature) q_end, q'(1) = (1 + curvature) q_end.
inline CubicPath referencePath(double curvature = 0.0) {
  const Eigen::VectorXd q_end = referenceEnd();
  return CubicPath(Eigen::VectorXd::Zero(6), q_end, (1.0 - curvature) * q_end, (1.0 + curvature) * q_end);
}

/// The report's torque-only problem: the settings' defaults without the
/// joint speed limits and without viscous friction.
inline PathParameterSettings torqueOnlySettings() {
  PathParameterSettings settings;
  settings.velocity_limits = false;
  settings.friction = Friction::kCoulomb;
  return settings;
}

/// settings.num_points and objective set here; the rest as given.
inline PathParameterData referenceData(PathObjective objective, int num_points,
                                       PathParameterSettings settings = torqueOnlySettings()) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  settings.num_points = num_points;
  settings.objective = objective;
  return buildPathParameterData(model, data, referencePath(), settings);
}

/// One joint q = L s with inertia I and |tau| <= tau_max, no gravity, no
/// Coriolis: m = I L, c = g = 0. Rest to rest, the time-optimal motion is
/// bang-bang, T* = 2 sqrt(L / a_max), a_max = tau_max / I; with a switch at a
/// grid point (N odd) the discretization is exact (dt_i is exact for
/// constant a), so the discrete optimum equals T*.
inline PathParameterData doubleIntegratorData(int num_points, double length, double inertia, double tau_max) {
  PathParameterData d;
  d.num_points = num_points;
  d.s_begin = 0.0;
  d.ds = 1.0 / (num_points - 1);
  for (Eigen::MatrixXd* m : {&d.c_mid, &d.g_mid, &d.ddq_mid}) m->setZero(1, num_points - 1);
  for (Eigen::MatrixXd* m : {&d.c_grid, &d.g_grid, &d.ddq_grid}) m->setZero(1, num_points);
  d.m_mid.setConstant(1, num_points - 1, inertia * length);
  d.m_grid.setConstant(1, num_points, inertia * length);
  d.dq_mid.setConstant(1, num_points - 1, length);
  d.dq_grid.setConstant(1, num_points, length);
  d.tau_min = Eigen::VectorXd::Constant(1, -tau_max);
  d.tau_max = Eigen::VectorXd::Constant(1, tau_max);
  d.b_init = 0.0;
  d.b_end = 0.0;
  return d;
}

}  // namespace catchopt::testing
