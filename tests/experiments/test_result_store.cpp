#include <gtest/gtest.h>

#include <sqlite3.h>

#include <fstream>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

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

TEST(ResultStore, ADatabaseFromBeforeAColumnExistedGainsItAndTakesNewCells) {
  const auto folder = testing::scratchFolder("migrate");
  const std::string path = (folder / "r.sqlite").string();
  {
    // The cells table as an older version wrote it: fewer figure columns.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const char* sql =
        "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
        "INSERT INTO meta VALUES('schema_version', '1');"
        "CREATE TABLE cells(cell_key TEXT PRIMARY KEY, cell_index INTEGER NOT NULL, parameters TEXT NOT NULL,"
        " status TEXT NOT NULL, result TEXT NOT NULL, solver, objective_value, git_revision TEXT, host TEXT,"
        " worker_ms REAL, finished_at TEXT);"
        "INSERT INTO cells VALUES('a=0', 0, '{}', 'optimal', '{}', 'ipopt', 1.0, 'r', 'h', 1.0, 't');";
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  ResultStore store(path);
  const SweepSpec spec = testing::syntheticSpec(2, 2);
  store.insert(makeRecord(spec.cells()[1]));
  EXPECT_EQ(store.count(), 2);
  store.exportCsv((folder / "r.csv").string());
  std::ifstream csv(folder / "r.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("min_b"), std::string::npos);
}

TEST(ResultStore, RefusesAFileThatIsNotADatabase) {
  const auto folder = testing::scratchFolder("notdb");
  std::ofstream(folder / "x.sqlite") << "this is not sqlite, just text long enough to have a header.............";
  EXPECT_THROW(ResultStore((folder / "x.sqlite").string()), InputError);
}

}  // namespace
}  // namespace catchopt::experiments
