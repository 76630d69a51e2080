// The greedy forward pass of TOPP-RA (Pham and Pham 2018, Section IV-B):
// b_{i+1} = the largest value reachable from b_i that stays controllable,
// and the certificate that makes it time-optimal for the discrete problem.

#include <cmath>
#include <sstream>

#include "catchopt/solvers/reachability_analysis.hpp"
#include "half_plane.hpp"

namespace catchopt {

namespace {

using detail::reachability::HalfPlane;

detail::reachability::PointBounds box(const BInterval& interval) {
  detail::reachability::PointBounds bounds;
  bounds.interval = interval;
  return bounds;
}

BInterval intersect(const BInterval& a, const BInterval& b) {
  return BInterval{std::max(a.lower, b.lower), std::min(a.upper, b.upper)};
}

// Why the greedy profile is optimal (docs/reachability.md): a half-plane
// alpha x + beta y <= gamma with alpha beta <= 0 is closed under the
// componentwise max of two points (Topkis 1978; Veinott's lattice
// polyhedra), as are one-variable bounds. If every stage row with
// alpha beta > 0 holds on the whole box B_i x B_{i+1}, B = K intersect R
// (which contains every feasible (b_i, b_{i+1})), the feasible set equals
// (the lattice rows) intersect (the boxes), a lattice: it has a greatest
// element, and the greedy pass builds exactly that element. T decreases in
// every b_i, so the greatest element has the least T. Returns the first
// stage where some such row is not redundant on the box, or -1.
int firstUncertifiedStage(const PathConstraintSet& constraints, const PathParameterData& data,
                          const ReachabilityReport& report, const ReachabilityOptions& options) {
  detail::reachability::StageConstraints stage(constraints, data);
  const std::vector<HalfPlane>& rows = stage.rows;
  for (int i = 0; i + 1 < data.num_points; ++i) {
    const BInterval bx = intersect(report.controllable[static_cast<std::size_t>(i)],
                                   report.reachable[static_cast<std::size_t>(i)]);
    const BInterval by = intersect(report.controllable[static_cast<std::size_t>(i + 1)],
                                   report.reachable[static_cast<std::size_t>(i + 1)]);
    detail::reachability::stageHalfPlanes(data, i, options.zero_coefficient_tolerance, stage);
    for (const HalfPlane& row : rows) {
      if (!(row.alpha * row.beta > 0.0)) continue;
      const double x = row.alpha > 0.0 ? bx.upper : bx.lower;
      const double y = row.beta > 0.0 ? by.upper : by.lower;
      if (!std::isfinite(x) || !std::isfinite(y)) return i;
      const double value = row.alpha * x + row.beta * y;
      const double scale = std::max({1.0, std::abs(row.gamma), std::abs(row.alpha * x), std::abs(row.beta * y)});
      if (value > row.gamma + options.interval_tolerance * scale) return i;
    }
  }
  return -1;
}

}  // namespace

TimeOptimalProfile computeTimeOptimalProfile(const PathParameterData& data, const ReachabilityOptions& options) {
  return computeTimeOptimalProfile(defaultPathConstraints(), data, options);
}

TimeOptimalProfile computeTimeOptimalProfile(const PathConstraintSet& constraints, const PathParameterData& data,
                                             const ReachabilityOptions& options) {
  TimeOptimalProfile profile;
  profile.report = analyzeReachability(constraints, data, options);
  if (!profile.report.feasible) {
    profile.message = profile.report.message;
    return profile;
  }
  const int n = data.num_points;
  Eigen::VectorXd b(n);
  const BInterval& k0 = profile.report.controllable[0];
  b[0] = std::min(std::max(data.b_init, k0.lower), k0.upper);  // within tolerance of b_init

  detail::reachability::StageConstraints stage(constraints, data);
  detail::reachability::ProjectionWorkspace workspace;
  detail::reachability::Projection projection;
  for (int i = 0; i + 1 < n; ++i) {
    detail::reachability::stageHalfPlanes(data, i, options.zero_coefficient_tolerance, stage);
    projectStage(stage.rows, box(BInterval{b[i], b[i]}), box(profile.report.controllable[static_cast<std::size_t>(i + 1)]),
                 false, options.zero_coefficient_tolerance, options.interval_tolerance, workspace, projection);
    if (projection.empty) {
      // b_i lies in K_i, so this is round-off beyond the tolerance.
      profile.message = "greedy pass lost controllability at interval " + std::to_string(i) +
                        " (numerical; try a larger interval_tolerance)";
      return profile;
    }
    if (!std::isfinite(projection.interval.upper)) {
      profile.message = "no limit bounds b at s = " + std::to_string(data.gridPoint(i + 1)) +
                        ": the time-optimal problem is unbounded (T has no minimum)";
      return profile;
    }
    b[i + 1] = projection.interval.upper;
  }
  if (data.b_end.has_value()) b[n - 1] = *data.b_end;  // K_{N-1} = {b_end}; remove round-off

  profile.b = b;
  profile.a = (b.tail(n - 1) - b.head(n - 1)) / (2.0 * data.ds);
  profile.duration = profileDuration(data, b);
  profile.uncertified_stage = firstUncertifiedStage(constraints, data, profile.report, options);
  profile.optimality_certified = profile.uncertified_stage < 0;

  std::ostringstream message;
  message.precision(8);
  if (!std::isfinite(profile.duration)) {
    profile.message = "only b = 0 at two consecutive points is feasible: no motion of finite duration";
    return profile;
  }
  const std::optional<double> time_limit = totalTimeLimit(constraints, data);
  profile.exceeds_t_catch = time_limit.has_value() && profile.duration > *time_limit * (1.0 + 1e-12);
  profile.feasible = !profile.exceeds_t_catch;
  message << (profile.optimality_certified ? "time-optimal (greedy pass, certified): T = "
                                           : "greedy pass, time-optimality NOT certified (interval " +
                                                 std::to_string(profile.uncertified_stage) + "): T = ")
          << profile.duration << " s";
  if (time_limit.has_value()) {
    if (profile.exceeds_t_catch) {
      message << (profile.optimality_certified ? " is the least time on this grid and exceeds T_catch = "
                                               : " exceeds T_catch = ")
              << *time_limit << (profile.optimality_certified ? " s: infeasible" : " s: verdict open");
    } else {
      message << " <= T_catch = " << *time_limit << " s (inactive at the optimum)";
    }
  }
  profile.message = message.str();
  return profile;
}

}  // namespace catchopt
