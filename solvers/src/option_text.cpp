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


// value read whole by parse(value, &used) (std::stod, std::stol); anything
// else, or text left over, is a bad value.
template <typename Parse>
auto parseWhole(const std::string& backend, const std::string& key, const std::string& value,
                const std::string& expected, Parse parse) {
  std::size_t used = 0;
  decltype(parse(value, &used)) parsed{};
  try {
    parsed = parse(value, &used);
  } catch (const std::exception&) {
    badValue(backend, key, value, expected);
  }
  if (used != value.size()) badValue(backend, key, value, expected);
  return parsed;
}
}  // namespace

double parseOptionDouble(const std::string& backend, const std::string& key, const std::string& value) {
  const double parsed = parseWhole(backend, key, value, "a finite number",
                                   [](const std::string& text, std::size_t* used) { return std::stod(text, used); });
  if (!std::isfinite(parsed)) badValue(backend, key, value, "a finite number");
  return parsed;
}

int parseOptionInt(const std::string& backend, const std::string& key, const std::string& value) {
  const long parsed = parseWhole(backend, key, value, "an integer",
                                 [](const std::string& text, std::size_t* used) { return std::stol(text, used); });
  if (parsed > 1000000000L || parsed < -1000000000L) badValue(backend, key, value, "an integer");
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
