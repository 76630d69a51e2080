#include "catchopt/solvers/option_text.hpp"

#include <cmath>
#include <sstream>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace {
[[noreturn]] void badValue(const std::string& backend, const std::string& key, const std::string& value,
                           const std::string& expected) {
  throw InputError(backend + " option '" + key + "': bad value '" + value + "' (expected " + expected + ")");
}
}  // namespace

double parseOptionDouble(const std::string& backend, const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double parsed = 0.0;
  try {
    parsed = std::stod(value, &used);
  } catch (const std::exception&) {
    badValue(backend, key, value, "a finite number");
  }
  if (used != value.size() || !std::isfinite(parsed)) badValue(backend, key, value, "a finite number");
  return parsed;
}

int parseOptionInt(const std::string& backend, const std::string& key, const std::string& value) {
  std::size_t used = 0;
  long parsed = 0;
  try {
    parsed = std::stol(value, &used);
  } catch (const std::exception&) {
    badValue(backend, key, value, "an integer");
  }
  if (used != value.size() || parsed > 1000000000L || parsed < -1000000000L) badValue(backend, key, value, "an integer");
  return static_cast<int>(parsed);
}

bool parseOptionBool(const std::string& backend, const std::string& key, const std::string& value) {
  if (value == "true" || value == "yes" || value == "1") return true;
  if (value == "false" || value == "no" || value == "0") return false;
  badValue(backend, key, value, "true or false");
}

std::string optionText(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace catchopt
