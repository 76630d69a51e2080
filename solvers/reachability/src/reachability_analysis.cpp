// Controllable and reachable sets, the feasibility verdict and the greedy
// time-optimal pass (Pham and Pham, IEEE T-RO 2018, Sections III-IV, on the
// midpoint collocation of path_parameter_data.hpp).

#include "catchopt/solvers/reachability_analysis.hpp"

#include <cmath>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "half_plane.hpp"
#include "reachability_validation.hpp"

namespace catchopt {

using detail::reachability::HalfPlane;
using detail::reachability::PointBounds;
using detail::reachability::Projection;
using detail::reachability::ProjectionWorkspace;

bool ReachabilityOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(interval_tolerance >= 0.0 && interval_tolerance < 1e-3)) {
    return fail("interval_tolerance must be in [0, 1e-3)");
  }
  if (!(zero_coefficient_tolerance >= 0.0 && zero_coefficient_tolerance < 1e-3)) {
    return fail("zero_coefficient_tolerance must be in [0, 1e-3)");
  }
  return true;
}

namespace {

// A carried interval as the box of the neighbouring point.
PointBounds carried(const BInterval& interval) {
  PointBounds bounds;
  bounds.interval = interval;
  bounds.lower_source = {LimitKind::kNeighbourSet, -1};
  bounds.upper_source = {LimitKind::kNeighbourSet, -1};
  return bounds;
}

BInterval emptyInterval() { return BInterval{1.0, 0.0}; }

// The joint named in a diagnosis. limits lists the rows behind the lower end
// of the emptied interval before those behind the upper end: in a forward
// pass an upper end (a speed cap) is the normal state and a raised lower end
// (a joint that cannot brake enough, or needs speed) is what empties the set,
// so the first torque row in that order is named, else the first joint row.
int limitingJoint(const std::vector<LimitRef>& limits) {
  for (const LimitRef& limit : limits) {
    if ((limit.kind == LimitKind::kTorqueMax || limit.kind == LimitKind::kTorqueMin) && limit.joint >= 0) {
      return limit.joint;
    }
  }
  for (const LimitRef& limit : limits) {
    if (limit.joint >= 0) return limit.joint;
  }
  return -1;
}

std::string describe(const std::vector<LimitRef>& limits) {
  std::string text;
  for (const LimitRef& limit : limits) {
    if (limit.kind == LimitKind::kNeighbourSet) continue;
    if (!text.empty()) text += ", ";
    text += std::string(limit.kind == LimitKind::kOther && !limit.name.empty() ? limit.name : toString(limit.kind));
    if (limit.joint >= 0) text += " of joint " + std::to_string(limit.joint + 1);
  }
  return text.empty() ? "the sets carried from the neighbouring points" : text;
}

std::string formatInterval(const BInterval& interval) {
  std::ostringstream text;
  text.precision(6);
  text << "[" << interval.lower << ", " << interval.upper << "]";
  return text.str();
}

// One line: why feasible or not (report's verdict and diagnosis filled in).
std::string verdictMessage(const PathParameterData& data, const ReachabilityReport& report) {
  std::ostringstream message;
  message.precision(6);
  if (report.feasible) {
    message << "feasible: b_init = " << data.b_init << " lies in the controllable set K_0 = "
            << formatInterval(report.b_init_interval);
    return message.str();
  }
  const int first_empty = report.first_empty_stage;
  message << "infeasible: b_init = " << data.b_init << " is outside K_0 = "
          << (report.b_init_interval.empty() ? std::string("(empty: no b_init works on this grid)")
                                             : formatInterval(report.b_init_interval))
          << "; the motion from b_init cannot pass interval " << first_empty << " (s in ["
          << data.gridPoint(first_empty) << ", " << data.gridPoint(first_empty + 1) << "]), emptied by "
          << describe(report.limiting_limits);
  return message.str();
}

}  // namespace

ReachabilityReport analyzeReachability(const PathParameterData& data, const ReachabilityOptions& options) {
  return analyzeReachability(defaultPathConstraints(), data, options);
}

ReachabilityReport analyzeReachability(const PathConstraintSet& constraints, const PathParameterData& data,
                                       const ReachabilityOptions& options) {
  detail::reachability::validate(constraints, data, options);
  const int n = data.num_points;
  const double zero_tolerance = options.zero_coefficient_tolerance;
  const double tolerance = options.interval_tolerance;

  ReachabilityReport report;
  report.controllable.assign(static_cast<std::size_t>(n), emptyInterval());
  report.reachable.assign(static_cast<std::size_t>(n), emptyInterval());

  detail::reachability::StageConstraints stage(constraints, data);
  ProjectionWorkspace workspace;
  Projection projection;

  // Backward: K_i = projection onto b_i of S_i with b_{i+1} in K_{i+1}.
  // K_0 leaves out b_0 = b_init, so that it is the set of feasible b_init.
  const PointBounds last = detail::reachability::pointBounds(constraints, data, n - 1, true);
  if (!last.interval.empty()) {
    report.controllable[static_cast<std::size_t>(n - 1)] = last.interval;
    for (int i = n - 2; i >= 0; --i) {
      detail::reachability::stageHalfPlanes(data, i, zero_tolerance, stage);
      const PointBounds own = detail::reachability::pointBounds(constraints, data, i, false);
      projectStage(stage.rows, own, carried(report.controllable[static_cast<std::size_t>(i + 1)]), true, zero_tolerance,
                   tolerance, workspace, projection);
      if (projection.empty) break;  // K_i and every earlier set stay empty
      report.controllable[static_cast<std::size_t>(i)] = projection.interval;
    }
  }
  report.b_init_interval = report.controllable[0];
  report.feasible = !report.b_init_interval.empty() &&
                    report.b_init_interval.contains(data.b_init, tolerance * std::max(1.0, data.b_init));

  // Forward, from b_init with each point's own bounds: where it empties is
  // where the motion from b_init first cannot go on.
  std::vector<LimitRef> limits;
  int first_empty = -1;
  const PointBounds first = detail::reachability::pointBounds(constraints, data, 0, true);
  if (first.interval.empty()) {
    first_empty = 0;
    limits = {first.lower_source, first.upper_source};
  } else {
    report.reachable[0] = first.interval;
    for (int i = 0; i + 1 < n; ++i) {
      detail::reachability::stageHalfPlanes(data, i, zero_tolerance, stage);
      const PointBounds own = detail::reachability::pointBounds(constraints, data, i + 1, true);
      projectStage(stage.rows, carried(report.reachable[static_cast<std::size_t>(i)]), own, false, zero_tolerance,
                   tolerance, workspace, projection);
      if (projection.empty) {
        first_empty = i;
        limits = projection.contradiction_sources;
        limits.insert(limits.end(), projection.lower_sources.begin(), projection.lower_sources.end());
        limits.insert(limits.end(), projection.upper_sources.begin(), projection.upper_sources.end());
        break;
      }
      report.reachable[static_cast<std::size_t>(i + 1)] = projection.interval;
    }
  }

  if (!report.feasible) {
    if (first_empty < 0) {
      // Only at the tolerance's edge can the two passes disagree; the last
      // interval is then where the motion fails to meet b_end.
      first_empty = n - 2;
    }
    report.first_empty_stage = first_empty;
    report.limiting_limits = limits;
    report.limiting_joint = limitingJoint(limits);
  }
  report.message = verdictMessage(data, report);
  return report;
}

double profileDuration(const PathParameterData& data, const Eigen::VectorXd& b) {
  if (b.size() != data.num_points) {
    throw InputError("profileDuration: b has " + std::to_string(b.size()) + " entries, the grid has " +
                     std::to_string(data.num_points) + " points");
  }
  double duration = 0.0;
  for (int i = 0; i + 1 < data.num_points; ++i) {
    const double speed_sum = std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b[i + 1], 0.0));
    if (speed_sum <= 0.0) return std::numeric_limits<double>::infinity();
    duration += 2.0 * data.ds / speed_sum;
  }
  return duration;
}

}  // namespace catchopt
