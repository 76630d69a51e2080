// Loading the shipped IRB 120 and refusing malformed URDFs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

TEST(Irb120Urdf, LoadsTheFiguresOfTheReference) {
  const Model& model = test::irb120();
  ASSERT_EQ(model.nq, 6);
  EXPECT_EQ(model.joint_names.front(), "joint_1");
  EXPECT_EQ(model.link_names.back(), "link_6");
  Eigen::VectorXd effort(6), coulomb(6), viscous(6), upper(6), speed(6);
  effort << 100, 140, 45, 15, 17, 6.3;
  coulomb << 7.5, 10.5, 3.4, 1.1, 1.3, 0.47;
  viscous << 1.72, 2.41, 0.77, 0.20, 0.23, 0.064;
  upper << 2.87979, 1.91986, 1.22173, 2.79253, 2.094395, 6.98132;
  speed << 4.36332, 4.36332, 4.36332, 5.58505, 5.58505, 7.33038;
  EXPECT_TRUE(model.effort_limit.isApprox(effort));
  EXPECT_TRUE(model.coulomb_friction.isApprox(coulomb));
  EXPECT_TRUE(model.viscous_friction.isApprox(viscous));
  EXPECT_TRUE(model.position_upper.isApprox(upper));
  EXPECT_TRUE(model.velocity_limit.isApprox(speed));
  EXPECT_DOUBLE_EQ(model.position_lower[2], -1.91986);
  EXPECT_TRUE(model.armature.isZero());
  EXPECT_NEAR(model.movingMass(), 11.931, 1e-9);
  EXPECT_NEAR(model.inertias[0].mass, 6.215, 1e-12);
  // link_6: the disc values, not the 0.001 I placeholder.
  EXPECT_NEAR(model.inertias[6].inertia(0, 0), 2.7e-5, 1e-15);
  EXPECT_NEAR(model.inertias[6].inertia(1, 1), 1.5e-5, 1e-15);
}

TEST(Irb120Urdf, FlangeAtZeroIsAtThePublishedPosition) {
  const Model& model = test::irb120();
  Data data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(6));
  const Eigen::Isometry3d& flange = flangePlacement(model, data);
  EXPECT_LT((flange.translation() - Eigen::Vector3d(0.374, 0.0, 0.630)).norm(), 1e-12);
  EXPECT_TRUE(flange.linear().isIdentity(1e-12));
}

TEST(Urdf, MissingFileIsAModelError) {
  try {
    loadUrdf("/nonexistent/robot.urdf");
    FAIL() << "no exception";
  } catch (const ModelError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

struct BrokenUrdf {
  const char* label;
  std::string xml;
  const char* must_mention;  // the offending element
};

std::vector<BrokenUrdf> brokenUrdfs() {
  using test::replaceOnce;
  const std::string good = test::smallChainUrdf();
  const std::string j2_limit = R"(<limit lower="-2" upper="2" velocity="4" effort="50"/>
    <dynamics friction="1.0" damping="0.5"/>
  </joint>
  <joint name="j3")";
  return {
      {"empty file", "", "empty"},
      {"blank file", "  \n ", "empty"},
      {"not XML", "this is not a robot", "not XML"},
      {"truncated XML", good.substr(0, good.size() / 2), "not XML"},
      {"no robot element", "<?xml version=\"1.0\"?><machine/>", "not a valid URDF"},
      {"branch", replaceOnce(good, "<parent link=\"l2\"/>", "<parent link=\"l1\"/>"), "link 'l1'"},
      {"prismatic", replaceOnce(good, "name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"prismatic\""), "joint 'j2'"},
      {"continuous", replaceOnce(good, "name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"continuous\""),
       "joint 'j2'"},
      {"floating", replaceOnce(good, "name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"floating\""), "joint 'j2'"},
      {"moving link without inertia",
       replaceOnce(good, R"(<inertial><origin xyz="0.1 0 0.02" rpy="0.1 0.2 0.3"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.015" iyz="0" izz="0.012"/></inertial>)", ""),
       "link 'l2'"},
      {"bad number", replaceOnce(good, "<mass value=\"1.5\"/>", "<mass value=\"one\"/>"), "link 'l2' <mass"},
      {"bad inertia number", replaceOnce(good, "ixy=\"0.001\"", "ixy=\"0.001x\""), "link 'l2' <inertia ixy"},
      {"NaN mass", replaceOnce(good, "<mass value=\"1.5\"/>", "<mass value=\"nan\"/>"), "link 'l2' <mass"},
      {"infinite effort", replaceOnce(good, "effort=\"20\"", "effort=\"inf\""), "joint 'j3' <limit effort"},
      {"NaN origin", replaceOnce(good, "<origin xyz=\"0 0 0.3\"", "<origin xyz=\"0 nan 0.3\""), "joint 'j2' <origin"},
      {"two-number axis", replaceOnce(good, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1\"/>"), "joint 'j2' <axis"},
      {"unknown parent", replaceOnce(good, "<parent link=\"l1\"/>", "<parent link=\"l9\"/>"), "l9"},
      {"negative mass", replaceOnce(good, "<mass value=\"1.5\"/>", "<mass value=\"-1.5\"/>"), "link 'l2'"},
      {"zero mass", replaceOnce(good, "<mass value=\"1.5\"/>", "<mass value=\"0\"/>"), "link 'l2'"},
      {"indefinite inertia", replaceOnce(good, "ixx=\"0.01\" ixy=\"0.001\"", "ixx=\"-0.01\" ixy=\"0.001\""),
       "link 'l2'"},
      {"triangle inequality",
       replaceOnce(good, "ixx=\"0.01\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.015\" iyz=\"0\" izz=\"0.012\"",
                   "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.012\""),
       "link 'l2'"},
      {"lower above upper", replaceOnce(good, j2_limit, replaceOnce(j2_limit, "lower=\"-2\" upper=\"2\"", "lower=\"2\" upper=\"-2\"")),
       "joint 'j2'"},
      {"zero velocity limit", replaceOnce(good, j2_limit, replaceOnce(j2_limit, "velocity=\"4\"", "velocity=\"0\"")),
       "joint 'j2'"},
      {"zero effort limit", replaceOnce(good, j2_limit, replaceOnce(j2_limit, "effort=\"50\"", "effort=\"0\"")),
       "joint 'j2'"},
      {"missing limit", replaceOnce(good, j2_limit, replaceOnce(j2_limit, "<limit lower=\"-2\" upper=\"2\" velocity=\"4\" effort=\"50\"/>", "")),
       "j2"},
      {"negative friction", replaceOnce(good, j2_limit, replaceOnce(j2_limit, "friction=\"1.0\"", "friction=\"-1.0\"")),
       "joint 'j2'"},
      {"zero axis", replaceOnce(good, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>"), "j2"},
      {"no revolute joint", R"(<robot name="r"><link name="a"/></robot>)", "no revolute joint"},
  };
}

TEST(Urdf, MalformedDescriptionsAreRefusedNamingTheElement) {
  // The unmodified chain loads, so each failure below is due to its edit.
  ASSERT_EQ(parseUrdf(test::smallChainUrdf(), "chain.urdf").nq, 3);
  for (const BrokenUrdf& broken : brokenUrdfs()) {
    SCOPED_TRACE(broken.label);
    try {
      parseUrdf(broken.xml, "broken.urdf");
      ADD_FAILURE() << broken.label << ": accepted";
    } catch (const ModelError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("broken.urdf", 0), 0u) << message;
      EXPECT_NE(message.find(broken.must_mention), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    } catch (const std::exception& error) {
      ADD_FAILURE() << broken.label << ": wrong exception type: " << error.what();
    }
  }
}

}  // namespace
}  // namespace catchopt
