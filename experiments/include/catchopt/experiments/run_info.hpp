#pragma once
// Where and from which revision a result was computed: every stored result
// carries both, so a table can always be traced back to its code.

#include <string>

namespace catchopt::experiments {

struct RunInfo {
  std::string git_revision;  ///< `git describe --always --dirty` of the tree at build time, or "unknown"
  std::string build_type;    ///< CMAKE_BUILD_TYPE, e.g. "Release"
  std::string host;          ///< host name and core count, e.g. "node7 (2 cores)"
};

/// Computed once per process; the revision is the one recorded by the build.
const RunInfo& currentRunInfo();

/// Written by the build (cmake/BuildRevision.cmake).
const char* buildRevision();
const char* buildType();

/// Now, as ISO 8601 UTC ("2026-12-14T23:59:59Z").
std::string utcTimestamp();

}  // namespace catchopt::experiments
