// The one configuration language: every shipped file is accepted by every
// reader whose sections it holds, relative paths start at the file that
// names them, robots are found by name, YAML or URDF, and a bad file is
// refused in one line naming the key path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/calibration_study.hpp"
#include "catchopt/experiments/catch_study_variants.hpp"
#include "catchopt/experiments/pareto_study.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shippedConfigFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(CATCHOPT_SOURCE_DIR "/experiments")) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  for (const auto& entry : fs::directory_iterator(CATCHOPT_SOURCE_DIR "/results/closed_loop")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Which readers take the file, by the sections it holds; each is run.
std::vector<std::string> acceptingReaders(const fs::path& file) {
  // The study files (experiments/studies/) have a schema of their own.
  const YamlReader root = YamlReader::fromFile(file.string());
  if (root.has("pareto")) {
    (void)loadParetoStudySpec(file.string());
    return {"pareto study"};
  }
  if (root.has("calibration")) {
    (void)loadCalibrationSpec(file.string());
    return {"calibration study"};
  }
  if (root.has("catch_study")) {
    (void)loadCatchComparisonSpec(file.string());
    return {"catch study"};
  }
  const ConfigDocument document = loadConfig(file.string());
  std::vector<std::string> readers;
  const RobotDescription robot = robotFromConfig(document);
  if (document.has("path")) {
    const PathConfig path = readPathConfig(document.section("path"), document.baseDir());
    if (path.needsCatch() && !path.q_catch) {
      EXPECT_TRUE(document.has("ball")) << file << ": a path without q_catch needs a ball";
    }
    readers.push_back("path");
    if (document.has("ball")) {
      (void)readBallSection(document.section("ball"), robot, path.start());
      readers.push_back("catch-point");
    }
  }
  if (document.has("path") && document.has("problem")) {
    const Scenario scenario = scenarioFromConfig(document);
    EXPECT_EQ(scenario.q_catch.size(), scenario.q_init.size()) << file;
    readers.push_back("solve");
  }
  if (document.has("path") && document.has("problem") && document.has("ball") && document.has("loop")) {
    const CatchSimulationConfig config = catchSimulationFromConfig(document);
    EXPECT_EQ(config.q_init.size(), 6) << file;
    readers.push_back("simulate");
  }
  if (document.has("sweep")) {
    const SweepSpec spec = loadSweepSpec(file.string());
    const ConfigDocument base = loadConfig(spec.scenario_path);
    if (base.has("path") && base.has("problem")) {
      const std::string base_text = readTextFile(spec.scenario_path);
      for (const Cell& cell : spec.cells()) (void)cellScenario(base_text, spec, cell.values);
      readers.push_back("sweep");
    } else {
      readers.push_back("sweep spec");
    }
  }
  return readers;
}

TEST(Config, EveryShippedFileLoadsUnderEveryReaderThatNeedsItsSections) {
  const std::vector<fs::path> files = shippedConfigFiles();
  ASSERT_GE(files.size(), 20u);
  std::set<std::string> seen;
  for (const fs::path& file : files) {
    try {
      const std::vector<std::string> readers = acceptingReaders(file);
      EXPECT_FALSE(readers.empty()) << file << " holds no section any subcommand reads";
      seen.insert(readers.begin(), readers.end());
    } catch (const InputError& error) {
      ADD_FAILURE() << file << ": " << error.what();
    }
  }
  for (const char* reader : {"path", "catch-point", "solve", "simulate", "sweep", "sweep spec"}) {
    EXPECT_TRUE(seen.count(reader)) << "no shipped file exercises " << reader;
  }
}

std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// One line, naming the file and the key path.
void expectOneLine(const std::string& error, const std::string& fragment) {
  EXPECT_NE(error.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.rfind("bad.yaml: ", 0), 0u) << error;
}

const std::string kScenario = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
const std::string kLoop = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/closed_loop.yaml");

std::string scenarioError(const std::string& text) {
  return errorOf([&] { (void)parseScenario(text, "bad.yaml", CATCHOPT_SOURCE_DIR "/experiments"); });
}

TEST(Config, UnknownKeysAreRefusedAtEveryDepthWithTheirPath) {
  expectOneLine(scenarioError(kScenario + "problme: {}\n"), "bad.yaml: problme: unknown key");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"problem.Nn", 3.0}})), "problem.Nn: unknown key");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"path.s_nw", 0.3}})),
                "path.s_nw: unknown key");
  // A section solve does not use is still checked, down to its leaves.
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"loop.plant.mass_scal", 1.0}})),
                "loop.plant.mass_scal: unknown key");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"ball.positon", 1.0}})), "ball.positon: unknown key");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"sweep.paramters", 1.0}})),
                "sweep.paramters: unknown key");
  // Backend sections are checked by the backend, whichever one runs.
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"nlopt.algorithmm", std::string("slsqp")}})),
                "nlopt.algorithmm: unknown nlopt option");
}

TEST(Config, WrongTypesAreRefusedWithTheirPath) {
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"problem.N", std::string("many")}})),
                "problem.N: expected an integer, got 'many'");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"loop.sample_time", std::string("fast")}})),
                "loop.sample_time: expected a finite number");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"ball.drag", std::string("maybe")}})),
                "ball.drag: expected true or false");
  expectOneLine(scenarioError(kScenario + "loop: 3\n"), "loop: expected a map");
  // Keys of several kinds: a word, a number or a list.
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"problem.b_end", std::string("fre")}})),
                "problem.b_end: expected one of number, free, got 'fre'");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"problem.t_catch", std::string("[1, 2]")}})),
                "problem.t_catch: expected one of number, none, ball, got a list");
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"ipopt.tol", std::string("small")}})), "ipopt.tol");
}

TEST(Config, MissingSectionsAreRefusedNamingWhoNeedsThem) {
  expectOneLine(scenarioError("robot: irb120\nsolver: ipopt\n"), "path: missing section (needed by solve");
  const std::string no_loop = kLoop.substr(0, kLoop.find("\nloop:") + 1);
  expectOneLine(errorOf([&] { (void)parseCatchSimulationConfig(no_loop, "bad.yaml", "."); }),
                "loop: missing section (needed by simulate: path, problem, ball, loop)");
  expectOneLine(errorOf([&] { (void)parseSweepSpec("description: x\n", "bad.yaml"); }),
                "sweep: missing section (needed by sweep");
}

TEST(Config, TheClosedLoopRefusesProblemSettingsItCannotHonour) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, ParameterValue>>{
           {"problem.torque_limits", std::string("holding")},
           {"problem.acceleration_limits", std::string("[1, 1, 1, 1, 1, 1]")},
           {"problem.b_end", std::string("free")},
           {"problem.t_catch", 0.5}}) {
    const std::string text = overrideScenarioText(kLoop, {{key, value}});
    expectOneLine(errorOf([&] { (void)parseCatchSimulationConfig(text, "bad.yaml", "."); }), key + ": simulate");
  }
}

TEST(Config, RobotsByNameYamlOrUrdf) {
  const RobotDescription by_name = resolveRobot("irb120", "");
  EXPECT_EQ(by_name.name, "irb120");
  EXPECT_TRUE(by_name.holding_torque_limits);
  EXPECT_EQ(fs::path(by_name.urdf_path), fs::path(defaultRobotPath()));
  const RobotDescription by_yaml = resolveRobot(defaultRobotDescriptionPath(), "/nonexistent");
  EXPECT_EQ(by_yaml.holding_torque_limits, by_name.holding_torque_limits);
  // A URDF with its robot YAML beside it is that robot, holding set and all.
  const RobotDescription by_urdf = resolveRobot("irb120/irb120.urdf", robotsFolder());
  EXPECT_EQ(by_urdf.holding_torque_limits, by_name.holding_torque_limits);
  EXPECT_TRUE(by_urdf.workspace_sphere);
  // Without one it is bare.
  const fs::path folder = testing::scratchFolder("config_robots");
  fs::copy_file(defaultRobotPath(), folder / "arm.urdf");
  const RobotDescription bare = resolveRobot("arm.urdf", folder.string());
  EXPECT_EQ(bare.name, "arm");
  EXPECT_FALSE(bare.holding_torque_limits);
  EXPECT_FALSE(bare.workspace_sphere);
  // Unknown names list the known robots.
  const std::string unknown = errorOf([] { (void)resolveRobot("irb121", ""); });
  EXPECT_NE(unknown.find("unknown robot 'irb121'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("irb120"), std::string::npos) << unknown;
  expectOneLine(scenarioError(overrideScenarioText(kScenario, {{"robot", std::string("irb121")}})),
                "bad.yaml: robot: unknown robot 'irb121'");
  fs::remove_all(folder);
}

// A scenario, its robot and a sweep over it in one folder tree, read from
// another working directory: every relative path starts at the file naming it.
TEST(Config, RelativePathsStartAtTheFileThatNamesThem) {
  const fs::path folder = testing::scratchFolder("config_relative");
  fs::create_directories(folder / "robots" / "arm");
  fs::create_directories(folder / "study");
  fs::create_directories(folder / "elsewhere");
  fs::copy_file(defaultRobotPath(), folder / "robots" / "arm" / "arm.urdf");
  std::ofstream(folder / "robots" / "arm" / "arm.yaml")
      << "name: arm\nurdf: arm.urdf\nholding_torque_limits: [20, 42.5, 17.6, 3, 3.4, 1.26]\n";
  std::ofstream(folder / "study" / "scenario.yaml")
      << overrideScenarioText(kScenario, {{"robot", std::string("../robots/arm/arm.yaml")},
                                          {"problem.torque_limits", std::string("holding")}});
  std::ofstream(folder / "study" / "sweep.yaml") << "sweep:\n  scenario: scenario.yaml\n  parameters:\n    N: [10, 20]\n";
  std::ofstream(folder / "study" / "own.yaml") << "robot: ../robots/arm/arm.urdf\n"
                                               << kScenario.substr(kScenario.find("\npath:"))
                                               << "sweep:\n  parameters:\n    N: [10]\n";
  const fs::path cwd = fs::current_path();
  fs::current_path(folder / "elsewhere");
  const Scenario scenario = loadScenario("../study/scenario.yaml");
  EXPECT_EQ(scenario.robot.name, "arm");
  EXPECT_EQ(scenario.settings.tau_max[1], 42.5);
  const SweepSpec spec = loadSweepSpec("../study/sweep.yaml");
  EXPECT_EQ(fs::weakly_canonical(spec.scenario_path), fs::weakly_canonical(folder / "study" / "scenario.yaml"));
  const Scenario cell = cellScenario(readTextFile(spec.scenario_path), spec, spec.cells()[1].values);
  EXPECT_EQ(cell.robot.name, "arm");
  EXPECT_EQ(cell.settings.num_points, 20);
  // A sweep without scenario: sweeps its own file; a URDF finds its YAML beside it.
  const SweepSpec own = loadSweepSpec("../study/own.yaml");
  EXPECT_EQ(own.scenario_path, "../study/own.yaml");
  EXPECT_TRUE(loadScenario(own.scenario_path).robot.holding_torque_limits);
  fs::current_path(cwd);
  fs::remove_all(folder);
}

TEST(Config, TheDocsKeyTableIsTheSchemas) {
  const std::string docs = readTextFile(CATCHOPT_SOURCE_DIR "/docs/experiments.md");
  const std::size_t begin = docs.find(kConfigTableBegin);
  const std::size_t end = docs.find(kConfigTableEnd);
  ASSERT_NE(begin, std::string::npos) << "docs/experiments.md lacks " << kConfigTableBegin;
  ASSERT_NE(end, std::string::npos) << "docs/experiments.md lacks " << kConfigTableEnd;
  const std::size_t table = begin + std::string(kConfigTableBegin).size() + 1;
  EXPECT_EQ(docs.substr(table, end - table), configKeysMarkdown())
      << "regenerate the table with `catchopt config-keys --markdown`";
}

TEST(Config, EveryRowIsWellFormed) {
  std::set<std::string> paths;
  for (const ConfigKey& key : allConfigKeys()) {
    EXPECT_TRUE(paths.insert(key.path).second) << "twice: " << key.path;
    EXPECT_FALSE(key.type.empty()) << key.path;
    EXPECT_FALSE(key.default_value.empty()) << key.path;
    EXPECT_FALSE(key.meaning.empty()) << key.path;
    // A nested key's parent is a map row.
    const std::size_t dot = key.path.rfind('.');
    if (dot == std::string::npos) continue;
    bool parent_is_map = false;
    for (const ConfigKey& parent : allConfigKeys()) {
      parent_is_map = parent_is_map || (parent.path == key.path.substr(0, dot) && parent.type == "map");
    }
    EXPECT_TRUE(parent_is_map) << key.path;
  }
}

}  // namespace
}  // namespace catchopt::experiments
