#pragma once
// Strict reading of YAML configuration files.
//
// Every config in experiments/ is read through YamlReader so that a typo is
// an error, not a silently ignored key: a key that no reader asked for, a
// wrong type or a non-finite number is refused with the key's full path
// ("solve.N: expected an integer, got 'abc'").
//
// yaml-cpp stays out of this header; the node is held behind a pointer.

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace catchopt::experiments {

class YamlReader {
 public:
  /// Parses a file. Throws InputError ("FILE: cannot read" / "FILE:LINE: ...").
  static YamlReader fromFile(const std::string& path);
  /// Parses text; source names it in messages.
  static YamlReader fromString(const std::string& text, const std::string& source = "<string>");

  YamlReader(const YamlReader&);
  YamlReader& operator=(const YamlReader&);
  ~YamlReader();

  /// Full key path of this node, e.g. "solve.ipopt".
  const std::string& path() const { return path_; }
  /// The file (or label) the text came from, as named in messages.
  const std::string& source() const { return *source_; }
  bool isMap() const;
  bool isSequence() const;
  bool has(const std::string& key) const;

  /// A child map; throws InputError if absent (required) or not a map.
  YamlReader child(const std::string& key) const;
  std::optional<YamlReader> optionalChild(const std::string& key) const;
  /// The node under key, of any kind (map, list or scalar); throws if absent.
  YamlReader at(const std::string& key) const;
  /// Elements of a sequence node.
  std::vector<YamlReader> elements() const;
  /// Keys of a map node, in file order.
  std::vector<std::string> keys() const;

  // Scalars. get* throw if absent; optional* return nullopt if absent. All
  // throw InputError on a wrong type or a non-finite number.
  double getDouble(const std::string& key) const;
  std::optional<double> optionalDouble(const std::string& key) const;
  int getInt(const std::string& key) const;
  std::optional<int> optionalInt(const std::string& key) const;
  bool getBool(const std::string& key) const;
  std::optional<bool> optionalBool(const std::string& key) const;
  std::string getString(const std::string& key) const;
  std::optional<std::string> optionalString(const std::string& key) const;
  std::vector<double> getDoubles(const std::string& key) const;
  std::optional<std::vector<double>> optionalDoubles(const std::string& key) const;
  /// This node itself as a scalar string (for sequences of scalars).
  std::string asString() const;

  /// Throws InputError naming the first key of this map that is not in
  /// allowed. Call once per map after reading it.
  void rejectUnknownKeys(const std::vector<std::string>& allowed) const;

  /// Throws InputError "PATH.key: message".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  struct Node;
  YamlReader(std::shared_ptr<const Node> node, std::string path, std::shared_ptr<const std::string> source);
  std::string keyPath(const std::string& key) const;

  std::shared_ptr<const Node> node_;
  std::string path_;
  std::shared_ptr<const std::string> source_;
};

}  // namespace catchopt::experiments
