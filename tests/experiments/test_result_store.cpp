#include <gtest/gtest.h>

#include <sqlite3.h>

#include <fstream>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/test_support/sweep_fixtures.hpp"

namespace catchopt::experiments {
namespace {

CellRecord makeRecord(const Cell& cell) {
  CellRecord record;
  record.key = cellKeyOf(parameterCellInputs(cell));
  record.label = cell.key();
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
  EXPECT_EQ(records[5].label, spec.cells()[5].key());
  EXPECT_EQ(records[5].key.size(), 64u);  // SHA-256, hex
  reopened.exportCsv((folder / "r.csv").string());
  std::ifstream csv(folder / "r.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_NE(header.find("param_a,param_b"), std::string::npos) << header;
  EXPECT_NE(header.find("objective_value"), std::string::npos);
  EXPECT_NE(first.find("1001"), std::string::npos) << first;  // a = 1, b = 1
}

TEST(ResultStore, ADatabaseOfTheOldSchemaIsRefusedInOneLine) {
  const auto folder = testing::scratchFolder("migrate");
  const std::string path = (folder / "r.sqlite").string();
  {
    // The cells table as schema 1 wrote it: keyed by parameter text.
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
  for (const StoreMode mode : {StoreMode::kReadOnly, StoreMode::kReadWrite}) {
    try {
      ResultStore store(path, mode);
      FAIL() << "schema 1 accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("schema 1"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(ResultStore, ACorruptedDatabaseIsRefusedInOneLine) {
  const auto folder = testing::scratchFolder("corrupt");
  const std::string path = (folder / "r.sqlite").string();
  {
    ResultStore store(path);
    for (const auto& cell : testing::syntheticSpec(20, 5).cells()) store.insert(makeRecord(cell));
    store.checkpoint();
  }
  {
    // Overwrite the middle of the file: the schema page survives, the data does not.
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(100);
    const std::string junk(8000, '\x5a');
    file.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  try {
    ResultStore store(path, StoreMode::kReadOnly);
    store.all();
    FAIL() << "a corrupted database was read";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("r.sqlite"), std::string::npos) << message;
  }
}

TEST(ResultStore, RefusesAFileThatIsNotADatabase) {
  const auto folder = testing::scratchFolder("notdb");
  std::ofstream(folder / "x.sqlite") << "this is not sqlite, just text long enough to have a header.............";
  EXPECT_THROW(ResultStore((folder / "x.sqlite").string()), InputError);
}

}  // namespace
}  // namespace catchopt::experiments
