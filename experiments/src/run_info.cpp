#include "catchopt/experiments/run_info.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <thread>

namespace catchopt::experiments {

namespace {
std::string commandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}
}  // namespace

const RunInfo& currentRunInfo() {
  static const RunInfo info = [] {
    RunInfo result;
    result.git_revision =
        commandOutput("git -C '" CATCHOPT_SOURCE_DIR "' describe --always --dirty --abbrev=12 2>/dev/null");
    if (result.git_revision.empty()) result.git_revision = "unknown";
    std::array<char, 256> name{};
    if (::gethostname(name.data(), name.size() - 1) != 0) name[0] = '\0';
    result.host = std::string(name.data()) + " (" + std::to_string(std::thread::hardware_concurrency()) + " cores)";
    return result;
  }();
  return info;
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace catchopt::experiments
