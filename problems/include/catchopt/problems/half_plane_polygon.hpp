#pragma once
// One step of Sutherland-Hodgman clipping in the plane (b_i, b_{i+1}) of an
// interval: the rows of every constraint kind on interval i are half-planes
// there, and the conic view (conic_program.hpp) and the reduced backend both
// cut the box of the point bounds by them to find which rows support the
// feasible polygon.
#include <vector>

namespace catchopt {

struct PlaneVertex {
  double x0 = 0.0, x1 = 0.0;
};

/// The part of the convex polygon (vertices in order) where
/// c0 x0 + c1 x1 <= rhs, written to clipped (emptied first; its capacity is
/// kept, so a reserved vector does not allocate). Empty if nothing is left.
inline void clipByHalfPlane(const std::vector<PlaneVertex>& polygon, double c0, double c1, double rhs,
                            std::vector<PlaneVertex>& clipped) {
  const auto excess = [&](const PlaneVertex& v) { return c0 * v.x0 + c1 * v.x1 - rhs; };
  clipped.clear();
  const std::size_t n = polygon.size();
  for (std::size_t v = 0; v < n; ++v) {
    const PlaneVertex& p = polygon[v];
    const PlaneVertex& q = polygon[(v + 1) % n];
    const double dp = excess(p), dq = excess(q);
    if (dp <= 0.0) clipped.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      const double t = dp / (dp - dq);
      clipped.push_back({p.x0 + t * (q.x0 - p.x0), p.x1 + t * (q.x1 - p.x1)});
    }
  }
}

}  // namespace catchopt
