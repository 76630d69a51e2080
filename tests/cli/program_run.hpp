#pragma once
// Runs the catchopt program as a user would, for the tests in this folder.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace catchopt {

struct ProgramRun {
  int status = -1;
  std::string out;
};

// Runs the program with the given arguments; captures stdout, or only
// stderr when stderr_only.
inline ProgramRun runCatchopt(const std::string& arguments, bool stderr_only = false) {
  const std::string command = std::string(CATCHOPT_BINARY_DIR "/cli/catchopt ") + arguments +
                              (stderr_only ? " 2>&1 1>/dev/null" : " 2>/dev/null");
  ProgramRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace catchopt
