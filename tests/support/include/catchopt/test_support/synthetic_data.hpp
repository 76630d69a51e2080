#pragma once
// Hand-made PathParameterData for tests that need no robot: random smooth
// coefficients, and the one-joint straight-line case with a known optimum.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt::testing {

/// Empty data of the right sizes on the grid of N points from s_begin.
inline PathParameterData emptyDataOfJoints(int nq, int N, double s_begin = 0.0) {
  PathParameterData d;
  d.num_points = N;
  d.s_begin = s_begin;
  d.ds = (1.0 - s_begin) / (N - 1);
  for (Eigen::MatrixXd* m : {&d.m_mid, &d.c_mid, &d.g_mid, &d.dq_mid, &d.ddq_mid}) m->setZero(nq, N - 1);
  for (Eigen::MatrixXd* m : {&d.m_grid, &d.c_grid, &d.g_grid, &d.dq_grid, &d.ddq_grid}) m->setZero(nq, N);
  d.tau_min = -Eigen::VectorXd::Ones(nq);
  d.tau_max = Eigen::VectorXd::Ones(nq);
  return d;
}

/// Joint speed limits on hand-made data, whose q' is taken linear in s
/// between the grid points: Q_ij = max(q'_j(s_i)^2, q'_j(s_{i+1})^2) is then
/// the exact maximum of q'_j^2 on the interval, and dq_dense the linear
/// interpolation (10 samples per interval).
inline void setVelocityLimits(PathParameterData& d, const Eigen::VectorXd& limit) {
  constexpr int M = 10;
  const int nq = d.numJoints(), K = d.numIntervals();
  d.velocity_limit = limit;
  d.dq_squared_max.resize(nq, K);
  d.speed_samples_per_interval = M;
  d.dq_dense.resize(nq, M * K + 1);
  for (int i = 0; i < K; ++i) {
    d.dq_squared_max.col(i) = d.dq_grid.col(i).cwiseAbs2().cwiseMax(d.dq_grid.col(i + 1).cwiseAbs2());
    for (int k = 0; k <= M; ++k) {
      const double f = static_cast<double>(k) / M;
      d.dq_dense.col(i * M + k) = (1.0 - f) * d.dq_grid.col(i) + f * d.dq_grid.col(i + 1);
    }
  }
}

/// Smooth pseudo-random coefficients (seeded) of a plausible magnitude:
/// m ~ 1-3, c ~ +-1, g ~ +-2, limits 6-10 Nm.
inline PathParameterData randomData(int nq, int N, unsigned seed) {
  PathParameterData d = emptyDataOfJoints(nq, N);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd amp(nq, 8);
  for (int j = 0; j < nq; ++j)
    for (int k = 0; k < 8; ++k) amp(j, k) = u(rng);
  auto fill = [&](int j, double s, double& m, double& c, double& g, double& dq, double& ddq) {
    m = 2.0 + amp(j, 0) + 0.5 * amp(j, 1) * std::sin(3.0 * s);
    c = amp(j, 2) * std::cos(2.0 * s) + 0.3 * amp(j, 3);
    g = 2.0 * amp(j, 4) * std::cos(s + amp(j, 5));
    dq = 0.5 + 0.2 * amp(j, 6) + 0.1 * s;
    ddq = 0.1 + 0.2 * amp(j, 7);
  };
  for (int i = 0; i < N - 1; ++i)
    for (int j = 0; j < nq; ++j)
      fill(j, d.gridPoint(i) + 0.5 * d.ds, d.m_mid(j, i), d.c_mid(j, i), d.g_mid(j, i), d.dq_mid(j, i), d.ddq_mid(j, i));
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < nq; ++j)
      fill(j, d.gridPoint(i), d.m_grid(j, i), d.c_grid(j, i), d.g_grid(j, i), d.dq_grid(j, i), d.ddq_grid(j, i));
  for (int j = 0; j < nq; ++j) {
    d.tau_max[j] = 8.0 + 2.0 * u(rng);
    d.tau_min[j] = -d.tau_max[j] - u(rng);
  }
  return d;
}

/// One joint q = L s with constant inertia I, no gravity, no Coriolis, and
/// |tau| <= tau_max: m = I L, c = 0, g = 0. The continuous time-optimal
/// motion rest-to-rest is bang-bang with T* = 2 sqrt(L / a_max),
/// a_max = tau_max / I.
inline PathParameterData lineData(int N, double L, double inertia, double tau_max) {
  PathParameterData d = emptyDataOfJoints(1, N);
  d.m_mid.setConstant(inertia * L);
  d.m_grid.setConstant(inertia * L);
  d.dq_mid.setConstant(L);
  d.dq_grid.setConstant(L);
  d.tau_max[0] = tau_max;
  d.tau_min[0] = -tau_max;
  d.b_init = 0.0;
  d.b_end = 0.0;
  return d;
}

}  // namespace catchopt::testing
