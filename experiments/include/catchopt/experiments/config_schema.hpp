#pragma once
// The one configuration language: every key a configuration file may hold,
// described once. Each section's reader lists its keys as ConfigKey rows;
// the reader refuses any key not listed (YamlReader::rejectUnknownKeys with
// keyNames()) and docs/experiments.md's reference table is generated from
// the same rows, so the documentation cannot drift from the code.

#include <string>
#include <vector>

namespace catchopt::experiments {

/// One key of the schema.
struct ConfigKey {
  std::string path;           ///< full key path, e.g. "problem.N" or "path.waypoints"
  std::string type;           ///< e.g. "integer", "number", "string", "list of numbers", "map"
  std::string default_value;  ///< as written in a file; "required" when there is none
  std::string unit;           ///< SI unit, "" for none
  std::string meaning;        ///< one line
};

/// The names directly under section (e.g. "problem" -> {"N", "b_init", ...})
/// among keys: what rejectUnknownKeys accepts for that map. An empty section
/// gives the top-level names.
inline std::vector<std::string> keyNames(const std::vector<ConfigKey>& keys, const std::string& section) {
  std::vector<std::string> names;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const ConfigKey& key : keys) {
    if (key.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    bool seen = false;
    for (const std::string& n : names) seen = seen || n == name;
    if (!seen && !name.empty()) names.push_back(name);
  }
  return names;
}

}  // namespace catchopt::experiments
