#include "catchopt/experiments/result_store.hpp"

#include <sqlite3.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <sstream>
#include <nlohmann/json.hpp>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {

constexpr const char* kSchemaVersion = "2";

// A full disk is the user's to fix, and must read as such, not as a corrupt file.
[[noreturn]] void throwDatabaseError(sqlite3* db, int rc) {
  if ((rc & 0xff) == SQLITE_FULL) throw std::runtime_error("results database: disk full (" + std::string(sqlite3_db_filename(db, "main")) + ")");
  throw InputError(std::string("results database: ") + sqlite3_errmsg(db));
}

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
  void bindBlob(int i, const std::string& bytes) {
    sqlite3_bind_blob(statement_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  }
  std::string blob(int column) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(statement_, column));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(statement_, column))) : std::string();
  }
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throwDatabaseError(db_, rc);
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(statement_, column);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  long long integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  bool isNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

void execute(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    sqlite3_free(error);
    throwDatabaseError(db, rc);
  }
}

// Deletes the cells matching where_sql (a fixed condition of this file,
// never input) and their profiles in one transaction; returns the cells
// deleted.
long long deleteCellsWhere(sqlite3* db, const std::string& where_sql) {
  execute(db, "BEGIN IMMEDIATE");
  try {
    execute(db, "DELETE FROM profiles WHERE cell_key IN (SELECT cell_key FROM cells WHERE " + where_sql + ")");
    execute(db, "DELETE FROM cells WHERE " + where_sql);
    const long long deleted = sqlite3_changes(db);
    execute(db, "COMMIT");
    return deleted;
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}


// Looks a figure up in the result first, then in the cell's parameters.
const nlohmann::json* lookup(const nlohmann::json& result, const nlohmann::json& parameters, const std::string& name) {
  if (result.is_object() && result.contains(name)) return &result[name];
  if (parameters.is_object() && parameters.contains(name)) return &parameters[name];
  return nullptr;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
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

namespace {

constexpr const char* kRecordColumns =
    "cell_key, cell_index, label, parameters, status, failure, result, git_revision, build_type, host, worker_ms,"
    " finished_at, in_spec";

CellRecord readRecord(const Statement& query) {
  CellRecord record;
  record.key = query.text(0);
  record.index = static_cast<int>(query.integer(1));
  record.label = query.text(2);
  record.parameters_json = query.text(3);
  record.status = query.text(4);
  record.failure = query.text(5);
  record.result_json = query.text(6);
  record.git_revision = query.text(7);
  record.build_type = query.text(8);
  record.host = query.text(9);
  record.worker_ms = query.real(10);
  record.finished_at = query.text(11);
  record.in_spec = query.integer(12) != 0;
  return record;
}

void createTables(sqlite3* db) {
  // WAL keeps readers (a plot script) from blocking the sweep; synchronous
  // NORMAL in WAL mode still survives a killed process (only a power loss
  // can drop the last transactions).
  execute(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  std::string sql = "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT);"
                    "CREATE TABLE IF NOT EXISTS cells(cell_key TEXT PRIMARY KEY, cell_index INTEGER NOT NULL,"
                    " label TEXT NOT NULL, parameters TEXT NOT NULL, status TEXT NOT NULL, failure TEXT NOT NULL,"
                    " result TEXT NOT NULL";
  for (const auto& column : resultColumns()) sql += ", \"" + column + "\"";
  sql += ", in_spec INTEGER NOT NULL DEFAULT 1, git_revision TEXT, build_type TEXT, host TEXT, worker_ms REAL,"
         " finished_at TEXT);";
  // Profiles (store: profiles / trajectory) live beside the cells, so a
  // query on the figures never reads them.
  sql += "CREATE TABLE IF NOT EXISTS profiles(cell_key TEXT NOT NULL, name TEXT NOT NULL, rows INTEGER NOT NULL,"
         " cols INTEGER NOT NULL, encoding TEXT NOT NULL, data BLOB NOT NULL, PRIMARY KEY(cell_key, name));";
  execute(db, sql);
}

bool hasProfilesTable(sqlite3* db) {
  Statement query(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'profiles'");
  return query.step();
}

void insertProfiles(sqlite3* db, const CellRecord& record) {
  if (record.profiles.empty()) return;
  Statement insert(db, "INSERT OR IGNORE INTO profiles(cell_key, name, rows, cols, encoding, data) VALUES(?, ?, ?, ?, ?, ?)");
  for (const ProfileArray& array : record.profiles) {
    std::string encoding;
    const std::string bytes = encodeProfile(array, &encoding);
    insert.bind(1, record.key);
    insert.bind(2, array.name);
    insert.bindInt(3, array.rows);
    insert.bindInt(4, array.cols);
    insert.bind(5, encoding);
    insert.bindBlob(6, bytes);
    insert.step();
    insert.reset();
  }
}

}  // namespace

ResultStore::ResultStore(const std::string& path, StoreMode mode) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  const bool read_only = mode == StoreMode::kReadOnly;
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &impl_->db, flags, nullptr) != SQLITE_OK) {
    throw InputError(path + ": cannot open results database: " + sqlite3_errmsg(impl_->db));
  }
  sqlite3_busy_timeout(impl_->db, 10'000);
  std::optional<std::string> version;
  try {
    if (!read_only) createTables(impl_->db);
    version = meta("schema_version");
    Statement probe(impl_->db, std::string("SELECT ") + kRecordColumns + " FROM cells LIMIT 1");
    probe.step();
  } catch (const std::exception& error) {
    if (version && *version != kSchemaVersion) {
      throw InputError(path + ": results database schema " + *version + ", this program reads " + kSchemaVersion +
                       " (re-run the sweep into a new folder)");
    }
    throw InputError(path + ": not a catchopt results database (" + error.what() + ")");
  }
  if (!version && !read_only) {
    setMeta("schema_version", kSchemaVersion);
  } else if (!version || *version != kSchemaVersion) {
    throw InputError(path + ": results database schema " + version.value_or("none") + ", this program reads " +
                     kSchemaVersion + " (re-run the sweep into a new folder)");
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
  std::string sql = std::string("INSERT OR IGNORE INTO cells(") + kRecordColumns;
  std::string placeholders = "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?";
  for (const auto& column : resultColumns()) {
    sql += ", \"" + column + "\"";
    placeholders += ", ?";
  }
  sql += ") VALUES(" + placeholders + ")";
  Statement insert(impl_->db, sql);
  int i = 1;
  insert.bind(i++, record.key);
  insert.bindInt(i++, record.index);
  insert.bind(i++, record.label);
  insert.bind(i++, record.parameters_json);
  insert.bind(i++, record.status);
  insert.bind(i++, record.failure);
  insert.bind(i++, record.result_json);
  insert.bind(i++, record.git_revision);
  insert.bind(i++, record.build_type);
  insert.bind(i++, record.host);
  insert.bind(i++, record.worker_ms);
  insert.bind(i++, record.finished_at);
  insert.bindInt(i++, record.in_spec ? 1 : 0);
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
  execute(impl_->db, "BEGIN IMMEDIATE");
  try {
    insert.step();
    // A cell stored before (INSERT OR IGNORE kept it) keeps its own profiles.
    if (sqlite3_changes(impl_->db) > 0) insertProfiles(impl_->db, record);
    execute(impl_->db, "COMMIT");
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<CellRecord> ResultStore::all(bool include_stale) const {
  std::vector<CellRecord> records;
  Statement query(impl_->db, std::string("SELECT ") + kRecordColumns + " FROM cells" +
                                 (include_stale ? "" : " WHERE in_spec = 1") + " ORDER BY cell_index, cell_key");
  while (query.step()) records.push_back(readRecord(query));
  return records;
}

std::vector<CellRecord> ResultStore::select(const std::vector<ParameterFilter>& filters) const {
  std::string sql = std::string("SELECT ") + kRecordColumns + " FROM cells WHERE in_spec = 1";
  // The name and the value are bound parameters compared with json_each's
  // rows: nothing a user types becomes SQL or a JSON path.
  for (std::size_t k = 0; k < filters.size(); ++k) {
    sql += " AND EXISTS (SELECT 1 FROM json_each(cells.parameters) WHERE json_each.key = ? AND json_each.value = ?)";
  }
  sql += " ORDER BY cell_index, cell_key";
  Statement query(impl_->db, sql);
  int i = 1;
  for (const auto& filter : filters) {
    query.bind(i++, filter.name);
    char* end = nullptr;
    const double number = std::strtod(filter.value.c_str(), &end);
    if (!filter.value.empty() && end != nullptr && *end == '\0' && std::isfinite(number)) {
      query.bind(i++, number);
    } else {
      query.bind(i++, filter.value);
    }
  }
  std::vector<CellRecord> records;
  while (query.step()) records.push_back(readRecord(query));
  return records;
}

void ResultStore::markCurrent(const std::vector<std::pair<std::string, int>>& current) {
  execute(impl_->db, "BEGIN IMMEDIATE");
  try {
    execute(impl_->db, "UPDATE cells SET in_spec = 0");
    Statement update(impl_->db, "UPDATE cells SET in_spec = 1, cell_index = ? WHERE cell_key = ?");
    for (const auto& [key, index] : current) {
      update.bindInt(1, index);
      update.bind(2, key);
      update.step();
      update.reset();
    }
    execute(impl_->db, "COMMIT");
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<std::string> ResultStore::staleKeys() const {
  std::vector<std::string> keys;
  Statement query(impl_->db, "SELECT cell_key FROM cells WHERE in_spec = 0 ORDER BY cell_index");
  while (query.step()) keys.push_back(query.text(0));
  return keys;
}

std::vector<ProfileArray> ResultStore::profiles(const std::string& cell_key) const {
  std::vector<ProfileArray> arrays;
  if (!hasProfilesTable(impl_->db)) return arrays;  // a database from before profiles existed
  Statement query(impl_->db, "SELECT name, rows, cols, encoding, data FROM profiles WHERE cell_key = ? ORDER BY name");
  query.bind(1, cell_key);
  while (query.step()) {
    ProfileArray array;
    array.name = query.text(0);
    array.rows = static_cast<int>(query.integer(1));
    array.cols = static_cast<int>(query.integer(2));
    array.values = decodeProfile(query.blob(4), query.text(3), static_cast<long long>(array.rows) * array.cols);
    arrays.push_back(std::move(array));
  }
  return arrays;
}

long long ResultStore::profileBytes() const {
  if (!hasProfilesTable(impl_->db)) return 0;
  Statement query(impl_->db, "SELECT COALESCE(SUM(LENGTH(data)), 0) FROM profiles");
  query.step();
  return query.integer(0);
}

// Profiles go with their cell (one transaction: never a cell without its
// arrays or arrays without their cell).
long long ResultStore::pruneStale() { return deleteCellsWhere(impl_->db, "in_spec = 0"); }

long long ResultStore::removeRetryableFailures() {
  return deleteCellsWhere(impl_->db, "failure IN ('signal', 'timeout')");
}

void ResultStore::checkpoint() {
  // Best effort: while another connection (a plot script) has the file
  // open, the journal mode cannot change, and the WAL stays beside the file.
  const int rc = sqlite3_exec(impl_->db, "PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode=DELETE;", nullptr, nullptr, nullptr);
  if ((rc & 0xff) == SQLITE_FULL) throwDatabaseError(impl_->db, rc);
}

void ResultStore::exportCsv(const std::string& path, const std::vector<ParameterFilter>& filters) const {
  writeFileAtomically(path, recordsCsv(select(filters)));  // whole or not at all (core/checked_output.hpp)
}

namespace {

// Parameter names: the union over cells, in first-seen order.
std::vector<std::string> parameterNames(const std::vector<CellRecord>& records) {
  std::vector<std::string> names;
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    if (!parameters.is_object()) continue;
    for (const auto& item : parameters.items()) {
      if (std::find(names.begin(), names.end(), item.key()) == names.end()) names.push_back(item.key());
    }
  }
  return names;
}

std::string numberText(const nlohmann::json& value) {
  if (value.is_number_integer()) return value.dump();
  std::ostringstream out;
  out.precision(12);
  out << value.get<double>();
  return out.str();
}

}  // namespace

std::string recordsCsv(const std::vector<CellRecord>& records) {
  const std::vector<std::string> parameter_names = parameterNames(records);
  std::ostringstream out;
  out << "cell_index,status";
  for (const auto& name : parameter_names) out << ",param_" << csvField(name);
  for (const auto& column : resultColumns()) out << ',' << column;
  out << ",failure,worker_ms,git_revision,build_type,host,cell_key\n";
  for (const auto& record : records) {
    const auto parameters = nlohmann::json::parse(record.parameters_json, nullptr, false);
    const auto result = nlohmann::json::parse(record.result_json, nullptr, false);
    out << record.index << ',' << record.status;
    auto field = [&](const nlohmann::json* value) {
      out << ',';
      if (value == nullptr || value->is_null()) return;
      if (value->is_string()) {
        out << csvField(value->get<std::string>());
      } else if (value->is_boolean()) {
        out << (value->get<bool>() ? 1 : 0);
      } else if (value->is_number()) {
        out << numberText(*value);
      } else {
        out << csvField(value->dump());
      }
    };
    for (const auto& name : parameter_names) {
      field(parameters.is_object() && parameters.contains(name) ? &parameters[name] : nullptr);
    }
    for (const auto& column : resultColumns()) field(lookup(result, parameters, column));
    out << ',' << csvField(record.failure) << ',' << numberText(record.worker_ms) << ','
        << csvField(record.git_revision) << ',' << csvField(record.build_type) << ',' << csvField(record.host) << ','
        << record.key << '\n';
  }
  return out.str();
}

namespace {

// Below this the zlib header and the lost alignment cost more than they save.
constexpr std::size_t kCompressAbove = 512;

std::string rawBytes(const std::vector<double>& values) {
  static_assert(std::endian::native == std::endian::little, "profiles are stored as little-endian float64");
  std::string bytes(values.size() * sizeof(double), '\0');
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

std::string formatExact(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

std::string encodeProfile(const ProfileArray& array, std::string* encoding) {
  if (array.rows < 0 || array.cols < 0 ||
      array.values.size() != static_cast<std::size_t>(array.rows) * static_cast<std::size_t>(array.cols)) {
    throw std::invalid_argument("profile " + array.name + ": values do not match rows x cols");
  }
  std::string raw = rawBytes(array.values);
  *encoding = "f64le";
  if (raw.size() <= kCompressAbove) return raw;
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), Z_DEFAULT_COMPRESSION) != Z_OK || size >= raw.size()) {
    return raw;
  }
  packed.resize(size);
  *encoding = "zlib-f64le";
  return packed;
}

std::vector<double> decodeProfile(const std::string& blob, const std::string& encoding, long long count) {
  if (count < 0 || count > (1LL << 32)) throw InputError("results database: a profile with " + std::to_string(count) + " values");
  std::vector<double> values(static_cast<std::size_t>(count));
  const std::size_t bytes = values.size() * sizeof(double);
  if (encoding == "f64le") {
    if (blob.size() != bytes) throw InputError("results database: a profile of " + std::to_string(blob.size()) + " bytes, expected " + std::to_string(bytes));
    if (bytes > 0) std::memcpy(values.data(), blob.data(), bytes);
    return values;
  }
  if (encoding != "zlib-f64le") throw InputError("results database: unknown profile encoding '" + encoding + "'");
  uLongf size = static_cast<uLongf>(bytes);
  if (uncompress(reinterpret_cast<Bytef*>(values.data()), &size, reinterpret_cast<const Bytef*>(blob.data()),
                 static_cast<uLong>(blob.size())) != Z_OK || size != bytes) {
    throw InputError("results database: a compressed profile does not decode to " + std::to_string(count) + " values");
  }
  return values;
}

std::string profilesJson(const ResultStore& store, const std::vector<CellRecord>& records) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& record : records) {
    nlohmann::json arrays = nlohmann::json::object();
    for (const ProfileArray& array : store.profiles(record.key)) {
      // nlohmann prints the shortest text that reads back to the same double.
      nlohmann::json values = nlohmann::json::array();
      for (double v : array.values) values.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
      arrays[array.name] = {{"rows", array.rows}, {"cols", array.cols}, {"values", values}};
    }
    rows.push_back({{"cell_index", record.index},
                    {"cell_key", record.key},
                    {"parameters", nlohmann::json::parse(record.parameters_json, nullptr, false)},
                    {"profiles", arrays}});
  }
  return rows.dump(-1) + "\n";
}

std::string profilesCsv(const ResultStore& store, const std::vector<CellRecord>& records) {
  std::string out = "cell_index,cell_key,name,rows,cols,values...\n";
  for (const auto& record : records) {
    for (const ProfileArray& array : store.profiles(record.key)) {
      out += std::to_string(record.index) + ',' + record.key + ',' + csvField(array.name) + ',' +
             std::to_string(array.rows) + ',' + std::to_string(array.cols);
      for (double v : array.values) out += ',' + formatExact(v);
      out += '\n';
    }
  }
  return out;
}

std::string recordsJson(const std::vector<CellRecord>& records) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& record : records) {
    rows.push_back({{"cell_index", record.index},
                    {"cell_key", record.key},
                    {"status", record.status},
                    {"failure", record.failure},
                    {"parameters", nlohmann::json::parse(record.parameters_json, nullptr, false)},
                    {"result", nlohmann::json::parse(record.result_json, nullptr, false)},
                    {"git_revision", record.git_revision},
                    {"build_type", record.build_type},
                    {"host", record.host},
                    {"worker_ms", record.worker_ms},
                    {"finished_at", record.finished_at}});
  }
  return rows.dump(1) + "\n";
}

}  // namespace catchopt::experiments
