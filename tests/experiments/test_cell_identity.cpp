#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

namespace fs = std::filesystem;

// text with every occurrence of from replaced by to.
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A copy of the IRB 120 (its YAML and URDF) and a base scenario naming it,
// in a scratch folder, so the test can edit every input of a cell.
struct SweepFolder {
  fs::path folder;
  std::string scenario, urdf;
  explicit SweepFolder(const std::string& name) : folder(testing::scratchFolder(name)) {
    fs::copy(CATCHOPT_SOURCE_DIR "/robots/irb120", folder / "irb120");
    scenario = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
    scenario = replaceAll(scenario, "robot: irb120 ", "robot: irb120/irb120.yaml ");
    urdf = readTextFile((folder / "irb120" / "irb120.urdf").string());
    writeFile(folder / "base.yaml", scenario);
  }
  std::vector<std::string> keys(const std::string& sweep_text) const {
    writeFile(folder / "sweep.yaml", sweep_text);
    const SweepSpec spec = loadSweepSpec((folder / "sweep.yaml").string());
    const std::string base = readTextFile(spec.scenario_path);
    return cellKeys(spec.cells(), [&](const Cell& cell) { return scenarioCellInputs(base, spec, cell); });
  }
};

const char* kSweep = "sweep:\n  scenario: base.yaml\n  parameters:\n    solver: [ipopt, reachability]\n    N: [20, 30]\n";

TEST(CellIdentity, IsTheSha256OfTheBytes) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-2
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(CellIdentity, CommentsAndFormattingChangeNoKey) {
  SweepFolder f("identity_comment");
  const auto before = f.keys(kSweep);
  const auto commented =
      f.keys(std::string("# a comment\ndescription: reworded\n") + kSweep + "  # trailing comment\n");
  EXPECT_EQ(before, commented);
  writeFile(f.folder / "base.yaml", "# new header comment\n" + f.scenario + "\n\n# end\n");
  EXPECT_EQ(before, f.keys(kSweep));
}

TEST(CellIdentity, AChangedBaseScenarioOrUrdfGivesNewKeys) {
  SweepFolder f("identity_inputs");
  const auto before = f.keys(kSweep);
  ASSERT_EQ(before.size(), 4u);
  writeFile(f.folder / "base.yaml", replaceAll(f.scenario, "b_init: 2.5 ", "b_init: 2.0 "));
  const auto edited_scenario = f.keys(kSweep);
  writeFile(f.folder / "base.yaml", f.scenario);
  EXPECT_EQ(f.keys(kSweep), before);
  // One effort limit of the URDF, 6.3 -> 6: the same file names, new inputs.
  const std::string weaker = replaceAll(f.urdf, "effort=\"6.3\"", "effort=\"6\"");
  ASSERT_NE(weaker, f.urdf);
  writeFile(f.folder / "irb120" / "irb120.urdf", weaker);
  const auto edited_urdf = f.keys(kSweep);
  for (std::size_t k = 0; k < before.size(); ++k) {
    EXPECT_NE(edited_scenario[k], before[k]);
    EXPECT_NE(edited_urdf[k], before[k]);
    EXPECT_NE(edited_urdf[k], edited_scenario[k]);
  }
}

TEST(CellIdentity, ResumeAfterAnEditRunsEveryCellAgainAndMixesNoRows) {
  SweepFolder f("identity_resume");
  writeFile(f.folder / "sweep.yaml", kSweep);
  auto run = [&](bool resume) {
    const SweepSpec spec = loadSweepSpec((f.folder / "sweep.yaml").string());
    const std::string base = readTextFile(spec.scenario_path);
    SweepOptions options;
    options.out_dir = (f.folder / "out").string();
    options.jobs = 1;
    options.resume = resume;
    options.progress = ProgressMode::kNone;
    return runSweep(
        spec, options, [](const Cell&) { return std::string(R"({"status":"optimal"})"); },
        [&](const Cell& cell) { return scenarioCellInputs(base, spec, cell); });
  };
  EXPECT_EQ(run(false).ran, 4);
  writeFile(f.folder / "base.yaml", replaceAll(f.scenario, "b_init: 2.5 ", "b_init: 2.0 "));
  const auto after = run(true);
  EXPECT_EQ(after.ran, 4);
  EXPECT_EQ(after.skipped, 0);
  EXPECT_EQ(after.stale, 4);
  const ResultStore store((f.folder / "out" / "results.sqlite").string(), StoreMode::kReadOnly);
  EXPECT_EQ(store.all().size(), 4u);  // only the cells of the edited inputs are current
}

}  // namespace
}  // namespace catchopt::experiments
