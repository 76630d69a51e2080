#include "catchopt/core/robots_folder.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace catchopt {

namespace fs = std::filesystem;

std::string binaryFolderPath() {
  // dladdr on a function of this file names the object it was linked into:
  // the executable for a program, the extension module for Python.
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&binaryFolderPath), &info) != 0 && info.dli_fname != nullptr &&
      info.dli_fname[0] != '\0') {
    std::error_code error;
    const fs::path object = fs::canonical(info.dli_fname, error);
    if (!error) return object.parent_path().string();
  }
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path().string() : self.parent_path().string();
}

std::string robotsFolderPath() {
  if (const char* variable = std::getenv("CATCHOPT_ROBOTS"); variable != nullptr && variable[0] != '\0') {
    return variable;
  }
  const fs::path start = binaryFolderPath();
  const fs::path relative = fs::path("share") / "catchopt" / "robots";
  for (fs::path folder = start;; folder = folder.parent_path()) {
    std::error_code error;
    if (fs::is_directory(folder / relative, error)) return (folder / relative).string();
    if (folder == folder.parent_path()) break;
  }
  // A program outside any prefix (a user's own, linking the static
  // libraries) still finds a system-wide installation.
  for (const char* system : {"/usr/local/share/catchopt/robots", "/usr/share/catchopt/robots"}) {
    std::error_code error;
    if (fs::is_directory(system, error)) return system;
  }
  return (start.parent_path() / relative).string();
}

}  // namespace catchopt
