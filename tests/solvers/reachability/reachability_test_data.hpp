#pragma once
// Hand-made PathParameterData for the reachability tests: constant
// coefficients whose answers are known in closed form.

#include <Eigen/Core>

#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/test_support/synthetic_data.hpp"

namespace catchopt::testing {

/// N points on s in [s_begin, 1], nq joints, every coefficient 0, torque
/// limits -/+ 1, b_init = 0, b_end = 0 (synthetic_data.hpp's emptyData, with
/// the arguments in the order these tests read best: points first).
inline PathParameterData emptyData(int num_points, int nq, double s_begin = 0.0) {
  PathParameterData data = emptyDataOfJoints(nq, num_points, s_begin);
  data.b_init = 0.0;
  data.b_end = 0.0;
  return data;
}

/// The case where the greedy profile is feasible but not optimal: interval 1
/// has a joint with m = 0, c = 1, so b_1 + b_2 <= 2, a row whose coefficients
/// have the same sign. Greedy takes b_1 = 2, forcing b_2 = 0; b_1 = b_2 = 1
/// is faster (3 points, 2 joints).
inline PathParameterData greedyIsNotOptimalData() {
  PathParameterData data = emptyData(3, 2);
  data.m_mid.row(0).setConstant(1.0);
  data.tau_min[0] = -100.0;
  data.tau_max[0] = 100.0;
  data.c_mid(1, 1) = 1.0;
  data.b_init = 2.0;
  data.b_end.reset();
  return data;
}

/// A double integrator along the straight path q(s) = length * s of a unit
/// inertia joint: m = M q' = length, c = g = 0, |tau| <= a_max. So
/// |s''| <= a_max / length, the rest-to-rest optimum is bang-bang and
/// T = 2 sqrt(length / a_max) in continuous time.
inline PathParameterData doubleIntegrator(int num_points, double length, double a_max) {
  PathParameterData data = emptyData(num_points, 1);
  data.m_mid.setConstant(length);
  data.m_grid.setConstant(length);
  data.dq_mid.setConstant(length);
  data.dq_grid.setConstant(length);
  data.tau_min[0] = -a_max;
  data.tau_max[0] = a_max;
  return data;
}

}  // namespace catchopt::testing
