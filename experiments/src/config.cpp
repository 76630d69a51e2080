// The configuration document (config.hpp): read once, every key checked
// against the schema's rows.
#include "catchopt/experiments/config.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::experiments {

namespace {

const ConfigKey* findRow(const std::vector<ConfigKey>& rows, const std::string& path) {
  for (const ConfigKey& row : rows) {
    if (row.path == path) return &row;
  }
  return nullptr;
}

// The alternatives of a type such as "number, none or ball".
std::vector<std::string> alternatives(const std::string& type) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < type.size(); ++i) {
    const std::size_t separator = type.compare(i, 2, ", ") == 0 ? 2 : type.compare(i, 4, " or ") == 0 ? 4 : 0;
    if (separator == 0) {
      out.back() += type[i];
    } else {
      out.emplace_back();
      i += separator - 1;
    }
  }
  return out;
}

bool isNumber(const YamlReader& parent, const std::string& key) {
  try {
    return parent.optionalDouble(key).has_value();
  } catch (const InputError&) {
    return false;
  }
}

// A value of one of several kinds: a number, a list of numbers or one of the words.
void checkAlternatives(const YamlReader& parent, const std::string& key, const std::vector<std::string>& kinds) {
  auto allows = [&](const std::string& kind) { return std::find(kinds.begin(), kinds.end(), kind) != kinds.end(); };
  std::string list;
  for (const std::string& kind : kinds) list += (list.empty() ? "" : ", ") + kind;
  if (parent.at(key).isSequence()) {
    if (!allows("list of numbers")) parent.fail(key, "expected one of " + list + ", got a list");
    (void)parent.optionalDoubles(key);
    return;
  }
  const std::string text = parent.getString(key);
  if (allows(text) || (allows("number") && isNumber(parent, key))) return;
  parent.fail(key, "expected one of " + list + ", got " + quotedText(text));
}

// Reading a key as its row's type throws the one-line error of a wrong type.
void checkType(const YamlReader& parent, const std::string& key, const ConfigKey& row) {
  if (row.type == "number") (void)parent.optionalDouble(key);
  if (row.type == "integer") (void)parent.optionalInt(key);
  if (row.type == "boolean") (void)parent.optionalBool(key);
  if (row.type == "string") (void)parent.optionalString(key);
  if (row.type == "list of numbers") (void)parent.optionalDoubles(key);
  const std::vector<std::string> kinds = alternatives(row.type);
  if (kinds.size() > 1) checkAlternatives(parent, key, kinds);
}

// Every key of the map at path must have a row; maps are walked down.
void checkMap(const YamlReader& node, const std::string& path, const std::vector<ConfigKey>& rows) {
  node.rejectUnknownKeys(keyNames(rows, path));
  for (const std::string& key : node.keys()) {
    const std::string full = path.empty() ? key : path + "." + key;
    const ConfigKey* row = findRow(rows, full);
    if (row == nullptr) continue;
    if (row->type == "map") {
      checkMap(node.child(key), full, rows);
    } else {
      checkType(node, key, *row);
    }
  }
}

// A backend's options are checked by the backend itself, whichever runs.
void checkBackendSections(const YamlReader& root) {
  for (const std::string& name : availableSolvers()) {
    const auto section = root.optionalChild(name);
    if (!section) continue;
    const std::unique_ptr<Solver> backend = makeSolver(name);
    for (const std::string& key : section->keys()) {
      const std::string value = section->getString(key);
      try {
        backend->setOption(key, value);
      } catch (const InputError& error) {
        section->fail(key, error.what());
      }
    }
  }
}

std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

ConfigDocument::ConfigDocument(std::string source, std::string base_dir, std::string text, YamlReader root)
    : source_(std::move(source)), base_dir_(std::move(base_dir)), text_(std::move(text)), root_(std::move(root)) {}

YamlReader ConfigDocument::section(const std::string& name) const {
  if (!has(name)) throw InputError(source_ + ": " + name + ": missing section");
  return root_.child(name);
}

std::optional<YamlReader> ConfigDocument::optionalSection(const std::string& name) const {
  return root_.optionalChild(name);
}

void ConfigDocument::require(const std::vector<std::string>& sections, const std::string& command) const {
  std::string list;
  for (const std::string& name : sections) list += (list.empty() ? "" : ", ") + name;
  for (const std::string& name : sections) {
    if (!has(name)) throw InputError(source_ + ": " + name + ": missing section (needed by " + command + ": " + list + ")");
  }
}

std::vector<ConfigKey> topLevelConfigKeys() {
  std::vector<ConfigKey> keys = {
      {"description", "string", "\"\"", "", "free text about the file"},
      {"robot", "string", "irb120", "",
       "a robot name (robots/NAME/NAME.yaml), a robot YAML, or a URDF (with NAME.yaml beside it if there is one)"},
      {"solver", "string", "ipopt", "", "the backend: one of `catchopt solvers`"},
      {"armature", "string", "robot", "",
       "robot: the robot YAML's rotor inertia on diag(M) (docs/model.md); none: rigid links only, the report's model"},
  };
  for (const std::string& name : availableSolvers()) {
    keys.push_back({name, "map of option: value", "{}", "",
                    "options of the " + name + " backend (`catchopt solvers`), checked on load, applied when it runs"});
  }
  return keys;
}

std::vector<ConfigKey> allConfigKeys() {
  std::vector<ConfigKey> keys = topLevelConfigKeys();
  for (const auto* section : {&pathConfigKeys(), &problemConfigKeys(), &ballConfigKeys(), &loopConfigKeys(),
                              &sweepConfigKeys()}) {
    keys.insert(keys.end(), section->begin(), section->end());
  }
  return keys;
}

ConfigDocument parseConfig(const std::string& text, const std::string& source, const std::string& base_dir) {
  YamlReader root = YamlReader::fromString(text, source);
  checkMap(root, "", allConfigKeys());
  checkBackendSections(root);
  return ConfigDocument(source, base_dir, text, root);
}

ConfigDocument loadConfig(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseConfig(readTextFile(path), path, folder.empty() ? "." : folder);
}

std::string pathFromConfig(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path path(file);
  if (path.is_absolute()) return file;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

std::string configKeysMarkdown() {
  std::string out = "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  for (const ConfigKey& key : allConfigKeys()) {
    out += "| `" + key.path + "` | " + cell(key.type) + " | " + cell(key.default_value) + " | " + cell(key.unit) +
           " | " + cell(key.meaning) + " |\n";
  }
  return out;
}

}  // namespace catchopt::experiments
