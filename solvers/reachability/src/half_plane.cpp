#include "half_plane.hpp"

#include <algorithm>
#include <cmath>

namespace catchopt::reachability {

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

}  // namespace

void stageHalfPlanes(const PathParameterData& data, int i, double zero_tolerance, std::vector<HalfPlane>& rows) {
  rows.clear();
  const double h = 1.0 / (2.0 * data.ds);
  const int nq = data.numJoints();
  for (int j = 0; j < nq; ++j) {
    // tau = m (y - x) / (2 ds) + c (x + y) / 2 + g = alpha x + beta y + g.
    const double m = data.m_mid(j, i);
    const double c = data.c_mid(j, i);
    const double g = data.g_mid(j, i);
    const double alpha = 0.5 * c - m * h;
    const double beta = 0.5 * c + m * h;
    pushScaled(alpha, beta, data.tau_max[j] - g, {LimitKind::kTorqueMax, j}, zero_tolerance, rows);
    pushScaled(-alpha, -beta, g - data.tau_min[j], {LimitKind::kTorqueMin, j}, zero_tolerance, rows);
  }
  if (data.acceleration_limit.size() > 0) {
    for (int j = 0; j < nq; ++j) {
      // qdd = q' a + q'' (x + y) / 2, the same affine form with (q', q'', 0).
      const double dq = data.dq_mid(j, i);
      const double ddq = data.ddq_mid(j, i);
      const double alpha = 0.5 * ddq - dq * h;
      const double beta = 0.5 * ddq + dq * h;
      const double limit = data.acceleration_limit[j];
      pushScaled(alpha, beta, limit, {LimitKind::kAccelerationMax, j}, zero_tolerance, rows);
      pushScaled(-alpha, -beta, limit, {LimitKind::kAccelerationMin, j}, zero_tolerance, rows);
    }
  }
}

PointBounds pointBounds(const PathParameterData& data, int i, bool with_boundary) {
  PointBounds bounds;
  bounds.interval = BInterval{};
  if (data.velocity_limit.size() > 0) {
    for (int j = 0; j < data.numJoints(); ++j) {
      const double dq = data.dq_grid(j, i);
      if (dq == 0.0) continue;  // the joint does not move here: no bound on b
      const double limit = data.velocity_limit[j] * data.velocity_limit[j] / (dq * dq);
      if (limit < bounds.interval.upper) {
        bounds.interval.upper = limit;
        bounds.upper_source = {LimitKind::kVelocity, j};
      }
    }
  }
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
  auto add = [](std::vector<LimitRef>& list, const LimitRef* a, const LimitRef* b) {
    if (a != nullptr) list.push_back(*a);
    if (b != nullptr) list.push_back(*b);
  };
  if (contradiction[0] != nullptr) {
    add(out.contradiction_sources, contradiction[0], contradiction[1]);
  } else {
    add(out.lower_sources, lower_from[0], lower_from[1]);
    add(out.upper_sources, upper_from[0], upper_from[1]);
  }
}

}  // namespace catchopt::reachability
