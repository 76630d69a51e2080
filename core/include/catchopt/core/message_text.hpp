#pragma once
// Text from outside the program (a YAML value, a key, a URDF name, a flag)
// echoed in an error message. An error is always exactly one line of modest
// length, so every echoed text is escaped (control characters as \n, \t,
// \xNN) and cut to a few dozen characters with its full length noted.

#include <cstddef>
#include <string>
#include <string_view>

namespace catchopt {

/// The longest piece of echoed input in a message, in bytes before escaping.
inline constexpr std::size_t kEchoLimit = 60;
/// The longest whole error message, in bytes.
inline constexpr std::size_t kMessageLimit = 600;

/// text escaped and cut to max_bytes: "abc", "a\nb", "aaaa... (1048576 bytes)".
std::string escapedText(std::string_view text, std::size_t max_bytes = kEchoLimit);

/// escapedText in single quotes: 'abc'.
std::string quotedText(std::string_view text, std::size_t max_bytes = kEchoLimit);

/// A whole message made one line: control characters escaped, cut to
/// kMessageLimit. The last guard before a message is printed.
std::string oneLineMessage(std::string_view message);

}  // namespace catchopt
