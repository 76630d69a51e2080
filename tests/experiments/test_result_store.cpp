#include <gtest/gtest.h>

#include <fstream>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "test_support.hpp"

namespace catchopt::experiments {
namespace {

CellRecord makeRecord(const Cell& cell) {
  CellRecord record;
  record.key = cell.key();
  record.index = cell.index;
  record.parameters_json = cell.toJson();
  record.result_json = testing::syntheticResult(cell);
  record.status = record.result_json.find("optimal") != std::string::npos ? "optimal" : "infeasible";
  record.git_revision = std::string{"abc"};
  record.host = std::string{"test-host"};
  record.finished_at = std::string{"2026-01-01T00:00:00Z"};
  return record;
}

TEST(ResultStore, StoresCellsAndExtractsFigures) {
  const auto folder = testing::scratchFolder("store");
  const SweepSpec spec = testing::syntheticSpec(3, 2);
  {
    ResultStore store((folder / "r.sqlite").string());
    for (const auto& cell : spec.cells()) store.insert(makeRecord(cell));
    store.insert(makeRecord(spec.cells()[0]));  // a repeated key is ignored
    EXPECT_EQ(store.count(), 6);
  }
  ResultStore reopened((folder / "r.sqlite").string());
  const auto records = reopened.all();
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[5].key, spec.cells()[5].key());
  reopened.exportCsv((folder / "r.csv").string());
  std::ifstream csv(folder / "r.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_NE(header.find("param_a,param_b"), std::string::npos) << header;
  EXPECT_NE(header.find("objective_value"), std::string::npos);
  EXPECT_NE(first.find("1001"), std::string::npos) << first;  // a = 1, b = 1
}

TEST(ResultStore, MergeJoinsDisjointDatabasesAndRefusesForeignSpecs) {
  const auto folder = testing::scratchFolder("merge");
  const SweepSpec spec = testing::syntheticSpec(4, 3);
  const auto cells = spec.cells();
  {
    ResultStore a((folder / "a.sqlite").string()), b((folder / "b.sqlite").string());
    a.setMeta("spec_hash", spec.specHash());
    b.setMeta("spec_hash", spec.specHash());
    for (const auto& cell : cells) (cell.index % 2 == 0 ? a : b).insert(makeRecord(cell));
  }
  ResultStore merged((folder / "m.sqlite").string());
  EXPECT_EQ(merged.mergeFrom((folder / "a.sqlite").string()), 6);
  EXPECT_EQ(merged.mergeFrom((folder / "b.sqlite").string()), 6);
  EXPECT_EQ(merged.mergeFrom((folder / "b.sqlite").string()), 0);
  EXPECT_EQ(merged.count(), static_cast<long long>(cells.size()));
  {
    ResultStore foreign((folder / "f.sqlite").string());
    foreign.setMeta("spec_hash", "0000");
  }
  EXPECT_THROW(merged.mergeFrom((folder / "f.sqlite").string()), InputError);
}

TEST(ResultStore, RefusesAFileThatIsNotADatabase) {
  const auto folder = testing::scratchFolder("notdb");
  std::ofstream(folder / "x.sqlite") << "this is not sqlite, just text long enough to have a header.............";
  EXPECT_THROW(ResultStore((folder / "x.sqlite").string()), InputError);
}

}  // namespace
}  // namespace catchopt::experiments
