#include <gtest/gtest.h>

#include <set>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {
namespace {

SweepSpec parse(const std::string& body) { return parseSweepSpec(body, "/tmp/exp/spec.yaml"); }

TEST(SweepSpec, ProductVariesLastParameterFastest) {
  const SweepSpec spec = parse(
      "sweep:\n  scenario: base.yaml\n  parameters:\n    solver: [ipopt, nlopt]\n    N: {range: [10, 30, 10]}\n");
  EXPECT_EQ(spec.scenario_path, "/tmp/exp/base.yaml");
  ASSERT_EQ(spec.cellCount(), 6);
  const auto cells = spec.cells();
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].key(), "N=10;solver=ipopt");
  EXPECT_EQ(cells[1].key(), "N=20;solver=ipopt");
  EXPECT_EQ(cells[3].key(), "N=10;solver=nlopt");
  EXPECT_EQ(cells[5].toJson(), R"({"solver":"nlopt","N":30})");
  std::set<std::string> keys;
  for (const auto& cell : cells) keys.insert(cell.key());
  EXPECT_EQ(keys.size(), cells.size());
}

TEST(SweepSpec, GeneratorsProduceTheStatedValues) {
  const SweepSpec spec = parse(
      "sweep:\n  scenario: b.yaml\n  parameters:\n    b_init: {logspace: [1e-6, 1e2, 9]}\n"
      "    t: {linspace: [0.5, 1.0, 3]}\n");
  const auto& log_values = spec.parameters[0].values;
  ASSERT_EQ(log_values.size(), 9u);
  EXPECT_NEAR(std::get<double>(log_values.front()), 1e-6, 1e-20);
  EXPECT_NEAR(std::get<double>(log_values[1]), 1e-5, 1e-18);
  EXPECT_NEAR(std::get<double>(log_values.back()), 1e2, 1e-12);
  const auto& lin = spec.parameters[1].values;
  ASSERT_EQ(lin.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<double>(lin[1]), 0.75);
}

TEST(SweepSpec, ExcludeDropsMatchingCellsAndRenumbers) {
  const SweepSpec spec = parse("sweep:\n  scenario: b.yaml\n  parameters:\n    solver: [ipopt, reachability]\n"
                               "    objective: [time, energy]\n    N: [10, 20]\n  exclude:\n"
                               "    - {solver: reachability, objective: energy}\n");
  const auto cells = spec.cells();
  ASSERT_EQ(cells.size(), 6u);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(cells[k].index, static_cast<int>(k));
    EXPECT_FALSE(cells[k].key().find("objective=energy") != std::string::npos &&
                 cells[k].key().find("solver=reachability") != std::string::npos);
  }
  EXPECT_THROW(parse("sweep:\n  scenario: b.yaml\n  parameters:\n    N: [1]\n  exclude:\n    - {M: 1}\n"),
               InputError);
}

TEST(SweepSpec, ZipPairsElements) {
  const SweepSpec spec = parse("sweep:\n  scenario: b.yaml\n  combine: zip\n  parameters:\n    N: [10, 20]\n"
                               "    b_init: [1, 2]\n");
  ASSERT_EQ(spec.cellCount(), 2);
  EXPECT_EQ(spec.cells()[1].key(), "N=20;b_init=2");
}

TEST(SweepSpec, RefusesMalformedSpecsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    N: []\n", "parameters.N: empty list"},
      {"sweep:\n  scenario: b.yaml\n  parameters: {}\n", "no parameters"},
      {"sweep:\n  scenario: b.yaml\n  parametrs:\n    N: [1]\n", "sweep.parametrs: unknown key"},
      {"sweep:\n  scenario: b.yaml\n  combine: zip\n  parameters:\n    N: [1, 2]\n    b: [1]\n", "one length"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    N: {range: [10, 1, 1]}\n", "step"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    N: {range: [1, 10, 0]}\n", "step"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    b: {logspace: [0, 1, 3]}\n", "logspace needs"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    b: {linspace: [0, 1, 2.5]}\n", "whole number"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    b: {spiral: [0, 1, 2]}\n", "unknown generator"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    b: [.nan]\n", "finite"},
      {"description: no sweep here\n", "sweep: missing section (needed by sweep"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    N: [1]\nloop: {sample_tme: 1}\n", "loop.sample_tme: unknown key"},
      {"sweep: [1, 2\n", "malformed YAML"},
      {"sweep:\n  scenario: b.yaml\n  parameters:\n    N: {range: [1, 1e9, 1]}\n", "too many"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      parse(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << "message is not one line";
    }
  }
}

TEST(SweepSpec, ShardsCoverEveryCellExactlyOnce) {
  const SweepSpec spec = parse("sweep:\n  scenario: b.yaml\n  parameters:\n    a: {range: [1, 17, 1]}\n"
                               "    b: [x, y, z]\n");
  for (int n : {1, 2, 5, 51, 60}) {
    std::vector<int> hits(static_cast<std::size_t>(spec.cellCount()), 0);
    for (int i = 1; i <= n; ++i) {
      const Shard shard{i, n};
      for (const auto& cell : spec.cells()) {
        if (shard.contains(cell)) ++hits[static_cast<std::size_t>(cell.index)];
      }
    }
    for (int h : hits) EXPECT_EQ(h, 1) << "n = " << n;
  }
}

TEST(SweepSpec, ParsesAndRefusesShards) {
  const Shard shard = parseShard("3/8");
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 8);
  for (const char* bad : {"0/4", "5/4", "1/0", "a/b", "3", "1/2x", "-1/2"}) {
    EXPECT_THROW(parseShard(bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace catchopt::experiments
