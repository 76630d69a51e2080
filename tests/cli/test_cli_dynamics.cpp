// The catchopt program's model and dynamics commands, run as a user would.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/urdf.hpp"
#include "program_run.hpp"

namespace catchopt {
namespace {

Eigen::VectorXd vectorFrom(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::MatrixXd matrixFrom(const nlohmann::json& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = vectorFrom(rows[i]).transpose();
  return m;
}

TEST(CliDynamics, JsonMatchesTheLibrary) {
  const ProgramRun run = runCatchopt("dynamics --q 0.1,-0.4,0.3,0.2,-0.5,0.7 --qd 0.5,1,-1,0,2,-0.3 --qdd 1,2,3,-4,5,-6 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  Eigen::VectorXd q(6), qd(6), qdd(6);
  q << 0.1, -0.4, 0.3, 0.2, -0.5, 0.7;
  qd << 0.5, 1, -1, 0, 2, -0.3;
  qdd << 1, 2, 3, -4, 5, -6;
  rnea(model, data, q, qd, qdd);
  EXPECT_LT((vectorFrom(out["tau"]) - data.tau).norm(), 1e-12);
  crba(model, data, q);
  EXPECT_LT((matrixFrom(out["M"]) - data.M).norm(), 1e-12);
  computeGravity(model, data, q);
  EXPECT_LT((vectorFrom(out["g"]) - data.g).norm(), 1e-12);
  computeCoriolisMatrix(model, data, q, qd);
  EXPECT_LT((matrixFrom(out["C"]) - data.C).norm(), 1e-12);
  computeFriction(model, data, qd);
  EXPECT_LT((vectorFrom(out["friction"]) - data.friction).norm(), 1e-12);
  forwardKinematics(model, data, q);
  EXPECT_LT((vectorFrom(out["flange"]["position"]) - flangePlacement(model, data).translation()).norm(), 1e-12);
  EXPECT_LT((matrixFrom(out["flange"]["rotation"]) - flangePlacement(model, data).linear()).norm(), 1e-12);
}

TEST(CliDynamics, DefaultsToRestAndThePublishedFlange) {
  const ProgramRun run = runCatchopt("dynamics --q 0,0,0,0,0,0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_LT((vectorFrom(out["tau"]) - vectorFrom(out["g"])).norm(), 1e-12);
  EXPECT_LT((vectorFrom(out["friction"])).norm(), 1e-15);
  EXPECT_LT((vectorFrom(out["flange"]["position"]) - Eigen::Vector3d(0.374, 0, 0.630)).norm(), 1e-12);
}

TEST(CliModel, InfoJsonListsJointsAndMasses) {
  const ProgramRun run = runCatchopt("model info --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  ASSERT_EQ(out["joints"].size(), 6u);
  EXPECT_EQ(out["joints"][1]["name"], "joint_2");
  EXPECT_DOUBLE_EQ(out["joints"][1]["effort"].get<double>(), 140.0);
  EXPECT_DOUBLE_EQ(out["joints"][5]["coulomb_friction"].get<double>(), 0.47);
  EXPECT_NEAR(out["total_moving_mass"].get<double>(), 11.931, 1e-9);
  const ProgramRun table = runCatchopt("model info");
  ASSERT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("joint_6"), std::string::npos);
}

TEST(CliModel, InfoShowsTheModelTheProblemsUseWithItsDescription) {
  // The default robot is the description of robots/irb120: its rotor
  // inertia is in the model, its holding set and workspace beside it.
  const ProgramRun run = runCatchopt("model info --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["description"], "irb120");
  EXPECT_DOUBLE_EQ(out["joints"][0]["armature"].get<double>(), 0.432);
  EXPECT_DOUBLE_EQ(out["joints"][1]["holding_effort"].get<double>(), 42.5);
  EXPECT_DOUBLE_EQ(out["holding_torque_limits"][5].get<double>(), 1.26);
  EXPECT_DOUBLE_EQ(out["workspace_sphere"]["radius"].get<double>(), 0.58);
  // The same URDF alone (no robot YAML beside it): the bare model.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("catchopt_model_info_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(CATCHOPT_SOURCE_DIR "/robots/irb120/irb120.urdf", folder / "bare.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  const ProgramRun bare = runCatchopt("model info --json --urdf " + (folder / "bare.urdf").string());
  ASSERT_EQ(bare.status, 0) << bare.out;
  const nlohmann::json plain = nlohmann::json::parse(bare.out);
  EXPECT_DOUBLE_EQ(plain["joints"][0]["armature"].get<double>(), 0.0);
  EXPECT_TRUE(plain["joints"][1]["holding_effort"].is_null());
  EXPECT_TRUE(plain["workspace_sphere"].is_null());
  EXPECT_DOUBLE_EQ(plain["total_moving_mass"].get<double>(), out["total_moving_mass"].get<double>());
  const ProgramRun table = runCatchopt("model info --urdf " + (folder / "bare.urdf").string());
  EXPECT_NE(table.out.find("the bare URDF"), std::string::npos) << table.out;
  std::filesystem::remove_all(folder);
}

TEST(CliDynamics, BadInputExitsNonZeroWithOneLine) {
  const char* cases[] = {
      "dynamics --q 0,0,0,0,0 --json",                  // wrong size
      "dynamics --q 0,0,0,0,0,0,0 --json",              // wrong size
      "dynamics --q 0,0,nan,0,0,0 --json",              // NaN
      "dynamics --q 0,0,0,0,0,inf --json",              // Inf
      "dynamics --q 0,0,x,0,0,0 --json",                // not a number
      "dynamics --q 0,0,,0,0,0 --json",                 // empty value
      "dynamics --q 0,0,0,0,0,0 --qd 1,2 --json",       // wrong size
      "dynamics --q 0,0,0,0,0,0 --bogus --json",        // unknown flag
      "dynamics --json",                                // missing --q
      "dynamics --urdf /nonexistent.urdf --q 0,0,0,0,0,0",  // missing file
      "model info --urdf /nonexistent.urdf",
      "model info --bogus",
      "model info --robot no_such_robot",
      "model info --robot irb120 --urdf robots/irb120/irb120.urdf",  // one or the other
  };
  for (const char* arguments : cases) {
    SCOPED_TRACE(arguments);
    const ProgramRun run = runCatchopt(arguments, true);
    EXPECT_NE(run.status, 0);
    EXPECT_FALSE(run.out.empty());
    ASSERT_FALSE(run.out.empty());
    EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << run.out;
  }
}

}  // namespace
}  // namespace catchopt
