#include "catchopt/core/path/waypoint_path.hpp"

#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace {
SplineEnd endOf(const std::optional<Eigen::VectorXd>& slope) {
  return slope ? SplineEnd::clamped(*slope) : SplineEnd::natural();
}
}  // namespace

Eigen::VectorXd WaypointPath::knotsFor(const Eigen::MatrixXd& waypoints, const Eigen::VectorXd& knots) {
  // Repeated waypoints are refused with given knots too: a path that stops
  // in joint space for a while is not what a list of waypoints means.
  Eigen::VectorXd chord = chordLengthKnots(waypoints);
  return knots.size() == 0 ? chord : knots;
}

Eigen::VectorXd WaypointPath::chordLengthKnots(const Eigen::MatrixXd& waypoints) {
  const Eigen::Index count = waypoints.rows();
  if (count < 2) throw InputError("waypoints: need at least 2 waypoints");
  if (!waypoints.allFinite()) throw InputError("waypoints: every value must be finite");
  Eigen::VectorXd knots(count);
  knots(0) = 0.0;
  for (Eigen::Index k = 1; k < count; ++k) {
    const double chord = (waypoints.row(k) - waypoints.row(k - 1)).norm();
    if (!(chord > 0.0)) {
      throw InputError("waypoints: waypoint " + std::to_string(k + 1) + " repeats waypoint " + std::to_string(k) +
                       " (zero chord)");
    }
    knots(k) = knots(k - 1) + chord;
  }
  knots /= knots(count - 1);
  knots(count - 1) = 1.0;
  return knots;
}

WaypointPath::WaypointPath(const Eigen::MatrixXd& waypoints, const Eigen::VectorXd& knots,
                           const std::optional<Eigen::VectorXd>& dq_start,
                           const std::optional<Eigen::VectorXd>& dq_end)
    : KnotSplinePath(knotsFor(waypoints, knots), waypoints, endOf(dq_start), endOf(dq_end)) {}

}  // namespace catchopt
