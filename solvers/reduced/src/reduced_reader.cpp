// The programme in b alone read from a path-parameter problem's numbers
// (reduced_internal.hpp, ReducedReader).
//
// Read directly from the constraint kinds rather than through the conic
// view: the view's update also validates the data (the problem's update
// has), records its layout and writes every cone row, which measured on
// bench_conic's default problem at N = 50 took three times the reduced
// iteration of a warm solve. The rows and their pruning are the view's
// (conic_program.hpp, file comment): each interval's rows cut one polygon P
// out of the box of the point bounds in (b_i, b_{i+1}); a row strictly
// slack at every vertex of P is slack on P and is dropped, and an empty or
// unbounded P keeps every row.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "catchopt/problems/conic_program.hpp"
#include "reduced_internal.hpp"

namespace catchopt::detail::reduced {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The box edge standing in for an absent upper bound on b (as the view's).
constexpr double kArtificialBound = 1e9;
}  // namespace

void ReducedReader::build(const PathParameterData& data, const PathObjectiveSpec& objective,
                          const PathConstraintSet& constraints, ReducedProgram& out) {
  objective_ = objective;
  constraints_ = constraints;
  num_points_ = data.num_points;
  num_joints_ = data.numJoints();
  rows_per_interval_ = rowsPerInterval(constraints_, data);
  const auto sides = static_cast<std::size_t>(2 * rows_per_interval_);
  interval_rows_.resize(static_cast<std::size_t>(rows_per_interval_));
  planes_.reserve(sides);
  polygon_.reserve(2 * sides + 8);
  clipped_.reserve(2 * sides + 8);
  supporting_.reserve(sides);
  undecided_.reserve(sides);
  supported_.assign(sides * static_cast<std::size_t>(std::max(num_points_ - 1, 0)), 0);
  out.point.clear();
  for (int i = 1; i < num_points_; ++i) {
    if (i < num_points_ - 1 || !data.b_end) out.point.push_back(i);
  }
  out.n = static_cast<int>(out.point.size());
  out.intervals.assign(static_cast<std::size_t>(num_points_ - 1), Interval{});
  out.sides_per_interval = static_cast<int>(sides);
  const std::size_t capacity = sides * static_cast<std::size_t>(num_points_ - 1);
  out.rows.reserve(capacity);
  out.row_interval.reserve(capacity);
  out.row_side.reserve(capacity);
  out.lower.resize(out.n);
  out.upper.resize(out.n);
  tau_coef_.resize(num_joints_, 2);
  tau_offset_.resize(num_joints_);
  refill(data, out);
}

bool ReducedReader::refill(const PathParameterData& data, ReducedProgram& out) {
  const int N = data.num_points;
  if (N != num_points_ || data.numJoints() != num_joints_ || rowsPerInterval(constraints_, data) != rows_per_interval_ ||
      out.n != (data.b_end ? N - 2 : N - 1)) {
    return false;
  }
  out.ds = data.ds;
  out.alpha = objective_.timeWeight();
  out.beta = objective_.energyWeight();
  const std::optional<double> limit = totalTimeLimit(constraints_, data);
  out.has_t_catch = limit.has_value();
  out.t_catch = limit.value_or(0.0);
  out.crossed = false;
  for (int j = 0; j < out.n; ++j) {
    const PointBound bound = pointBound(constraints_, data, out.point[static_cast<std::size_t>(j)]);
    out.lower[j] = std::max(bound.lower, 0.0);
    out.upper[j] = bound.upper < kInfinity ? bound.upper : kInf;
  }
  out.rows.clear();
  out.row_interval.clear();
  out.row_side.clear();
  for (int i = 0; i < N - 1; ++i) {
    Interval& interval = out.intervals[static_cast<std::size_t>(i)];
    interval = Interval{};
    double lo[2], hi[2];
    bool artificial[2];
    for (int k = 0; k < 2; ++k) {
      const int point = i + k;
      const bool fixed = point == 0 || (point == N - 1 && data.b_end);
      interval.var[k] = fixed ? -1 : point - 1;  // the free points are 1 .. n
      interval.fixed_b[k] = point == 0 ? data.b_init : data.b_end.value_or(0.0);
      lo[k] = fixed ? interval.fixed_b[k] : out.lower[point - 1];
      hi[k] = fixed ? interval.fixed_b[k] : std::min(out.upper[point - 1], kArtificialBound);
      artificial[k] = !fixed && !(out.upper[point - 1] < kInf);
    }
    if (out.beta > 0.0) energyTerms(data, i, interval);
    intervalPlanes(data, i);
    supportingPlanes(i, lo, hi, artificial);
    rememberSupport(i);
    emitPlanes(i, interval, out);
  }
  for (int j = 0; j < out.n; ++j) out.crossed = out.crossed || out.lower[j] > out.upper[j];
  return true;
}

void ReducedReader::intervalPlanes(const PathParameterData& data, int i) {
  std::size_t k = 0;
  for (const auto& constraint : constraints_) {
    const int count = constraint->rowsPerInterval(data);
    if (count == 0) continue;
    constraint->intervalRows(data, i, std::span<IntervalRow>(interval_rows_.data() + k, static_cast<std::size_t>(count)));
    k += static_cast<std::size_t>(count);
  }
  planes_.clear();
  const double ds = data.ds;
  for (const IntervalRow& row : interval_rows_) {
    // a = (b_{i+1} - b_i) / (2 ds) substituted; each side scaled to unit norm.
    const double c0 = row.b0 - row.a / (2.0 * ds), c1 = row.b1 + row.a / (2.0 * ds);
    const double norm = std::sqrt(c0 * c0 + c1 * c1), scale = norm > 0.0 ? 1.0 / norm : 1.0;
    if (row.upper < kInfinity) planes_.push_back({scale * c0, scale * c1, scale * (row.upper - row.offset)});
    if (row.lower > -kInfinity) planes_.push_back({-scale * c0, -scale * c1, scale * (row.offset - row.lower)});
  }
}

void ReducedReader::supportingPlanes(int i, const double lo[2], const double hi[2], const bool artificial[2]) {
  supporting_.clear();
  const int count = static_cast<int>(planes_.size());
  const std::span<char> previous(supported_.data() + static_cast<std::size_t>(i) * sides(), sides());
  const auto keepAll = [&] {
    for (int r = 0; r < count; ++r) supporting_.push_back(r);
  };
  if (!(lo[0] <= hi[0]) || !(lo[1] <= hi[1])) return keepAll();
  // Sutherland-Hodgman: the box clipped by every half-plane that cuts it,
  // those that supported the last sample's polygon first (the polygon then
  // shrinks to nearly its final shape at once). A plane strictly slack, with
  // the margin below, at every vertex of a polygon that contains the final
  // one is dropped at once; only the others are tested at the end.
  polygon_.clear();
  for (const Vertex v : {Vertex{lo[0], lo[1]}, Vertex{hi[0], lo[1]}, Vertex{hi[0], hi[1]}, Vertex{lo[0], hi[1]}}) {
    polygon_.push_back(v);
  }
  undecided_.clear();
  double extent = kInf;  // of the polygon after the first group: >= the final one's
  for (const bool first : {true, false}) {
    for (int r = 0; r < count; ++r) {
      if ((previous[static_cast<std::size_t>(r)] != 0) != first) continue;
      const HalfPlane& plane = planes_[static_cast<std::size_t>(r)];
      const auto excess = [&](const Vertex& v) { return plane.c0 * v.x0 + plane.c1 * v.x1 - plane.rhs; };
      double worst = -kInf;
      for (const Vertex& v : polygon_) worst = std::max(worst, excess(v));
      if (worst < -1e-9 * (extent + std::abs(plane.rhs))) continue;  // slack on the final polygon too
      undecided_.push_back(r);
      if (worst > 0.0 && !clip(plane)) return keepAll();  // empty: infeasible here, every row
    }
    if (first) extent = polygonExtent();
  }
  for (const Vertex& v : polygon_) {
    if ((artificial[0] && v.x0 >= 0.5 * kArtificialBound) || (artificial[1] && v.x1 >= 0.5 * kArtificialBound)) {
      return keepAll();
    }
  }
  extent = polygonExtent();
  // Kept unless strictly slack at every vertex, with the view's margin.
  for (const int r : undecided_) {
    const HalfPlane& plane = planes_[static_cast<std::size_t>(r)];
    const double margin = 1e-9 * (extent + std::abs(plane.rhs));
    double worst = -kInf;
    for (const Vertex& v : polygon_) worst = std::max(worst, plane.c0 * v.x0 + plane.c1 * v.x1 - plane.rhs);
    if (worst >= -margin) supporting_.push_back(r);
  }
  std::sort(supporting_.begin(), supporting_.end());
}

bool ReducedReader::clip(const HalfPlane& plane) {
  clipByHalfPlane(polygon_, plane.c0, plane.c1, plane.rhs, clipped_);
  std::swap(polygon_, clipped_);
  return !polygon_.empty();
}

double ReducedReader::polygonExtent() const {
  double extent = 1.0;
  for (const Vertex& v : polygon_) extent = std::max({extent, std::abs(v.x0), std::abs(v.x1)});
  return extent;
}

void ReducedReader::rememberSupport(int i) {
  const std::span<char> flags(supported_.data() + static_cast<std::size_t>(i) * sides(), sides());
  std::fill(flags.begin(), flags.end(), 0);
  for (const int r : supporting_) flags[static_cast<std::size_t>(r)] = 1;
}

void ReducedReader::emitPlanes(int i, const Interval& interval, ReducedProgram& out) {
  for (const int r : supporting_) {
    const HalfPlane& plane = planes_[static_cast<std::size_t>(r)];
    // The constant ends moved to the right-hand side.
    double c[2] = {plane.c0, plane.c1}, rhs = plane.rhs;
    for (int k = 0; k < 2; ++k) {
      if (interval.var[k] < 0) {
        rhs -= c[k] * interval.fixed_b[k];
        c[k] = 0.0;
      }
    }
    if (interval.var[0] >= 0 && interval.var[1] >= 0) {
      out.rows.push_back({interval.var[0], interval.var[1], c[0], c[1], rhs});
      out.row_interval.push_back(i);
      out.row_side.push_back(r);
      continue;
    }
    // One free end: c b_j <= rhs is a bound; none: 0 <= rhs.
    const int k = interval.var[0] >= 0 ? 0 : 1;
    const int j = interval.var[k];
    if (j >= 0 && c[k] > 0.0) {
      out.upper[j] = std::min(out.upper[j], rhs / c[k]);
    } else if (j >= 0 && c[k] < 0.0) {
      out.lower[j] = std::max(out.lower[j], rhs / c[k]);
    } else if (rhs < -1e-12 * (1.0 + std::abs(plane.rhs))) {
      out.crossed = true;
    }
  }
}

void ReducedReader::energyTerms(const PathParameterData& data, int i, Interval& interval) const {
  // The energy's torque, affine in (b_i, b_{i+1}), as the conic view states it.
  intervalEnergyTorque(data, i, tau_coef_, tau_offset_);
  // v = tau / tau_max = o + g0 u0 + g1 u1 (constant ends folded into o):
  // q = ||v||^2 = q0 + 2 l^T u + u^T Q u.
  for (int j = 0; j < num_joints_; ++j) {
    const double inv = 1.0 / data.tau_max[j];
    double o = tau_offset_[j], g[2];
    for (int k = 0; k < 2; ++k) {
      const bool free = interval.var[k] >= 0;
      if (!free) o += tau_coef_(j, k) * interval.fixed_b[k];
      g[k] = free ? inv * tau_coef_(j, k) : 0.0;
    }
    o *= inv;
    interval.q0 += o * o;
    interval.l[0] += o * g[0];
    interval.l[1] += o * g[1];
    interval.Q[0] += g[0] * g[0];
    interval.Q[1] += g[0] * g[1];
    interval.Q[2] += g[1] * g[1];
  }
}

}  // namespace catchopt::detail::reduced
