#include "catchopt/core/text_file.hpp"

#include <filesystem>
#include <fstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt {

std::string readTextFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(escapedText(path, 200) + ": cannot read the file");
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(escapedText(path, 200) + ": is a folder, expected a file");
  const auto bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxTextFileBytes) {
    throw InputError(escapedText(path, 200) + ": " + std::to_string(bytes) + " bytes, more than the input file limit of " +
                     std::to_string(kMaxTextFileBytes) + " bytes");
  }
  // Read in pieces, stopping one byte past the limit (a pipe or a device has no size).
  std::string text;
  char piece[1 << 16];
  while (file.read(piece, sizeof piece) || file.gcount() > 0) {
    text.append(piece, static_cast<std::size_t>(file.gcount()));
    if (text.size() > kMaxTextFileBytes) {
      throw InputError(escapedText(path, 200) + ": more than the input file limit of " +
                       std::to_string(kMaxTextFileBytes) + " bytes");
    }
  }
  if (file.bad()) throw InputError(escapedText(path, 200) + ": cannot read the file");
  return text;
}

}  // namespace catchopt
