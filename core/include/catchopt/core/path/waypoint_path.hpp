#pragma once
// WaypointPath: the C2 cubic spline (KnotSplinePath) through a user's joint
// configurations Q_0..Q_{N-1}, N >= 2.
//
// Knots: the normalized cumulative chord length
//   s_0 = 0,  s_k = sum_{i<k} ||Q_{i+1} - Q_i|| / sum_i ||Q_{i+1} - Q_i||,
// (Euclidean norm in joint space [rad]) unless the caller gives its own; the
// chord length keeps ||q'(s)|| close to the total path length, so that the
// path speed s' means about the same along the whole path (uniform knots
// would make q' large on long segments and small on short ones, a poor
// scaling for the path-parameter problem). Ends natural (q'' = 0) unless a
// tangent q'(0) or q'(1) = dq/ds is given.

#include <Eigen/Core>
#include <optional>

#include "catchopt/core/path/knot_spline_path.hpp"

namespace catchopt {

class WaypointPath : public KnotSplinePath {
 public:
  /// waypoints: N x n (row k = Q_k); knots: empty for chord length, else dim
  /// N, strictly increasing from 0 to 1; dq_start, dq_end: dim n or unset
  /// (natural end). Throws InputError (one line) on repeated waypoints (zero
  /// chord), non-increasing knots, wrong sizes or non-finite values.
  WaypointPath(const Eigen::MatrixXd& waypoints, const Eigen::VectorXd& knots = {},
               const std::optional<Eigen::VectorXd>& dq_start = std::nullopt,
               const std::optional<Eigen::VectorXd>& dq_end = std::nullopt);

  /// The normalized cumulative chord length of the rows of waypoints (N >= 2).
  /// Throws InputError naming the first pair of coinciding waypoints (1-based).
  static Eigen::VectorXd chordLengthKnots(const Eigen::MatrixXd& waypoints);

 private:
  static Eigen::VectorXd knotsFor(const Eigen::MatrixXd& waypoints, const Eigen::VectorXd& knots);
};

}  // namespace catchopt
