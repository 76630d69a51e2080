#pragma once
// Internal: entry checks of the reachability analysis.

#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt::detail::reachability {

/// Throws InputError with one line if options are invalid or data's sizes,
/// values or limits are malformed (the checks the analysis relies on; each
/// kind of constraints checks its own limits).
void validate(const PathConstraintSet& constraints, const PathParameterData& data, const ReachabilityOptions& options);

}  // namespace catchopt::detail::reachability
