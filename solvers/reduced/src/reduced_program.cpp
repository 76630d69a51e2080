// The programme in b alone, read from the conic view, and its interval terms
// (reduced_internal.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "reduced_internal.hpp"

namespace catchopt::detail::reduced {

// phi(u) = w p(u) / sig(u),  w = 2 ds,  p = alpha + beta q(u),
// q = q0 + 2 l^T u + u^T Q u,  sig = sqrt(u0) + sqrt(u1).
// With p_k = dp/du_k = 2 beta (l + Q u)_k, p_kl = 2 beta Q_kl and
// s_k = dsig/du_k = 1 / (2 sqrt(u_k)), s_kk = -s_k / (2 u_k) (s_kl = 0, k != l):
//   dphi/du_k      = w (p_k / sig - p s_k / sig^2)
//   d2phi/du_k du_l = w (p_kl / sig - (p_k s_l + p_l s_k) / sig^2
//                        + 2 p s_k s_l / sig^3 - p s_kl / sig^2).
// A constant end has s_k = s_kk = 0 and l_k = Q_k. = 0: its derivatives
// vanish and only the free end's are read.
TermDerivatives intervalTerm(const Interval& interval, const double u[2], double ds, double alpha, double beta) {
  double root[2], s[2], skk[2];
  for (int k = 0; k < 2; ++k) {
    root[k] = std::sqrt(std::max(u[k], 0.0));
    const bool free = interval.var[k] >= 0;
    s[k] = free ? 0.5 / root[k] : 0.0;
    skk[k] = free ? -0.5 * s[k] / u[k] : 0.0;
  }
  const double* Q = interval.Q;
  const double Qu0 = Q[0] * u[0] + Q[1] * u[1], Qu1 = Q[1] * u[0] + Q[2] * u[1];
  const double q = interval.q0 + 2.0 * (interval.l[0] * u[0] + interval.l[1] * u[1]) + u[0] * Qu0 + u[1] * Qu1;
  const double p = alpha + beta * q;
  const double pk[2] = {2.0 * beta * (interval.l[0] + Qu0), 2.0 * beta * (interval.l[1] + Qu1)};
  const double w = 2.0 * ds, sig = root[0] + root[1];
  const double inv = 1.0 / sig, inv2 = inv * inv, inv3 = inv2 * inv;
  TermDerivatives out;
  out.value = w * p * inv;
  for (int k = 0; k < 2; ++k) out.g[k] = w * (pk[k] * inv - p * s[k] * inv2);
  const auto hessian = [&](int k, int l) {
    double value = 2.0 * beta * Q[k + l] * inv - (pk[k] * s[l] + pk[l] * s[k]) * inv2 + 2.0 * p * s[k] * s[l] * inv3;
    if (k == l) value -= p * skk[k] * inv2;
    return w * value;
  };
  out.h[0] = hessian(0, 0);
  out.h[1] = hessian(0, 1);
  out.h[2] = hessian(1, 1);
  return out;
}

void ReducedReader::build(const PathConicView& view, ReducedProgram& out) {
  const ConicProgram& program = view.program();
  const PathParameterData& data = view.data();
  const int N = data.num_points;
  column_var_.assign(static_cast<std::size_t>(program.numVariables()), -1);
  out.point.clear();
  for (int i = 0; i < N; ++i) {
    if (view.bIndex(i) < 0) continue;
    column_var_[static_cast<std::size_t>(view.bIndex(i))] = static_cast<int>(out.point.size());
    out.point.push_back(i);
  }
  out.n = static_cast<int>(out.point.size());
  out.intervals.assign(static_cast<std::size_t>(N - 1), Interval{});
  // Linear rows: those on b columns only (the interval rows and the point
  // bounds; the e rows of fixed points are the cones' business), T_catch.
  const int* outer = program.G.outerIndexPtr();
  const int* inner = program.G.innerIndexPtr();
  linear_.clear();
  int two_vars = 0;
  for (int r = 0; r < program.num_linear; ++r) {
    LinearRow row{RowKind::kSkip, r};
    const bool coupling =
        std::find(program.coupling_rows.begin(), program.coupling_rows.end(), r) != program.coupling_rows.end();
    int count = 0;
    bool b_only = true;
    for (int e = outer[r]; e < outer[r + 1]; ++e) {
      b_only = b_only && column_var_[static_cast<std::size_t>(inner[e])] >= 0;
      ++count;
    }
    if (coupling) {
      row.kind = RowKind::kTCatch;
    } else if (b_only && count <= 1) {
      row.kind = RowKind::kOneVar;
    } else if (b_only && count == 2) {
      row.kind = RowKind::kTwoVars;
      ++two_vars;
    }
    linear_.push_back(row);
  }
  out.rows.assign(static_cast<std::size_t>(two_vars), Row{});
  // Energy cones: the cone whose first row holds interval i's w column.
  std::vector<int> w_interval(static_cast<std::size_t>(program.numVariables()), -1);
  for (int i = 0; i < N - 1; ++i) {
    if (view.wIndex(i) >= 0) w_interval[static_cast<std::size_t>(view.wIndex(i))] = i;
  }
  energy_.clear();
  int first = program.num_linear;
  for (const int q : program.cone_dims) {
    for (int e = outer[first]; e < outer[first + 1]; ++e) {
      const int i = w_interval[static_cast<std::size_t>(inner[e])];
      if (i >= 0) energy_.push_back({i, first + 2, q - 2});
    }
    first += q;
  }
  out.lower.resize(out.n);
  out.upper.resize(out.n);
  refill(view, out);
}

void ReducedReader::refill(const PathConicView& view, ReducedProgram& out) const {
  const ConicProgram& program = view.program();
  const PathParameterData& data = view.data();
  const int N = data.num_points;
  out.ds = data.ds;
  out.alpha = view.objectiveSpec().timeWeight();
  out.beta = view.objectiveSpec().energyWeight();
  for (int i = 0; i < N - 1; ++i) {
    Interval& interval = out.intervals[static_cast<std::size_t>(i)];
    interval = Interval{};
    for (int k = 0; k < 2; ++k) {
      const int column = view.bIndex(i + k);
      interval.var[k] = column >= 0 ? column_var_[static_cast<std::size_t>(column)] : -1;
      interval.fixed_b[k] = i + k == 0 ? data.b_init : (data.b_end ? *data.b_end : 0.0);
    }
  }
  const int* outer = program.G.outerIndexPtr();
  const int* inner = program.G.innerIndexPtr();
  const double* value = program.G.valuePtr();
  const auto var = [&](int e) { return column_var_[static_cast<std::size_t>(inner[e])]; };
  out.lower.setZero();
  out.upper.setConstant(std::numeric_limits<double>::infinity());
  out.crossed = false;
  out.has_t_catch = false;
  std::size_t k = 0;
  for (const LinearRow& row : linear_) {
    const double rhs = program.h[row.row];
    const int begin = outer[row.row], end = outer[row.row + 1];
    if (row.kind == RowKind::kTCatch) {
      out.has_t_catch = true;
      out.t_catch = rhs;
    } else if (row.kind == RowKind::kTwoVars) {
      out.rows[k++] = {var(begin), var(begin + 1), value[begin], value[begin + 1], rhs};
    } else if (row.kind == RowKind::kOneVar) {
      // c b_j <= rhs: a bound on b_j (a constant row 0 <= rhs if c = 0).
      const double c = end > begin ? value[begin] : 0.0;
      if (c > 0.0) {
        out.upper[var(begin)] = std::min(out.upper[var(begin)], rhs / c);
      } else if (c < 0.0) {
        out.lower[var(begin)] = std::max(out.lower[var(begin)], rhs / c);
      } else if (rhs < 0.0) {
        out.crossed = true;
      }
    }
  }
  for (int j = 0; j < out.n; ++j) out.crossed = out.crossed || out.lower[j] > out.upper[j];
  // Energy rows: k v_j = h_r - G_r b, k = 2 sqrt(2 ds) (conic_program.cpp, emitCones).
  const double scale = 1.0 / (2.0 * std::sqrt(2.0 * data.ds));
  for (const EnergyCone& cone : energy_) {
    Interval& interval = out.intervals[static_cast<std::size_t>(cone.interval)];
    for (int r = cone.first_row; r < cone.first_row + cone.num_rows; ++r) {
      const double o = scale * program.h[r];
      double g[2] = {0.0, 0.0};
      for (int e = outer[r]; e < outer[r + 1]; ++e) {
        g[var(e) == interval.var[0] ? 0 : 1] = -scale * value[e];
      }
      interval.q0 += o * o;
      interval.l[0] += o * g[0];
      interval.l[1] += o * g[1];
      interval.Q[0] += g[0] * g[0];
      interval.Q[1] += g[0] * g[1];
      interval.Q[2] += g[1] * g[1];
    }
  }
}

}  // namespace catchopt::detail::reduced
