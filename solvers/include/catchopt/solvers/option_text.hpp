#pragma once
// Backend options as text: the one parser every backend's setOption() uses,
// so "1e-8", "500" or "yes" mean the same to Ipopt, NLopt and Ceres, and a
// bad value is one InputError line naming the backend, the key and the value.

#include <string>

namespace catchopt {

/// A finite number; throws InputError "<backend> option '<key>': bad value '<value>' (expected ...)".
double parseOptionDouble(const std::string& backend, const std::string& key, const std::string& value);
/// An integer in [-1e9, 1e9].
int parseOptionInt(const std::string& backend, const std::string& key, const std::string& value);
/// true / yes / 1 or false / no / 0.
bool parseOptionBool(const std::string& backend, const std::string& key, const std::string& value);
/// A number as text that reads back to the same double (17 significant digits).
std::string optionText(double value);

}  // namespace catchopt
