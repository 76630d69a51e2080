#pragma once
// Reading a whole input file (a scenario, a sweep, a configuration) as text.

#include <cstddef>
#include <string>

namespace catchopt {

/// Largest input text file accepted (a scenario, a sweep, a samples file), in bytes.
inline constexpr std::size_t kMaxTextFileBytes = 16u << 20;

/// The file's contents (at most kMaxTextFileBytes, else InputError); throws InputError "PATH: cannot read the file".
std::string readTextFile(const std::string& path);

}  // namespace catchopt
