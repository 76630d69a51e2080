// Robot description files (robots/<name>/<name>.yaml): the shipped IRB 120's
// figures, strict reading, and the rules that need a figure a robot lacks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

const char* const kScenario = R"(
robot: ROBOT
path:
  q_init: [0, 0, 0, 0, 0, 0]
  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]
problem:
  N: 20
  b_init: 2.5
  t_catch: 0.6
  objective: energy
  torque_limits: LIMITS
)";

std::string scenarioText(const std::string& robot, const std::string& limits) {
  std::string text = kScenario;
  text.replace(text.find("ROBOT"), 5, robot);
  text.replace(text.find("LIMITS"), 6, limits);
  return text;
}

// The InputError's text, or "" if parsing succeeded.
std::string scenarioError(const std::string& text, const std::string& base_dir) {
  try {
    (void)parseScenario(text, "robot.yaml", base_dir);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

void writeFile(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(RobotDescription, ShippedIrb120CarriesTheFiguresOfModelMd) {
  const RobotDescription robot = loadRobotDescription(defaultRobotDescriptionPath());
  EXPECT_EQ(robot.name, "irb120");
  EXPECT_EQ(std::filesystem::path(robot.urdf_path), std::filesystem::path(defaultRobotPath()));
  const Model model = loadUrdf(robot.urdf_path);
  ASSERT_TRUE(robot.holding_torque_limits);
  ASSERT_EQ(robot.holding_torque_limits->size(), model.nq);
  Eigen::VectorXd holding(6);
  holding << 20.0, 42.5, 17.6, 3.0, 3.4, 1.26;  // docs/model.md, the holding set [N m]
  EXPECT_EQ(*robot.holding_torque_limits, holding);
  // Each holding limit stays below the peak (URDF effort) limit.
  EXPECT_TRUE((robot.holding_torque_limits->array() < model.effort_limit.array()).all());
  ASSERT_TRUE(robot.workspace_sphere);
  EXPECT_EQ(robot.workspace_sphere->centre, Eigen::Vector3d(0.0, 0.0, 0.29));  // joint 2 axis [PUB]
  EXPECT_EQ(robot.workspace_sphere->radius, 0.58);
  const CatchPointOptions options = robot.catchPointOptions();
  EXPECT_EQ(options.workspace_radius, 0.58);
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
}

TEST(RobotDescription, DefaultScenarioRobotIsTheShippedOneWithItsHoldingSet) {
  const Scenario scenario = parseScenario(scenarioText("irb120", "holding"), "robot.yaml", ".");
  EXPECT_EQ(scenario.robot.name, "irb120");
  EXPECT_EQ(scenario.robot_path, scenario.robot.urdf_path);
  EXPECT_EQ(scenario.settings.tau_max, *scenario.robot.holding_torque_limits);
  EXPECT_EQ(scenario.settings.tau_min, -*scenario.robot.holding_torque_limits);
}

TEST(RobotDescription, HoldingLimitsNeedARobotThatDefinesThem) {
  const auto folder = testing::scratchFolder("robot_description");
  // A bare URDF (no robot YAML of its stem beside it) has no holding set.
  std::filesystem::copy_file(defaultRobotPath(), folder / "bare_arm.urdf");
  const std::string bare = scenarioError(scenarioText("bare_arm.urdf", "holding"), folder.string());
  EXPECT_NE(bare.find("robot 'bare_arm' defines no holding torque set"), std::string::npos) << bare;
  EXPECT_EQ(bare.find('\n'), std::string::npos) << bare;
  // Nor has a description without holding_torque_limits; peak still works.
  writeFile(folder / "plain.yaml", "name: plain\nurdf: " + defaultRobotPath() + "\n");
  const std::string plain = scenarioError(scenarioText("plain.yaml", "holding"), folder.string());
  EXPECT_NE(plain.find("problem.torque_limits: robot 'plain' defines no holding torque set"), std::string::npos)
      << plain;
  EXPECT_EQ(scenarioError(scenarioText("plain.yaml", "peak"), folder.string()), "");
  // A holding set of the wrong length is refused too.
  writeFile(folder / "short.yaml", "name: short\nurdf: " + defaultRobotPath() + "\nholding_torque_limits: [1, 2]\n");
  EXPECT_NE(scenarioError(scenarioText("short.yaml", "holding"), folder.string()).find("has 2 entries"),
            std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(RobotDescription, ReadStrictly) {
  const auto folder = testing::scratchFolder("robot_description_bad");
  const std::string urdf = "urdf: " + defaultRobotPath() + "\n";
  const std::pair<const char*, std::string> bad[] = {
      {"unknown", "name: x\n" + urdf + "payload: 3\n"},
      {"no_name", urdf},
      {"bad_limit", "name: x\n" + urdf + "holding_torque_limits: [1, -2, 3]\n"},
      {"bad_radius", "name: x\n" + urdf + "workspace_sphere: {centre: [0, 0, 0.3], radius: 0}\n"},
      {"bad_centre", "name: x\n" + urdf + "workspace_sphere: {centre: [0, 0], radius: 0.5}\n"},
      {"sphere_key", "name: x\n" + urdf + "workspace_sphere: {centre: [0, 0, 0.3], radius: 0.5, r: 1}\n"},
  };
  for (const auto& [name, text] : bad) {
    const auto path = folder / (std::string(name) + ".yaml");
    writeFile(path, text);
    EXPECT_THROW((void)loadRobotDescription(path.string()), InputError) << name;
  }
  EXPECT_THROW((void)loadRobotDescription((folder / "missing.yaml").string()), InputError);
  std::filesystem::remove_all(folder);
}

// armature and tool_link: each bad value refused in one line naming the key.
TEST(RobotDescription, ArmatureAndToolLinkReadStrictly) {
  const auto folder = testing::scratchFolder("robot_description_armature");
  const std::string head = "name: x\nurdf: " + defaultRobotPath() + "\n";
  const std::pair<const char*, std::string> bad[] = {
      {"armature: [0.1, 0.1, -0.01, 0.1, 0.1, 0.1]", "armature"},
      {"armature: [0.1, 0.1, .nan, 0.1, 0.1, 0.1]", "armature"},
      {"armature: [0.1, 0.1]", "armature has 2 entries, its URDF 6 joints"},
      {"armature: fast", "armature"},
      {"tool_link: gripper", "tool_link: robot 'abb_irb120' has no link 'gripper' on its chain"},
      {"tool_link: ''", "tool_link"},
  };
  int k = 0;
  for (const auto& [line, expected] : bad) {
    const auto path = folder / ("bad" + std::to_string(k++) + ".yaml");
    writeFile(path, head + line + "\n");
    try {
      (void)loadRobotDescription(path.string());
      ADD_FAILURE() << line << " was accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(expected), std::string::npos) << line << ": " << message;
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  writeFile(folder / "good.yaml", head + "armature: [0.1, 0.2, 0.3, 0.01, 0.02, 0.03]\ntool_link: link_4\n");
  const RobotDescription robot = loadRobotDescription((folder / "good.yaml").string());
  const Model model = robot.loadModel();
  EXPECT_EQ(model.armature, (Eigen::VectorXd(6) << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03).finished());
  EXPECT_EQ(model.tool_link, "link_4");
  EXPECT_EQ(model.tool_body, 4);
  std::filesystem::remove_all(folder);
}

// The shipped IRB 120 carries the rotor inertia estimate of docs/model.md,
// the same figures as the test fixture; `armature: none` in a configuration
// takes it out again (the report's model).
TEST(RobotDescription, Irb120ArmatureIsShippedAndAConfigurationCanLeaveItOut) {
  const RobotDescription shipped = loadRobotDescription(defaultRobotDescriptionPath());
  ASSERT_TRUE(shipped.armature);
  const RobotDescription fixture =
      loadRobotDescription(std::string(CATCHOPT_SOURCE_DIR) + "/tests/fixtures/irb120_armature.yaml");
  ASSERT_TRUE(fixture.armature);
  EXPECT_EQ(*shipped.armature, *fixture.armature);
  const Model model = shipped.loadModel();
  EXPECT_EQ(model.armature, *shipped.armature);
  EXPECT_TRUE((model.armature.array() > 0.0).all());

  const std::string base = "robot: irb120\npath: {q_init: [0, 0, 0, 0, 0, 0], q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]}\n"
                           "problem: {N: 10}\n";
  const experiments::Scenario with = experiments::parseScenario(base, "with.yaml", ".");
  ASSERT_TRUE(with.robot.armature);
  const experiments::Scenario without = experiments::parseScenario(base + "armature: none\n", "without.yaml", ".");
  EXPECT_FALSE(without.robot.armature);
  EXPECT_TRUE(without.robot.loadModel().armature.isZero());
  try {
    (void)experiments::parseScenario(base + "armature: off\n", "bad.yaml", ".");
    ADD_FAILURE() << "armature: off was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("armature"), std::string::npos) << error.what();
  }
}

TEST(RobotDescription, CatchPointOptionsNeedAWorkspaceSphere) {
  RobotDescription robot;
  robot.name = "bare";
  EXPECT_THROW((void)robot.catchPointOptions(), InputError);
  EXPECT_THROW((void)robot.holdingTorqueLimits(), InputError);
  // Without the robot's sphere the options are invalid, not an IRB 120 default.
  std::string error;
  EXPECT_FALSE(CatchPointOptions{}.IsValid(&error));
}

}  // namespace
}  // namespace catchopt::experiments
