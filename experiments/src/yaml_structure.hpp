#pragma once
// The structure check run on a YAML text before yaml-cpp builds its node
// tree: one streaming pass over the parser's events that stops at the first
// problem, so neither the parser nor any later walk recurses past the limit.

#include <string>

namespace catchopt::experiments {

/// Deepest nesting of maps and lists accepted in a configuration file.
inline constexpr int kMaxYamlDepth = 32;

/// Throws InputError "SOURCE:LINE: KEY.PATH: ..." for nesting deeper than
/// kMaxYamlDepth, a key that appears twice in one map, or a key that is
/// not plain text (a list, a map, an alias or null as a key).
void checkYamlStructure(const std::string& text, const std::string& source);

}  // namespace catchopt::experiments
