#pragma once
// Hand-made PathParameterData for the reachability tests: constant
// coefficients whose answers are known in closed form.

#include <Eigen/Core>

#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt::testing {

/// N points on s in [s_begin, 1], nq joints, every coefficient 0, torque
/// limits -/+ 1, b_init = 0, b_end = 0.
inline PathParameterData emptyData(int num_points, int nq, double s_begin = 0.0) {
  PathParameterData data;
  data.num_points = num_points;
  data.s_begin = s_begin;
  data.ds = (1.0 - s_begin) / (num_points - 1);
  const int intervals = num_points - 1;
  data.m_mid = Eigen::MatrixXd::Zero(nq, intervals);
  data.c_mid = Eigen::MatrixXd::Zero(nq, intervals);
  data.g_mid = Eigen::MatrixXd::Zero(nq, intervals);
  data.dq_mid = Eigen::MatrixXd::Zero(nq, intervals);
  data.ddq_mid = Eigen::MatrixXd::Zero(nq, intervals);
  data.m_grid = Eigen::MatrixXd::Zero(nq, num_points);
  data.c_grid = Eigen::MatrixXd::Zero(nq, num_points);
  data.g_grid = Eigen::MatrixXd::Zero(nq, num_points);
  data.dq_grid = Eigen::MatrixXd::Zero(nq, num_points);
  data.ddq_grid = Eigen::MatrixXd::Zero(nq, num_points);
  data.tau_min = -Eigen::VectorXd::Ones(nq);
  data.tau_max = Eigen::VectorXd::Ones(nq);
  data.b_init = 0.0;
  data.b_end = 0.0;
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
