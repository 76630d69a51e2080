#pragma once
// REPORT.md: how it was made, the summary table, one section per finding.

#include <string>

#include "reproduce_support.hpp"

namespace catchopt::reproduce {

/// What the report says about its own making, taken when the run starts.
struct ReportHeader {
  std::string command;     ///< the equivalent command line
  std::string started;     ///< UTC timestamp
  std::string load_start;  ///< /proc/loadavg's 1, 5, 15 min averages ("" if unknown)
  std::string revision;    ///< git describe of the source tree before this run wrote anything
  std::string host;        ///< host name and core count
};

ReportHeader startReportHeader(const ReproduceOptions& options);

/// Writes context.out_dir/REPORT.md and returns its path. Throws InputError
/// if it cannot be written.
std::string writeReport(const Context& context, const ReportHeader& header, const ReproduceSummary& summary);

}  // namespace catchopt::reproduce
