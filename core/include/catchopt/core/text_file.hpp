#pragma once
// Reading a whole input file (a scenario, a sweep, a configuration) as text.

#include <string>

namespace catchopt {

/// The file's contents; throws InputError "PATH: cannot read the file".
std::string readTextFile(const std::string& path);

}  // namespace catchopt
