// The tool frame: the URDF's last link with the fixed joints after the last
// moving joint kept, or the link a robot description names.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

std::string planar3Path() { return std::string(CATCHOPT_SOURCE_DIR) + "/robots/planar3/planar3.urdf"; }

// planar3's tool point in the x-z plane, from the link lengths (0.4, 0.3,
// 0.2 m after the 0.3 m pedestal) and theta_i = q_1 + ... + q_i about +y.
Eigen::Vector3d planarTip(const Eigen::VectorXd& q) {
  const double lengths[3] = {0.4, 0.3, 0.2};
  Eigen::Vector3d tip(0.0, 0.0, 0.3);
  double theta = 0.0;
  for (int i = 0; i < 3; ++i) {
    theta += q[i];
    tip += lengths[i] * Eigen::Vector3d(std::cos(theta), 0.0, -std::sin(theta));
  }
  return tip;
}

TEST(ToolFrame, DefaultIsTheUrdfsLastLinkWithItsFixedJoint) {
  const Model model = loadUrdf(planar3Path());
  EXPECT_EQ(model.tool_link, "tool");
  EXPECT_EQ(model.tool_body, 3);
  EXPECT_LT((model.tool_placement.translation() - Eigen::Vector3d(0.2, 0.0, 0.0)).norm(), 1e-15);
  Data data(model);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    forwardKinematics(model, data, q);
    EXPECT_LT((toolPlacement(model, data).translation() - planarTip(q)).norm(), 1e-12);
    const double theta = q.sum();
    EXPECT_LT((toolPlacement(model, data).linear() - Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).matrix()).norm(),
              1e-12);
  }
}

TEST(ToolFrame, Irb120ToolFrameIsLink6AsBefore) {
  const Model& model = test::irb120();
  EXPECT_EQ(model.tool_link, "link_6");
  EXPECT_EQ(model.tool_body, 6);
  EXPECT_TRUE(model.tool_placement.matrix() == Eigen::Matrix4d::Identity());
  Data data(model);
  std::mt19937 rng(3);
  const Eigen::VectorXd q = test::randomConfiguration(model, rng);
  forwardKinematics(model, data, q);
  EXPECT_TRUE(toolPlacement(model, data).matrix() == linkPlacement(data, 6).matrix());
}

TEST(ToolFrame, AnotherLinkOfTheChainCanBeChosen) {
  Model model = loadUrdf(planar3Path());
  model.setToolLink("link_3");
  EXPECT_EQ(model.tool_body, 3);
  EXPECT_TRUE(model.tool_placement.matrix() == Eigen::Matrix4d::Identity());
  model.setToolLink("base_link");
  EXPECT_EQ(model.tool_body, 0);
  try {
    model.setToolLink("gripper");
    ADD_FAILURE() << "an unknown tool link was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "robot 'planar3' has no link 'gripper' on its chain (links: base_link, link_1, link_2, link_3, tool)");
  }
  RobotDescription robot;
  robot.name = "planar3";
  robot.urdf_path = planar3Path();
  robot.tool_link = "link_2";
  EXPECT_EQ(robot.loadModel().tool_body, 2);
  robot.tool_link = "nowhere";
  EXPECT_THROW((void)robot.loadModel(), InputError);
}

TEST(ToolFrame, ToolJacobianMatchesFiniteDifferences) {
  const Model model = loadUrdf(planar3Path());
  Data data(model);
  std::mt19937 rng(11);
  const Eigen::VectorXd q = test::randomConfiguration(model, rng);
  Eigen::MatrixXd J(6, model.nq);
  computeToolJacobian(model, data, q, J);
  const double h = 1e-6;
  for (int j = 0; j < model.nq; ++j) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(model.nq);
    step[j] = h;
    const Eigen::Vector3d velocity = (planarTip(q + step) - planarTip(q - step)) / (2.0 * h);
    EXPECT_LT((J.col(j).head<3>() - velocity).norm(), 1e-8);
    EXPECT_LT((J.col(j).tail<3>() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  }
}

// An IRB 120 with a gripper link fixed 0.1 m beyond the flange and turned:
// the closed form solves for the tool frame's pose, not link 6's.
TEST(ToolFrame, ClosedFormIkTargetsTheToolFrame) {
  std::ifstream file(defaultRobotPath());
  std::stringstream text;
  text << file.rdbuf();
  const std::string gripper = R"(  <link name="gripper"/>
  <joint name="gripper_joint" type="fixed">
    <parent link="link_6"/><child link="gripper"/>
    <origin xyz="0.1 0.02 0" rpy="0.3 0 0"/>
  </joint>
</robot>)";
  const Model model = parseUrdf(test::replaceOnce(text.str(), "</robot>", gripper), "irb120 + gripper");
  EXPECT_EQ(model.tool_link, "gripper");
  const auto ik = makeInverseKinematics(model);
  EXPECT_EQ(ik->name(), "irb120-closed-form");
  Data data(model);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.4, 0.3, -0.2, 0.5, -0.7, 0.3).finished();
  forwardKinematics(model, data, q);
  const Eigen::Isometry3d target = toolPlacement(model, data);
  const IkResult result = ik->solve(target, q);
  ASSERT_TRUE(result.success) << result.reason;
  EXPECT_LT(result.max_position_error, 1e-9);
  EXPECT_LT(result.max_orientation_error, 1e-9);
  EXPECT_LT((result.q - q).norm(), 1e-8);

  // A tool frame on an earlier link does not have the closed form's geometry.
  Model wrist = model;
  wrist.setToolLink("link_4");
  std::string reason;
  EXPECT_FALSE(Irb120InverseKinematics::applies(wrist, &reason));
  EXPECT_NE(reason.find("link_4"), std::string::npos) << reason;
  try {
    (void)Irb120InverseKinematics(wrist);
    ADD_FAILURE() << "the closed form accepted a tool frame on link 4";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("robot 'abb_irb120'"), std::string::npos) << error.what();
  }
}

TEST(ToolFrame, ClosedFormIsRefusedOnAnotherRobotNamingIt) {
  const Model model = loadUrdf(planar3Path());
  try {
    (void)Irb120InverseKinematics(model);
    ADD_FAILURE() << "the IRB 120 closed form accepted planar3";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("robot 'planar3'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("6 joints"), std::string::npos) << error.what();
  }
  EXPECT_EQ(makeInverseKinematics(model)->name(), "numerical-dls");
}

}  // namespace
}  // namespace catchopt
