// Forward kinematics against the IRB 120's DH table, Jacobians against finite
// differences, and the fixed-joint merge against the unmerged chain.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

// Standard DH (ARTE robots/ABB/IRB120/parameters.m, as in irb120.md):
// A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
Eigen::Isometry3d dhFrame6(const Eigen::VectorXd& q) {
  const double pi = M_PI;
  const double theta[6] = {q[0], q[1] - pi / 2, q[2], q[3], q[4], q[5] + pi};
  const double d[6] = {0.290, 0, 0, 0.302, 0, 0.072};
  const double a[6] = {0, 0.270, 0.070, 0, 0, 0};
  const double alpha[6] = {-pi / 2, 0, -pi / 2, pi / 2, -pi / 2, 0};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d[i]) *
        Eigen::Translation3d(a[i], 0, 0) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return T;
}

TEST(Kinematics, FlangeMatchesDhTableAtRandomConfigurations) {
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(11);
  // tool0 = flange rotated by rpy (0, pi/2, 0); DH frame 6 = tool0.
  const Eigen::Matrix3d flange_to_tool0 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    forwardKinematics(model, data, q);
    const Eigen::Isometry3d& flange = flangePlacement(model, data);
    const Eigen::Isometry3d dh = dhFrame6(q);
    EXPECT_LT((flange.translation() - dh.translation()).norm(), 1e-9);
    EXPECT_LT((flange.linear() * flange_to_tool0 - dh.linear()).norm(), 1e-9);
  }
}

Eigen::Vector3d rotationVee(const Eigen::Matrix3d& W) {
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(12);
  const double h = 1e-6;
  Eigen::MatrixXd J(6, model.nq);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    for (int link = 0; link <= model.nq; ++link) {
      computeJacobian(model, data, q, link, J);
      for (int j = 0; j < model.nq; ++j) {
        const Eigen::VectorXd step = h * Eigen::VectorXd::Unit(model.nq, j);
        forwardKinematics(model, data, q + step);
        const Eigen::Isometry3d plus = linkPlacement(data, link);
        forwardKinematics(model, data, q - step);
        const Eigen::Isometry3d minus = linkPlacement(data, link);
        const Eigen::Vector3d linear = (plus.translation() - minus.translation()) / (2 * h);
        const Eigen::Matrix3d dR = (plus.linear() - minus.linear()) / (2 * h);
        forwardKinematics(model, data, q);
        const Eigen::Vector3d angular = rotationVee(dR * linkPlacement(data, link).linear().transpose());
        EXPECT_LT((J.col(j).head<3>() - linear).norm(), 1e-8);
        EXPECT_LT((J.col(j).tail<3>() - angular).norm(), 1e-8);
      }
    }
  }
}

// The small chain with l2 split in two by a fixed joint (rotated and offset),
// a massless tool frame after l3; `joint_type` is the type of the split joint.
std::string splitChain(const std::string& joint_type) {
  std::string xml = test::smallChainUrdf();
  xml = test::replaceOnce(xml, "<parent link=\"l2\"/><child link=\"l3\"/>", "<parent link=\"l2b\"/><child link=\"l3\"/>");
  const std::string extra = R"(
  <link name="l2b">
    <inertial><origin xyz="0.03 -0.02 0.01" rpy="0.5 -0.3 0.2"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0.0005" ixz="0.0002" iyy="0.003" iyz="0" izz="0.005"/></inertial>
  </link>
  <joint name="split" type=")" + joint_type + R"(">
    <parent link="l2"/><child link="l2b"/>
    <origin xyz="0.12 0.01 -0.03" rpy="0.2 0.1 -0.4"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="l3"/><child link="tool"/><origin xyz="0 0 0.05" rpy="0 1.5707963 0"/>
  </joint>
  <link name="tool_mass">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0003"/></inertial>
  </link>
  <joint name="tool_mass_joint" type=")" + joint_type + R"(">
    <parent link="tool"/><child link="tool_mass"/><origin xyz="0.02 0 0.01" rpy="0.3 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>)";
  return test::replaceOnce(xml, "</robot>", extra);
}

TEST(Kinematics, FixedJointsMergeIntoTheParentBody) {
  const Model merged = parseUrdf(splitChain("fixed"), "merged.urdf");
  const Model unmerged = parseUrdf(splitChain("revolute"), "unmerged.urdf");
  ASSERT_EQ(merged.nq, 3);
  ASSERT_EQ(unmerged.nq, 5);  // j1, j2, split, j3, tool_mass_joint
  EXPECT_EQ(merged.linkIndex("l2b"), 2);
  EXPECT_EQ(merged.linkIndex("tool_mass"), 3);
  EXPECT_NEAR(merged.movingMass(), unmerged.movingMass(), 1e-12);
  Data merged_data(merged), unmerged_data(unmerged);
  std::mt19937 rng(13);
  // Joint indices of j1, j2, j3 in the unmerged chain; the extra joints are
  // held at zero position, velocity and acceleration.
  const int map[3] = {0, 1, 3};
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(merged, rng);
    const Eigen::VectorXd qd = test::randomVector(3, 2.0, rng);
    const Eigen::VectorXd qdd = test::randomVector(3, 5.0, rng);
    Eigen::VectorXd q5 = Eigen::VectorXd::Zero(5), qd5 = q5, qdd5 = q5;
    for (int i = 0; i < 3; ++i) {
      q5[map[i]] = q[i];
      qd5[map[i]] = qd[i];
      qdd5[map[i]] = qdd[i];
    }
    rnea(merged, merged_data, q, qd, qdd);
    rnea(unmerged, unmerged_data, q5, qd5, qdd5);
    crba(merged, merged_data, q);
    crba(unmerged, unmerged_data, q5);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(merged_data.tau[i], unmerged_data.tau[map[i]], 1e-12);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(merged_data.M(i, j), unmerged_data.M(map[i], map[j]), 1e-12);
    }
    // The last body's frame is l3's: the same pose in both chains.
    EXPECT_TRUE(linkPlacement(merged_data, 3).isApprox(linkPlacement(unmerged_data, 4), 1e-12));
  }
}

}  // namespace
}  // namespace catchopt
