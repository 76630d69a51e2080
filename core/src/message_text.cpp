#include "catchopt/core/message_text.hpp"

#include <cstdio>

namespace catchopt {

namespace {
void appendEscaped(std::string& out, unsigned char c) {
  switch (c) {
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  if (c < 0x20 || c == 0x7f) {
    char code[8];
    std::snprintf(code, sizeof code, "\\x%02x", static_cast<unsigned>(c));
    out += code;
    return;
  }
  out += static_cast<char>(c);
}
}  // namespace

std::string escapedText(std::string_view text, std::size_t max_bytes) {
  std::string out;
  const std::size_t shown = text.size() <= max_bytes ? text.size() : max_bytes;
  out.reserve(shown + 32);
  for (std::size_t i = 0; i < shown; ++i) appendEscaped(out, static_cast<unsigned char>(text[i]));
  if (shown < text.size()) {
    out.append("... (");
    out.append(std::to_string(text.size()));
    out.append(" bytes)");
  }
  return out;
}

std::string quotedText(std::string_view text, std::size_t max_bytes) {
  // Appended, not "'" + ... + "'": GCC 12 warns falsely (-Wrestrict) on the latter.
  std::string out(1, '\'');
  out.append(escapedText(text, max_bytes));
  out.push_back('\'');
  return out;
}

std::string oneLineMessage(std::string_view message) { return escapedText(message, kMessageLimit); }

}  // namespace catchopt
