#include "catchopt/experiments/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/text_file.hpp"
#include "yaml_structure.hpp"

namespace catchopt::experiments {

struct YamlReader::Node {
  YAML::Node value;
};

namespace {
std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return quotedText(node.Scalar());
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}
}  // namespace

YamlReader::YamlReader(std::shared_ptr<const Node> node, std::string path, std::shared_ptr<const std::string> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}
YamlReader::YamlReader(const YamlReader&) = default;
YamlReader& YamlReader::operator=(const YamlReader&) = default;
YamlReader::~YamlReader() = default;

YamlReader YamlReader::fromString(const std::string& text, const std::string& source) {
  auto name = std::make_shared<const std::string>(source);
  checkYamlStructure(text, source);
  try {
    auto node = std::make_shared<Node>(Node{YAML::Load(text)});
    if (!node->value.IsMap()) throw InputError(source + ": expected a map of keys at the top level");
    return YamlReader(node, "", name);
  } catch (const YAML::Exception& error) {
    throw InputError(source + ":" + std::to_string(error.mark.line + 1) + ": malformed YAML: " + escapedText(error.msg, 200));
  }
}

YamlReader YamlReader::fromFile(const std::string& path) { return fromString(readTextFile(path), path); }

std::string YamlReader::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void YamlReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(*source_ + ": " +
                   escapedText(key.empty() ? (path_.empty() ? std::string("<top>") : path_) : keyPath(key), 200) + ": " +
                   message);
}

bool YamlReader::isMap() const { return node_->value.IsMap(); }
bool YamlReader::isSequence() const { return node_->value.IsSequence(); }
bool YamlReader::has(const std::string& key) const { return isMap() && node_->value[key].IsDefined(); }

YamlReader YamlReader::child(const std::string& key) const {
  if (!has(key)) fail(key, "missing required section");
  auto node = std::make_shared<Node>(Node{node_->value[key]});
  if (!node->value.IsMap()) fail(key, "expected a map, got " + describe(node->value));
  return YamlReader(node, keyPath(key), source_);
}

YamlReader YamlReader::at(const std::string& key) const {
  if (!has(key)) fail(key, "missing required key");
  return YamlReader(std::make_shared<Node>(Node{node_->value[key]}), keyPath(key), source_);
}

std::optional<YamlReader> YamlReader::optionalChild(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<YamlReader> YamlReader::elements() const {
  if (!isSequence()) fail("", "expected a list, got " + describe(node_->value));
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < node_->value.size(); ++i) {
    out.push_back(YamlReader(std::make_shared<Node>(Node{node_->value[i]}), path_ + "[" + std::to_string(i) + "]",
                             source_));
  }
  return out;
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  if (!isMap()) return out;
  // checkYamlStructure admitted plain-text keys only.
  for (const auto& item : node_->value) out.push_back(item.first.Scalar());
  return out;
}

namespace {
double parseDouble(const YAML::Node& node, bool& ok) {
  ok = false;
  if (!node.IsScalar()) return 0.0;
  const std::string& text = node.Scalar();
  if (text.empty()) return 0.0;
  // strtod, not std::stod: stod throws on a subnormal such as 1e-320, which
  // is a finite number (strtod's ERANGE on underflow is not an error here;
  // an overflow gives infinity, refused below).
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  ok = end == text.c_str() + text.size() && std::isfinite(value);
  return value;
}

/// The scalar at key decoded as T by yaml-cpp; nullopt when key is absent,
/// a one-line error naming what was expected when it does not decode.
template <typename T>
std::optional<T> optionalDecoded(const YamlReader& reader, const YAML::Node& map, const std::string& key,
                                 const char* expected) {
  if (!reader.has(key)) return std::nullopt;
  const YAML::Node node = map[key];
  T value{};
  if (!node.IsScalar() || !YAML::convert<T>::decode(node, value)) {
    reader.fail(key, std::string("expected ") + expected + ", got " + describe(node));
  }
  return value;
}
}  // namespace

std::string YamlReader::asString() const {
  if (!node_->value.IsScalar()) fail("", "expected a single value, got " + describe(node_->value));
  return node_->value.Scalar();
}

std::optional<double> YamlReader::optionalDouble(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  bool ok = false;
  const double value = parseDouble(node_->value[key], ok);
  if (!ok) fail(key, "expected a finite number, got " + describe(node_->value[key]));
  return value;
}

double YamlReader::getDouble(const std::string& key) const {
  if (!has(key)) fail(key, "missing required number");
  return *optionalDouble(key);
}

std::optional<int> YamlReader::optionalInt(const std::string& key) const {
  return optionalDecoded<int>(*this, node_->value, key, "an integer");
}

int YamlReader::getInt(const std::string& key) const {
  if (!has(key)) fail(key, "missing required integer");
  return *optionalInt(key);
}

std::optional<bool> YamlReader::optionalBool(const std::string& key) const {
  return optionalDecoded<bool>(*this, node_->value, key, "true or false");
}

bool YamlReader::getBool(const std::string& key) const {
  if (!has(key)) fail(key, "missing required true/false");
  return *optionalBool(key);
}

std::optional<std::string> YamlReader::optionalString(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  const YAML::Node node = node_->value[key];
  if (!node.IsScalar()) fail(key, "expected a single value, got " + describe(node));
  return node.Scalar();
}

std::string YamlReader::getString(const std::string& key) const {
  if (!has(key)) fail(key, "missing required value");
  return *optionalString(key);
}

std::optional<std::vector<double>> YamlReader::optionalDoubles(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  const YAML::Node node = node_->value[key];
  if (!node.IsSequence()) fail(key, "expected a list of numbers, got " + describe(node));
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    bool ok = false;
    values.push_back(parseDouble(node[i], ok));
    if (!ok) fail(key, "element " + std::to_string(i) + ": expected a finite number, got " + describe(node[i]));
  }
  return values;
}

std::vector<double> YamlReader::getDoubles(const std::string& key) const {
  if (!has(key)) fail(key, "missing required list of numbers");
  return *optionalDoubles(key);
}

void YamlReader::rejectUnknownKeys(const std::vector<std::string>& allowed) const {
  for (const auto& key : keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(key, "unknown key (allowed here: " + list + ")");
    }
  }
}

}  // namespace catchopt::experiments
