#pragma once
// The findings, one function per finding or group of findings that share
// their runs. Each returns its findings in report order; an exception
// thrown by one is recorded by the driver as the failure of each member.

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "reproduce_support.hpp"

namespace catchopt::reproduce {

struct FindingGroup {
  /// (id, title) of each member, in report order.
  std::vector<std::pair<std::string, std::string>> members;
  std::function<std::vector<Finding>(const Context&)> run;
};

/// Every group, in report order.
const std::vector<FindingGroup>& findingGroups();

// reproduce_time_energy.cpp
std::vector<Finding> timeAgainstEnergy(const Context& context);
// reproduce_feasibility.cpp
std::vector<Finding> feasibilityAgainstN(const Context& context);
std::vector<Finding> bInitFeasibility(const Context& context);
// reproduce_random_catch.cpp
std::vector<Finding> timeConstraintActivity(const Context& context);
// reproduce_closed_loop.cpp (runs in reproduce_closed_loop_runs.cpp)
std::vector<Finding> closedLoopFindings(const Context& context);
// reproduce_path_smoothing.cpp
std::vector<Finding> pathSmoothing(const Context& context);
// reproduce_solver_comparison.cpp
std::vector<Finding> solverComparison(const Context& context);
// reproduce_path_energy.cpp (beyond the report)
std::vector<Finding> pathEnergy(const Context& context);
// reproduce_sensitivity.cpp (beyond the report)
std::vector<Finding> sensitivity(const Context& context);
// reproduce_pareto.cpp, reproduce_calibration.cpp (studies beyond the report)
std::vector<Finding> paretoFront(const Context& context);
std::vector<Finding> calibration(const Context& context);
// reproduce_feasibility_in_operation.cpp
std::vector<Finding> feasibilityInOperation(const Context& context);
// reproduce_catch_success.cpp (beyond the report)
std::vector<Finding> catchSuccess(const Context& context);

/// fn(), or, if it throws, the failed finding `id` (title from findingGroups()).
Finding guarded(const std::string& id, const std::function<Finding()>& fn);
/// A failed finding: id, its title from findingGroups(), the reason.
Finding failedFinding(const std::string& id, const std::string& reason);

/// A finding with its id, title and the report's claim filled in.
Finding startFinding(const std::string& id, const std::string& title, const std::string& report_claim);

/// A sweep finding's last outputs and its experiments: a link to each named
/// file of the sweep's folder, then the sweep's spec and the scenario it
/// varies (a file of experiments/).
void linkSweep(Finding& f, const Context& context, const fs::path& folder, std::initializer_list<const char*> files,
               const fs::path& spec, const std::string& scenario);

}  // namespace catchopt::reproduce
