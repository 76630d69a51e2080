#pragma once
// Where and from which revision a result was computed: every stored result
// carries both, so a table can always be traced back to its code.

#include <string>

namespace catchopt::experiments {

struct RunInfo {
  std::string git_revision;  ///< `git describe --always --dirty` of the source tree, or "unknown"
  std::string host;          ///< host name and core count, e.g. "node7 (2 cores)"
};

/// Computed once per process (runs git in the source tree the binary was built from).
const RunInfo& currentRunInfo();

/// Now, as ISO 8601 UTC ("2026-12-14T23:59:59Z").
std::string utcTimestamp();

}  // namespace catchopt::experiments
