// `catchopt solve --discretization`: the flag end to end, on the reference
// scenario under the report's problem (no speed limits, no viscous friction,
// no armature), where the midpoint scheme's excess is largest.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "program_run.hpp"

namespace catchopt {
namespace {

const std::string kReference = "--config " CATCHOPT_SOURCE_DIR "/experiments/reference.yaml";
const std::string kReportModel = " --set velocity_limits=false --set friction=coulomb --set armature=none";

nlohmann::json solveJson(const std::string& extra) {
  const ProgramRun run =
      runCatchopt("solve " + kReference + kReportModel + " --objective time --solver reachability --N 15 --json " + extra);
  EXPECT_EQ(run.status, 0) << run.out;
  return nlohmann::json::parse(run.out);
}

TEST(CliDiscretization, SafeHoldsTheTorqueLimitsDenselyMidpointDoesNot) {
  EXPECT_EQ(solveJson("")["discretization"], "safe");  // the default
  const nlohmann::json midpoint = solveJson("--discretization midpoint");
  EXPECT_EQ(midpoint["discretization"], "midpoint");
  EXPECT_EQ(midpoint["status"], "optimal");
  EXPECT_GT(midpoint["max_torque_violation_dense"].get<double>(), 0.15);  // 16.9 % (issue 14)

  const nlohmann::json safe = solveJson("--discretization safe");
  EXPECT_EQ(safe["discretization"], "safe");
  EXPECT_EQ(safe["status"], "optimal");
  EXPECT_LE(safe["max_torque_violation_dense"].get<double>(), 1e-6);
  EXPECT_EQ(safe["verification"]["max_torque_violation_dense"], safe["max_torque_violation_dense"]);
  EXPECT_GT(safe["duration_s"].get<double>(), midpoint["duration_s"].get<double>());
}

TEST(CliDiscretization, UnknownSchemeIsOneLineAndExitTwo) {
  const ProgramRun run = runCatchopt("solve " + kReference + " --discretization trapezoid", true);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("--discretization"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << run.out;
}

}  // namespace
}  // namespace catchopt
