// Stored profiles (sweep `store: profiles`): the arrays come back bit for
// bit through every path they travel (the worker's JSON answer, the
// database blob raw or zlib-compressed, merge, export's text).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/cell_profiles.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/sweep_merge.hpp"
#include "catchopt/experiments/sweep_runner.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

// Bitwise equality: == would call -0.0 and 0.0 equal.
bool sameBits(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::bit_cast<std::uint64_t>(x[k]) != std::bit_cast<std::uint64_t>(y[k])) return false;
  }
  return true;
}

// Awkward doubles: subnormal, extremes, negative zero, values with 17
// significant digits, and random ones; small arrays are stored raw, large
// ones compressed.
std::vector<ProfileArray> awkwardArrays(int seed, int n) {
  std::mt19937_64 random(static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  ProfileArray small{"a", 1, 4, {std::numeric_limits<double>::denorm_min(), -0.0, 0.1 + 0.2, 1.0 / 3.0}};
  ProfileArray grid{"b", 1, n, {}};
  for (int k = 0; k < n; ++k) grid.values.push_back(2.5 + 0.01 * k);  // smooth: compresses
  ProfileArray noisy{"tau", 6, n, {}};
  for (int k = 0; k < 6 * n; ++k) noisy.values.push_back(uniform(random));
  noisy.values[0] = std::numeric_limits<double>::max();
  noisy.values[1] = std::numeric_limits<double>::lowest();
  noisy.values[2] = std::numeric_limits<double>::min();
  return {small, grid, noisy};
}

TEST(CellProfiles, EncodingRoundTripsBitForBitAndCompressesWhatItCan) {
  for (const ProfileArray& array : awkwardArrays(1, 500)) {
    std::string encoding;
    const std::string blob = encodeProfile(array, &encoding);
    EXPECT_TRUE(sameBits(decodeProfile(blob, encoding, array.rows * array.cols), array.values)) << array.name;
    if (array.name == "a") {
      EXPECT_EQ(encoding, "f64le");
    }
    if (array.name == "b") {
      EXPECT_EQ(encoding, "zlib-f64le");
      EXPECT_LT(blob.size(), array.values.size() * sizeof(double));
    }
  }
  std::string encoding;
  const std::string blob = encodeProfile(awkwardArrays(1, 500)[1], &encoding);
  EXPECT_THROW(decodeProfile(blob.substr(0, blob.size() / 2), encoding, 500), InputError);
  EXPECT_THROW(decodeProfile(blob, encoding, 499), InputError);
  EXPECT_THROW(decodeProfile(std::string(16, '\0'), "f64le", 3), InputError);
  EXPECT_THROW(decodeProfile(blob, "lz4", 500), InputError);
}

TEST(CellProfiles, TheWorkersJsonAnswerCarriesThemExactly) {
  const auto arrays = awkwardArrays(2, 50);
  const auto text = profilesToJson(arrays).dump();
  const auto back = profilesFromJson(nlohmann::json::parse(text));
  ASSERT_EQ(back.size(), arrays.size());
  for (std::size_t k = 0; k < arrays.size(); ++k) {
    const auto& original = arrays[k];
    const auto found = std::find_if(back.begin(), back.end(), [&](const auto& a) { return a.name == original.name; });
    ASSERT_NE(found, back.end());
    EXPECT_EQ(found->rows, original.rows);
    EXPECT_EQ(found->cols, original.cols);
    EXPECT_TRUE(sameBits(found->values, original.values)) << original.name;
  }
  EXPECT_THROW(profilesFromJson(nlohmann::json::parse(R"({"b": {"rows": 1, "cols": 3, "values": [1, 2]}})")),
               InputError);
  EXPECT_THROW(profilesFromJson(nlohmann::json::parse(R"({"b": [1, 2]})")), InputError);
}

// A runner that answers with profiles, as the sweep command's does.
std::string resultWithProfiles(const Cell& cell) {
  auto result = nlohmann::json::parse(testing::syntheticResult(cell));
  result["profiles"] = profilesToJson(awkwardArrays(static_cast<int>(testing::numberOf(cell, "a") * 10 +
                                                                     testing::numberOf(cell, "b")),
                                                    50));
  return result.dump();
}

TEST(CellProfiles, ASweepStoresThemBesideTheCellAndMergeAndExportKeepThemExact) {
  const auto folder = testing::scratchFolder("profiles");
  const SweepSpec spec = testing::syntheticSpec(3, 2);
  SweepOptions options;
  options.jobs = 2;
  options.progress = ProgressMode::kNone;
  std::vector<std::string> shards;
  for (int i = 1; i <= 2; ++i) {
    options.out_dir = (folder / ("shard" + std::to_string(i))).string();
    options.shard = {i, 2};
    runSweep(spec, options, resultWithProfiles);
    shards.push_back(options.out_dir);
  }
  mergeShards(shards, (folder / "merged").string(), false);
  const ResultStore store((folder / "merged" / "results.sqlite").string(), StoreMode::kReadOnly);
  const auto records = store.all();
  ASSERT_EQ(records.size(), 6u);
  const auto exported = nlohmann::json::parse(profilesJson(store, records));
  ASSERT_EQ(exported.size(), 6u);
  std::istringstream csv(profilesCsv(store, records));
  std::string line;
  std::getline(csv, line);  // header
  const std::vector<Cell> cells = spec.cells();
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Cell& cell = cells[static_cast<std::size_t>(records[k].index)];
    const auto expected = awkwardArrays(static_cast<int>(testing::numberOf(cell, "a") * 10 + testing::numberOf(cell, "b")), 50);
    // The result text every query reads holds no arrays.
    EXPECT_EQ(records[k].result_json.find("profiles"), std::string::npos);
    const auto stored = store.profiles(records[k].key);
    ASSERT_EQ(stored.size(), 3u);  // name order: a, b, tau
    for (std::size_t j = 0; j < stored.size(); ++j) {
      EXPECT_EQ(stored[j].name, expected[j].name);
      EXPECT_TRUE(sameBits(stored[j].values, expected[j].values)) << stored[j].name;
      // Export JSON and CSV read back to the same doubles.
      const auto& values = exported[k]["profiles"][expected[j].name]["values"];
      std::vector<double> from_json;
      for (const auto& v : values) from_json.push_back(v.get<double>());
      EXPECT_TRUE(sameBits(from_json, expected[j].values)) << "json " << expected[j].name;
      ASSERT_TRUE(std::getline(csv, line));
      std::istringstream fields(line);
      std::string field;
      for (int skip = 0; skip < 5; ++skip) std::getline(fields, field, ',');
      std::vector<double> from_csv;
      while (std::getline(fields, field, ',')) from_csv.push_back(std::strtod(field.c_str(), nullptr));
      EXPECT_TRUE(sameBits(from_csv, expected[j].values)) << "csv " << expected[j].name;
    }
  }
  EXPECT_GT(store.profileBytes(), 0);
}

TEST(CellProfiles, PruneDeletesTheProfilesOfStaleCells) {
  const auto folder = testing::scratchFolder("profiles_prune");
  SweepOptions options;
  options.jobs = 1;
  options.progress = ProgressMode::kNone;
  options.out_dir = folder.string();
  runSweep(testing::syntheticSpec(3, 2), options, resultWithProfiles);
  options.resume = true;
  options.prune = true;
  EXPECT_EQ(runSweep(testing::syntheticSpec(2, 2), options, resultWithProfiles).pruned, 2);
  const ResultStore store((folder / "results.sqlite").string(), StoreMode::kReadOnly);
  long long arrays = 0;
  for (const auto& record : store.all(true)) arrays += static_cast<long long>(store.profiles(record.key).size());
  EXPECT_EQ(arrays, 4 * 3);
}

TEST(CellProfiles, TheSweepKeyStoreIsCheckedAndDocumented) {
  const auto spec = parseSweepSpec("sweep:\n  scenario: x.yaml\n  parameters:\n    N: [10]\n  store: trajectory\n"
                                   "  sample_rate: 250\n", "/tmp/s.yaml");
  EXPECT_EQ(spec.store, StoreLevel::kTrajectory);
  EXPECT_EQ(spec.sample_rate, 250.0);
  EXPECT_EQ(parseSweepSpec("sweep:\n  parameters:\n    N: [10]\n", "/tmp/s.yaml").store, StoreLevel::kSummary);
  EXPECT_THROW(parseSweepSpec("sweep:\n  parameters:\n    N: [10]\n  store: everything\n", "/tmp/s.yaml"), InputError);
  EXPECT_THROW(parseSweepSpec("sweep:\n  parameters:\n    N: [10]\n  store: profiles\n  sample_rate: 10\n", "/tmp/s.yaml"),
               InputError);
  const auto& keys = sweepConfigKeys();
  EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [](const ConfigKey& key) { return key.path == "sweep.store"; }));
}

}  // namespace
}  // namespace catchopt::experiments
