#include "half_plane.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace catchopt::detail::reachability {

namespace {

// Scales a row so that its largest coefficient is 1 in magnitude: the zero
// test below is then relative, whatever the units of the limit (Nm, rad/s^2).
void pushScaled(double alpha, double beta, double gamma, LimitRef source, double zero_tolerance,
                std::vector<HalfPlane>& rows) {
  const double scale = std::max(std::abs(alpha), std::abs(beta));
  HalfPlane row;
  row.source = source;
  if (scale > 0.0) {
    row.alpha = alpha / scale;
    row.beta = beta / scale;
    row.gamma = gamma / scale;
    if (std::abs(row.alpha) < zero_tolerance) row.alpha = 0.0;
    if (std::abs(row.beta) < zero_tolerance) row.beta = 0.0;
  } else {
    row.gamma = gamma;  // 0 <= gamma: a limit that holds or fails whatever b is
  }
  rows.push_back(row);
}

void addSources(std::vector<LimitRef>& list, const LimitRef* a, const LimitRef* b) {
  if (a != nullptr) list.push_back(*a);
  if (b != nullptr) list.push_back(*b);
}

}  // namespace

StageConstraints::StageConstraints(const PathConstraintSet& set, const PathParameterData& data)
    : constraints(set) {
  canonical.resize(static_cast<std::size_t>(rowsPerInterval(set, data)));
  rows.reserve(2 * canonical.size());
}

void stageHalfPlanes(const PathParameterData& data, int i, double zero_tolerance, StageConstraints& stage) {
  stage.rows.clear();
  const double h = 1.0 / (2.0 * data.ds);
  for (const auto& constraint : stage.constraints) {
    const std::span<IntervalRow> canonical(stage.canonical.data(),
                                           static_cast<std::size_t>(constraint->rowsPerInterval(data)));
    if (canonical.empty()) continue;
    constraint->intervalRows(data, i, canonical);
    for (const IntervalRow& row : canonical) {
      // A_a (y - x) / (2 ds) + A_b0 x + A_b1 y + offset = alpha x + beta y + offset.
      const double alpha = row.b0 - row.a * h;
      const double beta = row.b1 + row.a * h;
      if (row.upper < kInfinity) pushScaled(alpha, beta, row.upper - row.offset, row.upper_source, zero_tolerance, stage.rows);
      if (row.lower > -kInfinity) {
        pushScaled(-alpha, -beta, row.offset - row.lower, row.lower_source, zero_tolerance, stage.rows);
      }
    }
  }
}

PointBounds pointBounds(const PathConstraintSet& constraints, const PathParameterData& data, int i,
                        bool with_boundary) {
  const PointBound own = pointBound(constraints, data, i);
  PointBounds bounds;
  bounds.interval = BInterval{own.lower,
                              own.upper >= kInfinity ? std::numeric_limits<double>::infinity() : own.upper};
  bounds.lower_source = own.lower_source;
  bounds.upper_source = own.upper_source;
  if (!with_boundary) return bounds;
  double fixed = 0.0;
  if (i == 0) {
    fixed = data.b_init;
  } else if (i == data.num_points - 1 && data.b_end.has_value()) {
    fixed = *data.b_end;
  } else {
    return bounds;
  }
  bounds.interval.lower = fixed;
  bounds.lower_source = {LimitKind::kBoundary, -1};
  if (fixed <= bounds.interval.upper) {
    bounds.interval.upper = fixed;
    bounds.upper_source = {LimitKind::kBoundary, -1};
  }
  return bounds;
}

void projectStage(const std::vector<HalfPlane>& rows, const PointBounds& x_box, const PointBounds& y_box, bool keep_x,
                  double zero_tolerance, double tolerance, ProjectionWorkspace& workspace, Projection& out) {
  const PointBounds& u_box = keep_x ? y_box : x_box;  // eliminated
  const PointBounds& v_box = keep_x ? x_box : y_box;  // kept
  workspace.upper.clear();
  workspace.lower.clear();
  out.lower_sources.clear();
  out.upper_sources.clear();
  out.contradiction_sources.clear();

  double lower = v_box.interval.lower;
  double upper = v_box.interval.upper;
  const LimitRef* lower_from[2] = {&v_box.lower_source, nullptr};
  const LimitRef* upper_from[2] = {&v_box.upper_source, nullptr};
  const LimitRef* contradiction[2] = {nullptr, nullptr};

  // cv v <= rhs, from one row or from the sum of two (Fourier-Motzkin).
  // coefficient_scale: |cv| at or below zero_tolerance times it is a zero
  // (round-off of a cancellation); rhs_scale: the size of the terms of rhs.
  auto bound = [&](double cv, double rhs, double coefficient_scale, double rhs_scale, const LimitRef* a,
                   const LimitRef* b) {
    if (cv > zero_tolerance * coefficient_scale) {
      const double value = rhs / cv;
      if (value < upper) {
        upper = value;
        upper_from[0] = a;
        upper_from[1] = b;
      }
    } else if (cv < -zero_tolerance * coefficient_scale) {
      const double value = rhs / cv;
      if (value > lower) {
        lower = value;
        lower_from[0] = a;
        lower_from[1] = b;
      }
    } else if (rhs < -tolerance * std::max(1.0, rhs_scale) && contradiction[0] == nullptr) {
      // Parallel rows (or a constant row) that leave no room whatever v is.
      contradiction[0] = a;
      contradiction[1] = b;
    }
  };

  for (const HalfPlane& row : rows) {
    const double cu = keep_x ? row.beta : row.alpha;
    const double cv = keep_x ? row.alpha : row.beta;
    if (cu > 0.0) {
      workspace.upper.push_back({cv / cu, row.gamma / cu, &row.source});
    } else if (cu < 0.0) {
      workspace.lower.push_back({cv / -cu, row.gamma / -cu, &row.source});
    } else {
      bound(cv, row.gamma, 1.0, std::abs(row.gamma), &row.source, nullptr);
    }
  }
  if (std::isfinite(u_box.interval.upper)) {
    workspace.upper.push_back({0.0, u_box.interval.upper, &u_box.upper_source});
  }
  workspace.lower.push_back({0.0, -u_box.interval.lower, &u_box.lower_source});

  // Every pair (u <= ..., -u <= ...) adds to a bound on v; together these are
  // exactly the projection (Fourier-Motzkin; each pair is a candidate vertex
  // of the polygon, so this is vertex enumeration in O(|upper| |lower|)).
  for (const EliminationRow& p : workspace.upper) {
    for (const EliminationRow& q : workspace.lower) {
      bound(p.coefficient + q.coefficient, p.rhs + q.rhs, std::abs(p.coefficient) + std::abs(q.coefficient),
            std::abs(p.rhs) + std::abs(q.rhs), p.source, q.source);
    }
  }

  const double slack = tolerance * std::max({1.0, std::abs(lower), std::isfinite(upper) ? std::abs(upper) : 0.0});
  out.empty = contradiction[0] != nullptr || lower > upper + slack;
  if (!out.empty && lower > upper) lower = upper;  // touching within tolerance: one point
  out.interval = BInterval{lower, upper};
  if (!out.empty) return;
  if (contradiction[0] != nullptr) {
    addSources(out.contradiction_sources, contradiction[0], contradiction[1]);
  } else {
    addSources(out.lower_sources, lower_from[0], lower_from[1]);
    addSources(out.upper_sources, upper_from[0], upper_from[1]);
  }
}

}  // namespace catchopt::detail::reachability
