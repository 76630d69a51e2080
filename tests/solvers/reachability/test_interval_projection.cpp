// projectStage (Fourier-Motzkin) against brute-force vertex enumeration on
// random polygons, including parallel and axis-aligned rows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "half_plane.hpp"

namespace catchopt::detail::reachability {
namespace {

struct Line {
  double a, b, c;  // a x + b y <= c
};

// min and max of x (keep_x) or y over the polygon, by intersecting every
// pair of boundary lines and keeping the feasible intersection points.
bool bruteForce(const std::vector<Line>& lines, bool keep_x, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  bool any = false;
  for (std::size_t p = 0; p < lines.size(); ++p) {
    for (std::size_t q = p + 1; q < lines.size(); ++q) {
      const double det = lines[p].a * lines[q].b - lines[q].a * lines[p].b;
      if (std::abs(det) < 1e-12) continue;
      const double x = (lines[p].c * lines[q].b - lines[q].c * lines[p].b) / det;
      const double y = (lines[p].a * lines[q].c - lines[q].a * lines[p].c) / det;
      bool inside = true;
      for (const Line& line : lines) {
        if (line.a * x + line.b * y > line.c + 1e-9 * (1.0 + std::abs(line.c))) inside = false;
      }
      if (!inside) continue;
      any = true;
      const double v = keep_x ? x : y;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return any;
}

TEST(IntervalProjection, AgreesWithVertexEnumeration) {
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int nonempty = 0, empty = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<HalfPlane> rows;
    const int count = 1 + trial % 12;
    for (int k = 0; k < count; ++k) {
      HalfPlane row;
      row.alpha = unit(random);
      row.beta = unit(random);
      if (k % 5 == 3) row.alpha = 0.0;            // axis-aligned
      if (k % 7 == 4) row.beta = -row.alpha;      // parallel families
      if (k % 7 == 5 && !rows.empty()) {  // a strip with the previous row
        row.alpha = -rows.back().alpha;
        row.beta = -rows.back().beta;
      }
      const double scale = std::max(std::abs(row.alpha), std::abs(row.beta));
      if (scale == 0.0) continue;
      row.alpha /= scale;
      row.beta /= scale;
      row.gamma = 1.5 * unit(random) + 0.5;
      row.source = {LimitKind::kTorqueMax, k};
      rows.push_back(row);
    }
    PointBounds x_box, y_box;
    x_box.interval = {0.0, 2.0 + unit(random)};
    y_box.interval = {0.0, 2.0 + unit(random)};
    for (const bool keep_x : {true, false}) {
      Projection projection;
      ProjectionWorkspace workspace;
      projectStage(rows, x_box, y_box, keep_x, 1e-12, 1e-12, workspace, projection);
      std::vector<Line> lines;
      for (const HalfPlane& row : rows) lines.push_back({row.alpha, row.beta, row.gamma});
      lines.push_back({1, 0, x_box.interval.upper});
      lines.push_back({-1, 0, -x_box.interval.lower});
      lines.push_back({0, 1, y_box.interval.upper});
      lines.push_back({0, -1, -y_box.interval.lower});
      double lo = 0.0, hi = 0.0;
      const bool feasible = bruteForce(lines, keep_x, lo, hi);
      if (!feasible) {
        // Brute force may miss a polygon thinner than its 1e-9 slack; the
        // projection must then be empty or of width ~0.
        if (!projection.empty) {
          EXPECT_LT(projection.interval.upper - projection.interval.lower, 1e-7);
        }
        ++empty;
        continue;
      }
      ++nonempty;
      ASSERT_FALSE(projection.empty) << "trial " << trial;
      EXPECT_NEAR(projection.interval.lower, lo, 1e-7) << "trial " << trial;
      EXPECT_NEAR(projection.interval.upper, hi, 1e-7) << "trial " << trial;
    }
  }
  EXPECT_GT(nonempty, 500);
  EXPECT_GT(empty, 100);
}

TEST(IntervalProjection, EmptyPolygonNamesTheCrossingRows) {
  // x + y <= 1 and x + y >= 3: parallel, contradictory.
  std::vector<HalfPlane> rows = {{1.0, 1.0, 1.0, {LimitKind::kTorqueMax, 0}},
                                 {-1.0, -1.0, -3.0, {LimitKind::kTorqueMin, 2}}};
  PointBounds box;
  box.interval = {0.0, 10.0};
  Projection projection;
  ProjectionWorkspace workspace;
  projectStage(rows, box, box, true, 1e-12, 1e-9, workspace, projection);
  ASSERT_TRUE(projection.empty);
  std::vector<LimitRef> all = projection.contradiction_sources;
  all.insert(all.end(), projection.lower_sources.begin(), projection.lower_sources.end());
  all.insert(all.end(), projection.upper_sources.begin(), projection.upper_sources.end());
  bool joint0 = false, joint2 = false;
  for (const LimitRef& limit : all) {
    joint0 |= limit.joint == 0;
    joint2 |= limit.joint == 2;
  }
  EXPECT_TRUE(joint0);
  EXPECT_TRUE(joint2);
}

TEST(IntervalProjection, UnboundedAboveStaysInfinite) {
  // y - x <= 1 only: x is free above, y <= x + 1.
  std::vector<HalfPlane> rows = {{-1.0, 1.0, 1.0, {LimitKind::kTorqueMax, 0}}};
  PointBounds box;  // [0, inf)
  Projection projection;
  ProjectionWorkspace workspace;
  projectStage(rows, box, box, true, 1e-12, 1e-9, workspace, projection);
  ASSERT_FALSE(projection.empty);
  EXPECT_EQ(projection.interval.lower, 0.0);
  EXPECT_TRUE(std::isinf(projection.interval.upper));
}

}  // namespace
}  // namespace catchopt::detail::reachability
