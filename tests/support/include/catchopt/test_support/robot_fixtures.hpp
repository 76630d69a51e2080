#pragma once
// Shared helpers for the core tests: the shipped robot, random states in the
// joint limits, and a small URDF chain to break in controlled ways.

#include <Eigen/Core>
#include <array>
#include <random>
#include <string>

#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt::test {

inline const Model& irb120() {
  static const Model model = loadUrdf(defaultRobotPath());
  return model;
}

/// Uniform in the joint limits.
inline Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    std::uniform_real_distribution<double> u(model.position_lower[i], model.position_upper[i]);
    q[i] = u(rng);
  }
  return q;
}

using SixJoints = std::array<double, 6>;

/// The cubic Hermite path of a six-joint arm from q0 to q1 with end tangents
/// q'(0) = d0 and q'(1) = d1, written out joint by joint.
inline CubicPath sixJointCubic(const SixJoints& q0, const SixJoints& q1, const SixJoints& d0, const SixJoints& d1) {
  const auto vector = [](const SixJoints& values) {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values.data(), 6));
  };
  return CubicPath(vector(q0), vector(q1), vector(d0), vector(d1));
}

/// Uniform in [-scale, scale]^n.
inline Eigen::VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// A random state: q within the joint limits, then qd and qdd uniform in
/// [-qd_scale, qd_scale] and [-qdd_scale, qdd_scale] (drawn in that order).
struct RandomState {
  Eigen::VectorXd q, qd, qdd;
};
inline RandomState randomState(const Model& model, std::mt19937& rng, double qd_scale, double qdd_scale) {
  RandomState state;
  state.q = randomConfiguration(model, rng);
  state.qd = randomVector(model.nq, qd_scale, rng);
  state.qdd = randomVector(model.nq, qdd_scale, rng);
  return state;
}

/// Replaces the first occurrence of `from` (which must exist) by `to`.
inline std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "<<replaceOnce: '" + from + "' not found>>";
  return text.replace(at, from.size(), to);
}

/// A valid three-joint chain base -> l1 -> l2 -> l3, joints j1..j3.
inline std::string smallChainUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="chain">
  <link name="base"/>
  <link name="l1">
    <inertial><origin xyz="0 0.01 0.1" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="l2">
    <inertial><origin xyz="0.1 0 0.02" rpy="0.1 0.2 0.3"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.015" iyz="0" izz="0.012"/></inertial>
  </link>
  <link name="l3">
    <inertial><origin xyz="0.05 0 0" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="4" effort="50"/>
    <dynamics friction="1.0" damping="0.5"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="4" effort="50"/>
    <dynamics friction="1.0" damping="0.5"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.25 0 0" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" velocity="4" effort="20"/>
  </joint>
</robot>
)";
}

}  // namespace catchopt::test
