#include "catchopt/core/text_file.hpp"

#include <fstream>
#include <sstream>

#include "catchopt/core/error.hpp"

namespace catchopt {

std::string readTextFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot read the file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

}  // namespace catchopt
