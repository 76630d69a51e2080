// The primal-dual interior-point method on the programme in b alone
// (reduced_internal.hpp):
//   min f(x) s.t. a_k^T x <= r_k (+ slack s_k, multiplier z_k),
//                 lower <= x <= upper (strictly inside: x - lower and
//                 upper - x are the slacks, multipliers zl, zu),
//                 T(x) <= t_catch (+ slack st, multiplier zt),
// with f and T sums of convex interval terms. The iterate keeps x inside
// its bounds (so b > 0 and f is defined) and lets the rows' slacks start
// infeasible. Newton on the perturbed KKT conditions (Nocedal and Wright,
// sec. 19.2 / 16.6), the rows' and bounds' slacks and multipliers eliminated:
//   [ M    g        ] [dx ]   [ rhs                 ]
//   [ g^T  -st / zt ] [dzt] = [ -r_pt + r_ct / zt   ],
//   M = H + A^T S^-1 Z A + Zl / Sl + Zu / Su,
// H the Hessian of f + zt T: tridiagonal (each term couples b_i, b_{i+1}),
// as is A^T S^-1 Z A (each row does); g = grad T, the one dense row, stays a
// border solved by block elimination with M's LDL^T (eliminating dzt
// instead would add (zt / st) g g^T, whose weight grows without bound as
// T_catch becomes active: with Sherman-Morrison on it the dual residual rose
// from 1e-8 again once the T_catch slack fell below 1e-10, and the energy
// problems with an active T_catch ran to the iteration limit). Mehrotra's
// predictor-corrector (Mehrotra, SIAM J. Optim. 1992) picks the centring
// sigma = (mu_aff / mu)^3 and adds the second-order term ds_aff dz_aff; one
// factorization, two solves per iteration (three with T_catch); separate
// step lengths for the primal and the dual point, each step_fraction of the
// way to the boundary (reduced_iteration.cpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "reduced_internal.hpp"

namespace catchopt::detail::reduced {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

void ReducedInteriorPoint::prepare(const ReducedProgram& p) {
  const Eigen::Index n = p.n, m = static_cast<Eigen::Index>(p.rows.capacity());
  for (Eigen::VectorXd* v : {&x_, &zl_, &zu_, &dx_, &dzl_, &dzu_, &rcl_, &rcu_, &rd_,
                             &grad_f_, &grad_t_, &hd_, &md_, &ld_, &rhs_, &y_, &v_, &x_trial_}) {
    v->setZero(n);
  }
  for (Eigen::VectorXd* v : {&he_, &me_, &le_}) v->setZero(std::max<Eigen::Index>(n - 1, 0));
  for (Eigen::VectorXd* v : {&s_, &z_, &ds_, &dz_, &rc_, &rp_}) v->setZero(m);
  kept_z_.setZero(static_cast<Eigen::Index>(p.intervals.size()) * p.sides_per_interval);
  kept_keys_.clear();
  kept_keys_.reserve(p.rows.capacity());
  has_duals_ = false;
}

void ReducedInteriorPoint::keepRowMultipliers(const ReducedProgram& p) {
  for (const int key : kept_keys_) kept_z_[key] = 0.0;
  kept_keys_.clear();
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    kept_keys_.push_back(rowKey(p, k));
    kept_z_[kept_keys_.back()] = z_[static_cast<Eigen::Index>(k)];
  }
}

void ReducedInteriorPoint::evaluate(const ReducedProgram& p, const Eigen::VectorXd& x, bool derivatives) {
  f_ = 0.0;
  t_ = 0.0;
  if (derivatives) {
    grad_f_.setZero();
    grad_t_.setZero();
    hd_.setZero();
    he_.setZero();
  }
  const bool objective = p.alpha > 0.0 || p.beta > 0.0;
  for (const Interval& interval : p.intervals) {
    double u[2];
    for (int k = 0; k < 2; ++k) u[k] = interval.var[k] >= 0 ? x[interval.var[k]] : interval.fixed_b[k];
    const TermDerivatives term = objective ? intervalTerm(interval, u, p.ds, p.alpha, p.beta) : TermDerivatives{};
    const TermDerivatives time = p.has_t_catch ? intervalTerm(interval, u, p.ds, 1.0, 0.0) : TermDerivatives{};
    f_ += term.value;
    t_ += time.value;
    if (!derivatives) continue;
    for (int k = 0; k < 2; ++k) {
      const int j = interval.var[k];
      if (j < 0) continue;
      grad_f_[j] += term.g[k];
      grad_t_[j] += time.g[k];
      hd_[j] += term.h[2 * k] + zt_ * time.h[2 * k];
    }
    if (interval.var[0] >= 0 && interval.var[1] >= 0) he_[interval.var[0]] += term.h[1] + zt_ * time.h[1];
  }
}

void ReducedInteriorPoint::residuals(const ReducedProgram& p) {
  rd_ = grad_f_ - zl_ + zu_;
  if (p.has_t_catch) rd_ += zt_ * grad_t_;
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const auto e = static_cast<Eigen::Index>(k);
    rd_[row.var0] += z_[e] * row.c0;
    rd_[row.var1] += z_[e] * row.c1;
    rp_[e] = row.c0 * x_[row.var0] + row.c1 * x_[row.var1] - row.rhs + s_[e];
  }
  rpt_ = p.has_t_catch ? t_ - p.t_catch + st_ : 0.0;
}

double ReducedInteriorPoint::complementarity(const ReducedProgram& p) const {
  const auto m = static_cast<Eigen::Index>(p.rows.size());
  double sum = s_.head(m).dot(z_.head(m)) + (x_ - p.lower).dot(zl_) + (p.has_t_catch ? st_ * zt_ : 0.0);
  for (int j = 0; j < p.n; ++j) {
    if (p.upper[j] < kInf) sum += (p.upper[j] - x_[j]) * zu_[j];
  }
  return sum;
}

bool ReducedInteriorPoint::factor(const ReducedProgram& p) {
  md_ = hd_;
  me_ = he_;
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const double w = z_[static_cast<Eigen::Index>(k)] / s_[static_cast<Eigen::Index>(k)];
    md_[row.var0] += w * row.c0 * row.c0;
    md_[row.var1] += w * row.c1 * row.c1;
    me_[row.var0] += w * row.c0 * row.c1;  // var1 = var0 + 1: the rows of an interval
  }
  for (int j = 0; j < p.n; ++j) {
    md_[j] += zl_[j] / (x_[j] - p.lower[j]);
    if (p.upper[j] < kInf) md_[j] += zu_[j] / (p.upper[j] - x_[j]);
    md_[j] *= 1.0 + options_.regularization;
  }
  // LDL^T of the tridiagonal matrix: ld the pivots, le the multipliers.
  for (int j = 0; j < p.n; ++j) {
    ld_[j] = md_[j] - (j > 0 ? le_[j - 1] * me_[j - 1] : 0.0);
    if (!(ld_[j] > 0.0) || !std::isfinite(ld_[j])) return false;
    if (j + 1 < p.n) le_[j] = me_[j] / ld_[j];
  }
  if (p.has_t_catch) {
    tridiagonalSolve(grad_t_, v_);
    v_dot_g_ = grad_t_.dot(v_);
  }
  return true;
}

void ReducedInteriorPoint::tridiagonalSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) const {
  const Eigen::Index n = rhs.size();
  for (Eigen::Index j = 0; j < n; ++j) out[j] = rhs[j] - (j > 0 ? le_[j - 1] * out[j - 1] : 0.0);
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    out[j] = out[j] / ld_[j] - (j + 1 < n ? le_[j] * out[j + 1] : 0.0);
  }
}

void ReducedInteriorPoint::direction(const ReducedProgram& p) {
  rhs_ = -rd_;
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const auto e = static_cast<Eigen::Index>(k);
    const double t = (z_[e] * rp_[e] - rc_[e]) / s_[e];
    rhs_[row.var0] -= row.c0 * t;
    rhs_[row.var1] -= row.c1 * t;
  }
  for (int j = 0; j < p.n; ++j) {
    rhs_[j] -= rcl_[j] / (x_[j] - p.lower[j]);
    if (p.upper[j] < kInf) rhs_[j] += rcu_[j] / (p.upper[j] - x_[j]);
  }
  tridiagonalSolve(rhs_, dx_);
  if (p.has_t_catch) {
    // The T_catch border (file comment), with dst = (-rct - st dzt) / zt:
    // dzt = (g^T M^-1 rhs - r2) / (g^T M^-1 g + st / zt), dx = M^-1 rhs - dzt M^-1 g.
    const double r2 = -rpt_ + rct_ / zt_;
    dzt_ = (grad_t_.dot(dx_) - r2) / (v_dot_g_ + st_ / zt_);
    dx_ -= dzt_ * v_;
  }
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const auto e = static_cast<Eigen::Index>(k);
    ds_[e] = -rp_[e] - row.c0 * dx_[row.var0] - row.c1 * dx_[row.var1];
    dz_[e] = (-rc_[e] - z_[e] * ds_[e]) / s_[e];
  }
  for (int j = 0; j < p.n; ++j) {
    dzl_[j] = (-rcl_[j] - zl_[j] * dx_[j]) / (x_[j] - p.lower[j]);
    dzu_[j] = p.upper[j] < kInf ? (-rcu_[j] + zu_[j] * dx_[j]) / (p.upper[j] - x_[j]) : 0.0;
  }
  if (p.has_t_catch) dst_ = -rpt_ - grad_t_.dot(dx_);
}

ReducedInteriorPoint::Steps ReducedInteriorPoint::stepToBoundary(const ReducedProgram& p) const {
  Steps steps;
  const auto limit = [](double& step, double value, double change) {
    if (change < 0.0) step = std::min(step, -value / change);
  };
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(p.rows.size()); ++k) {
    limit(steps.primal, s_[k], ds_[k]);
    limit(steps.dual, z_[k], dz_[k]);
  }
  for (int j = 0; j < p.n; ++j) {
    limit(steps.primal, x_[j] - p.lower[j], dx_[j]);
    limit(steps.dual, zl_[j], dzl_[j]);
    if (p.upper[j] < kInf) {
      limit(steps.primal, p.upper[j] - x_[j], -dx_[j]);
      limit(steps.dual, zu_[j], dzu_[j]);
    }
  }
  if (p.has_t_catch) {
    limit(steps.primal, st_, dst_);
    limit(steps.dual, zt_, dzt_);
  }
  return steps;
}

}  // namespace catchopt::detail::reduced
