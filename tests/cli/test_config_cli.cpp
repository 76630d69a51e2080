// The one configuration language through the program: every subcommand
// takes every shipped file holding the sections it needs, and a bad file is
// one line on stderr naming the key path, exit status 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "program_run.hpp"

namespace catchopt {
namespace {

const std::string kExperiments = CATCHOPT_SOURCE_DIR "/experiments/";

TEST(ConfigCli, SubcommandsTakeEveryFileHoldingTheirSections) {
  // A scenario file serves path, a ball scenario catch-point, a closed-loop file solve.
  for (const std::string& arguments :
       {"path --config " + kExperiments + "reference.yaml --samples 3",
        "path --config " + kExperiments + "report_ball.yaml --samples 3",
        "path --config " + kExperiments + "path.yaml --samples 3",
        "catch-point --config " + kExperiments + "report_ball.yaml --json",
        "solve --config " + kExperiments + "closed_loop.yaml --json",
        "feasibility --config " + kExperiments + "closed_loop_moving.yaml --json",
        "solve --config " + kExperiments + "random_catch.yaml --json"}) {
    const ProgramRun run = runCatchopt(arguments);
    EXPECT_EQ(run.status, 0) << arguments << "\n" << runCatchopt(arguments, true).out;
    EXPECT_FALSE(run.out.empty()) << arguments;
  }
}

TEST(ConfigCli, ACatchPointFromAFileIsTheOneFromTheFlags) {
  const ProgramRun file = runCatchopt("catch-point --config " + kExperiments + "report_ball.yaml --json");
  const ProgramRun flags = runCatchopt("catch-point --ball-pos 2,0,0 --ball-vel -3.15,0,2.86 --json");
  ASSERT_EQ(file.status, 0);
  EXPECT_EQ(file.out, flags.out);
}

// Runs the command on text written to a file in a scratch folder.
ProgramRun runOnText(const std::string& command, const std::string& text) {
  const auto folder = std::filesystem::temp_directory_path() / ("catchopt_config_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto file = folder / "bad.yaml";
  std::ofstream(file) << text;
  const ProgramRun run = runCatchopt(command + " --config " + file.string(), true);
  std::filesystem::remove_all(folder);
  return run;
}

void expectRefused(const std::string& command, const std::string& text, const std::string& fragment) {
  const ProgramRun run = runOnText(command, text);
  EXPECT_EQ(run.status, 2) << command << ": " << run.out;
  EXPECT_NE(run.out.find(fragment), std::string::npos) << command << ": " << run.out;
  ASSERT_FALSE(run.out.empty());
  EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << "more than one line: " << run.out;
}

TEST(ConfigCli, BadFilesAreOneLineNamingTheKeyPathAndExitTwo) {
  const std::string path = "path: {q_init: [0, 0, 0, 0, 0, 0], q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]}\n";
  expectRefused("solve", path + "problem: {N: 20, objectiv: time}\n", "bad.yaml: problem.objectiv: unknown key");
  expectRefused("solve", path + "problem: {N: twenty}\n", "bad.yaml: problem.N: expected an integer");
  expectRefused("solve", path + "problem: {}\nloop: {plant: {sed: 1}}\n", "bad.yaml: loop.plant.sed: unknown key");
  expectRefused("solve", path, "bad.yaml: problem: missing section (needed by solve");
  expectRefused("feasibility", path + "problem: {}\nrobot: irb121\n", "bad.yaml: robot: unknown robot 'irb121'");
  expectRefused("path", "robot: irb120\n", "bad.yaml: path: missing section (needed by path");
  expectRefused("path", "path: {kind: smooth, q_init: [0, 0, 0, 0, 0, 0], q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2], s_now: 0.3}\n",
                "bad.yaml: path.s_now: unknown key");
  expectRefused("simulate", path + "problem: {}\n", "bad.yaml: ball: missing section (needed by simulate");
  expectRefused("catch-point", path, "bad.yaml: ball: missing section (needed by catch-point");
  const ProgramRun sweep = runOnText("sweep --progress none --out /nonexistent/x", "description: no sweep\n");
  EXPECT_EQ(sweep.status, 2);
}

TEST(ConfigCli, SimulateRefusesAFileWithoutALoop) {
  const ProgramRun run = runCatchopt("simulate --config " + kExperiments + "report_ball.yaml", true);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("report_ball.yaml: loop: missing section (needed by simulate: path, problem, ball, loop)"),
            std::string::npos)
      << run.out;
}

TEST(ConfigCli, ConfigKeysPrintsTheReferenceTable) {
  const ProgramRun run = runCatchopt("config-keys --markdown");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("| key | type | default | unit | meaning |\n", 0), 0u) << run.out.substr(0, 200);
  for (const char* key : {"`problem.N`", "`loop.plant.mass_scale`", "`ball.random_seed`", "`sweep.parameters`",
                          "`path.q_init`", "`ipopt`"}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace catchopt
