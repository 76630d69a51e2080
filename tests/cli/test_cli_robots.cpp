// Robot-specific figures on a robot that lacks them, run as a user would:
// one line naming the robot and what it lacks, exit 2.
#include <gtest/gtest.h>

#include <string>

#include "program_run.hpp"

namespace catchopt {
namespace {

const std::string kPlanar3 = CATCHOPT_SOURCE_DIR "/experiments/examples/planar3_cubic.yaml";

void expectOneLine(const ProgramRun& run, const std::string& expected) {
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_NE(run.out.find(expected), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << run.out;  // one line
}

TEST(CliRobots, HoldingLimitsOnARobotWithoutThem) {
  const ProgramRun run = runCatchopt("solve --config " + kPlanar3 + " --torque-limits holding", true);
  expectOneLine(run, "--torque-limits holding: robot 'planar3' defines no holding torque set");
  EXPECT_EQ(run.out.find("must have dim"), std::string::npos) << run.out;
}

TEST(CliRobots, CatchPointOnARobotWithoutAWorkspaceSphere) {
  const ProgramRun run = runCatchopt("catch-point --ball-pos 2,0,0 --ball-vel -3.15,0,2.86 --robot " CATCHOPT_SOURCE_DIR
                                     "/robots/planar3/planar3.yaml",
                                     true);
  expectOneLine(run, "robot 'planar3' defines no workspace sphere");
}

TEST(CliRobots, Planar3SolvesTimeOptimally) {
  const ProgramRun run = runCatchopt("solve --config " + kPlanar3 + " --objective time --json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("\"status\":\"optimal\""), std::string::npos) << run.out;
}

}  // namespace
}  // namespace catchopt
