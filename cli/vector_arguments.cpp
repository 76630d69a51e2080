#include "vector_arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt::cli {

namespace {
std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}
}  // namespace

Eigen::VectorXd parseVectorArgument(const std::string& text, const std::string& option, int expected_size) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string token = trim(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (token.empty()) throw InputError(option + ": empty value in " + quotedText(text) + " (expected v1,v2,...)");
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE) {
      throw InputError(option + ": " + quotedText(token) + " is not a number");
    }
    if (!std::isfinite(value)) throw InputError(option + ": " + quotedText(token) + " is not finite");
    values.push_back(value);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (expected_size >= 0 && static_cast<int>(values.size()) != expected_size) {
    throw InputError(option + ": expected " + std::to_string(expected_size) + " values, got " +
                     std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace catchopt::cli
