#include "catchopt/experiments/run_info.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <thread>

namespace catchopt::experiments {


const RunInfo& currentRunInfo() {
  static const RunInfo info = [] {
    RunInfo result;
    result.git_revision = buildRevision();
    result.build_type = buildType();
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
