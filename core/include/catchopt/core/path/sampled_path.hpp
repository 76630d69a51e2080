#pragma once
// SampledPath: a user's own dense table q(s_k), k = 0..N-1 (N >= 4, s_k
// strictly increasing from 0 to 1, any spacing), interpolated by the C2
// cubic spline through the samples (KnotSplinePath) so that q, q' and q''
// are continuous, as the path dynamics need.
//
// Ends: not-a-knot. A dense table carries no end slopes, and a natural end
// (q'' = 0) would bend a path whose true q''(0) is not zero, an O(h^2) error
// near the ends; not-a-knot keeps the spline's O(h^4) error in q (O(h^3) in
// q', O(h^2) in q'') up to the ends (de Boor, ch. IV; h the largest spacing).

#include <Eigen/Core>

#include "catchopt/core/path/knot_spline_path.hpp"

namespace catchopt {

class SampledPath : public KnotSplinePath {
 public:
  /// s: dim N; q: N x n. Throws InputError (one line) on N < 4, non-finite
  /// values or an s that does not increase strictly from 0 to 1.
  SampledPath(const Eigen::VectorXd& s, const Eigen::MatrixXd& q);
};

}  // namespace catchopt
