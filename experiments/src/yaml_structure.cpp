#include "yaml_structure.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <set>
#include <sstream>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt::experiments {

namespace {

class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(std::string source) : source_(std::move(source)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { levels_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { levels_.pop_back(); }

 private:
  struct Level {
    bool is_map = false;
    bool expect_key = true;
    std::string path;
    std::string key;
    std::size_t index = 0;
    std::set<std::string> keys;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path, const std::string& problem) const {
    throw InputError(source_ + ":" + std::to_string(mark.line + 1) + ": " +
                     (path.empty() ? std::string("<top>") : escapedText(path, 200)) + ": " + problem);
  }

  // When the node now starting is a map's key: records it (a scalar, not
  // seen before in this map) and returns true.
  bool takeKey(const YAML::Mark& mark, const std::string* scalar) {
    if (levels_.empty()) return false;
    Level& level = levels_.back();
    if (!level.is_map || !level.expect_key) return false;
    if (scalar == nullptr) fail(mark, level.path, "a key must be plain text (not a list, a map, an alias or null)");
    if (!level.keys.insert(*scalar).second) {
      fail(mark, childPath(level.path, *scalar), "duplicate key (each key may appear once in a map)");
    }
    level.key = *scalar;
    level.expect_key = false;
    return true;
  }

  static std::string childPath(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  // The path of the value node starting now, and the parent made ready for its next key.
  std::string valuePath() {
    if (levels_.empty()) return "";
    Level& level = levels_.back();
    if (level.is_map) {
      level.expect_key = true;
      return childPath(level.path, level.key);
    }
    return level.path + "[" + std::to_string(level.index++) + "]";
  }

  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (!takeKey(mark, scalar)) (void)valuePath();
  }

  void open(const YAML::Mark& mark, bool is_map) {
    (void)takeKey(mark, nullptr);  // a list or a map in a key's place fails here
    Level level;
    level.is_map = is_map;
    level.path = valuePath();
    if (levels_.size() >= static_cast<std::size_t>(kMaxYamlDepth)) {
      fail(mark, level.path, "maps and lists nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    }
    levels_.push_back(std::move(level));
  }

  std::string source_;
  std::vector<Level> levels_;
};

}  // namespace

void checkYamlStructure(const std::string& text, const std::string& source) {
  std::istringstream input(text);
  StructureCheck check(source);
  try {
    YAML::Parser parser(input);
    parser.HandleNextDocument(check);
  } catch (const YAML::Exception& error) {
    throw InputError(source + ":" + std::to_string(error.mark.line + 1) + ": malformed YAML: " + escapedText(error.msg, 200));
  }
}

}  // namespace catchopt::experiments
