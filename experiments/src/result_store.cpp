#include "catchopt/experiments/result_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {

constexpr const char* kSchemaVersion = "1";

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw InputError(std::string("results database: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& text) { sqlite3_bind_text(statement_, i, text.c_str(), -1, SQLITE_TRANSIENT); }
  void bind(int i, double value) { sqlite3_bind_double(statement_, i, value); }
  void bindInt(int i, long long value) { sqlite3_bind_int64(statement_, i, value); }
  void bindNull(int i) { sqlite3_bind_null(statement_, i); }
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw InputError(std::string("results database: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(statement_, column);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  long long integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }
  bool isNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

void execute(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw InputError("results database: " + message);
  }
}

// Looks a figure up in the result first, then in the cell's parameters.
const nlohmann::json* lookup(const nlohmann::json& result, const nlohmann::json& parameters, const std::string& name) {
  if (result.is_object() && result.contains(name)) return &result[name];
  if (parameters.is_object() && parameters.contains(name)) return &parameters[name];
  return nullptr;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

const std::vector<std::string>& resultColumns() {
  static const std::vector<std::string> columns = {
      "solver",      "objective",  "N",      "b_init",          "b_end",     "t_catch",  "solver_status",
      "objective_value", "duration_s", "energy", "iterations", "solve_ms", "setup_ms", "max_torque_violation",
      "max_relative_torque_violation", "min_b", "oracle_feasible", "oracle_min_duration_s",
      "oracle_b_init_lower", "oracle_b_init_upper", "discretization", "max_torque_violation_dense"};
  return columns;
}

struct ResultStore::Impl {
  sqlite3* db = nullptr;
  std::string path;
  ~Impl() { sqlite3_close(db); }
};

ResultStore::ResultStore(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  if (sqlite3_open(path.c_str(), &impl_->db) != SQLITE_OK) {
    throw InputError(path + ": cannot open results database: " + sqlite3_errmsg(impl_->db));
  }
  sqlite3_busy_timeout(impl_->db, 10'000);
  try {
    // WAL keeps readers (a plot script) from blocking the sweep; synchronous
    // NORMAL in WAL mode still survives a killed process (only a power loss
    // can drop the last transactions).
    execute(impl_->db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    std::string sql = "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT);"
                      "CREATE TABLE IF NOT EXISTS cells(cell_key TEXT PRIMARY KEY, cell_index INTEGER NOT NULL,"
                      " parameters TEXT NOT NULL, status TEXT NOT NULL, result TEXT NOT NULL";
    for (const auto& column : resultColumns()) sql += ", \"" + column + "\"";
    sql += ", git_revision TEXT, host TEXT, worker_ms REAL, finished_at TEXT);";
    execute(impl_->db, sql);
    // A database written before a figure got its column gains the column
    // (empty for the old rows), so old sweeps still resume and merge.
    std::set<std::string> present;
    Statement columns(impl_->db, "PRAGMA table_info(cells)");
    while (columns.step()) present.insert(columns.text(1));
    for (const auto& column : resultColumns()) {
      if (!present.count(column)) execute(impl_->db, "ALTER TABLE cells ADD COLUMN \"" + column + "\"");
    }
  } catch (const InputError& error) {
    throw InputError(path + ": not a catchopt results database (" + error.what() + ")");
  }
  const auto version = meta("schema_version");
  if (!version) {
    setMeta("schema_version", kSchemaVersion);
  } else if (*version != kSchemaVersion) {
    throw InputError(path + ": results database schema " + *version + ", this program writes " + kSchemaVersion);
  }
}

ResultStore::~ResultStore() = default;

std::optional<std::string> ResultStore::meta(const std::string& key) const {
  Statement query(impl_->db, "SELECT value FROM meta WHERE key = ?");
  query.bind(1, key);
  if (!query.step()) return std::nullopt;
  return query.text(0);
}

void ResultStore::setMeta(const std::string& key, const std::string& value) {
  Statement update(impl_->db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  update.bind(1, key);
  update.bind(2, value);
  update.step();
}

std::set<std::string> ResultStore::storedKeys() const {
  std::set<std::string> keys;
  Statement query(impl_->db, "SELECT cell_key FROM cells");
  while (query.step()) keys.insert(query.text(0));
  return keys;
}

long long ResultStore::count() const {
  Statement query(impl_->db, "SELECT COUNT(*) FROM cells");
  query.step();
  return query.integer(0);
}

void ResultStore::insert(const CellRecord& record) {
  const nlohmann::json result = nlohmann::json::parse(record.result_json, nullptr, false);
  const nlohmann::json parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
  std::string sql = "INSERT OR IGNORE INTO cells(cell_key, cell_index, parameters, status, result";
  std::string placeholders = "?, ?, ?, ?, ?";
  for (const auto& column : resultColumns()) {
    sql += ", \"" + column + "\"";
    placeholders += ", ?";
  }
  sql += ", git_revision, host, worker_ms, finished_at) VALUES(" + placeholders + ", ?, ?, ?, ?)";
  Statement insert(impl_->db, sql);
  int i = 1;
  insert.bind(i++, record.key);
  insert.bindInt(i++, record.index);
  insert.bind(i++, record.parameters_json);
  insert.bind(i++, record.status);
  insert.bind(i++, record.result_json);
  for (const auto& column : resultColumns()) {
    const nlohmann::json* value = lookup(result, parameters, column);
    if (value == nullptr || value->is_null()) {
      insert.bindNull(i++);
    } else if (value->is_boolean()) {
      insert.bindInt(i++, value->get<bool>() ? 1 : 0);
    } else if (value->is_number()) {
      insert.bind(i++, value->get<double>());
    } else if (value->is_string()) {
      insert.bind(i++, value->get<std::string>());
    } else {
      insert.bind(i++, value->dump());
    }
  }
  insert.bind(i++, record.git_revision);
  insert.bind(i++, record.host);
  insert.bind(i++, record.worker_ms);
  insert.bind(i++, record.finished_at);
  execute(impl_->db, "BEGIN IMMEDIATE");
  try {
    insert.step();
    execute(impl_->db, "COMMIT");
  } catch (...) {
    execute(impl_->db, "ROLLBACK");
    throw;
  }
}

std::vector<CellRecord> ResultStore::all() const {
  std::vector<CellRecord> records;
  Statement query(impl_->db,
                  "SELECT cell_key, cell_index, parameters, status, result, git_revision, host, worker_ms, finished_at"
                  " FROM cells ORDER BY cell_index");
  while (query.step()) {
    CellRecord record;
    record.key = query.text(0);
    record.index = static_cast<int>(query.integer(1));
    record.parameters_json = query.text(2);
    record.status = query.text(3);
    record.result_json = query.text(4);
    record.git_revision = query.text(5);
    record.host = query.text(6);
    record.worker_ms = query.real(7);
    record.finished_at = query.text(8);
    records.push_back(std::move(record));
  }
  return records;
}

void ResultStore::exportCsv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write");
  // Parameter names: the union over cells, in first-seen order.
  std::vector<std::string> parameter_names;
  const std::vector<CellRecord> records = all();
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    if (!parameters.is_object()) continue;
    for (const auto& item : parameters.items()) {
      if (std::find(parameter_names.begin(), parameter_names.end(), item.key()) == parameter_names.end()) {
        parameter_names.push_back(item.key());
      }
    }
  }
  out << "cell_index,status";
  for (const auto& name : parameter_names) out << ",param_" << name;
  for (const auto& column : resultColumns()) out << ',' << column;
  out << ",worker_ms,git_revision,host\n";
  out.precision(12);
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    const auto result = nlohmann::json::parse(record.result_json, nullptr, false);
    out << record.index << ',' << record.status;
    auto field = [&](const nlohmann::json* value) {
      out << ',';
      if (value == nullptr || value->is_null()) return;
      if (value->is_string()) {
        out << csvField(value->get<std::string>());
      } else if (value->is_number()) {
        out << value->get<double>();
      } else {
        out << csvField(value->dump());
      }
    };
    for (const auto& name : parameter_names) {
      field(parameters.is_object() && parameters.contains(name) ? &parameters[name] : nullptr);
    }
    for (const auto& column : resultColumns()) field(lookup(result, parameters, column));
    out << ',' << record.worker_ms << ',' << csvField(record.git_revision) << ',' << csvField(record.host) << '\n';
  }
}

long long ResultStore::mergeFrom(const std::string& other_path) {
  ResultStore other(other_path);
  const auto mine = meta("spec_hash");
  const auto theirs = other.meta("spec_hash");
  if (mine && theirs && *mine != *theirs) {
    throw InputError(other_path + ": made from a different experiment file (spec hash " + *theirs + ", here " + *mine +
                     ")");
  }
  if (!mine && theirs) {
    for (const char* key : {"spec_hash", "spec_path", "spec_text", "scenario_path"}) {
      if (auto value = other.meta(key)) setMeta(key, *value);
    }
  }
  const std::set<std::string> present = storedKeys();
  long long added = 0;
  for (const auto& record : other.all()) {
    if (present.count(record.key)) continue;
    insert(record);
    ++added;
  }
  return added;
}

}  // namespace catchopt::experiments
