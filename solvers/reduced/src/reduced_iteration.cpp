// The interior-point iteration of the reduced backend: starts, the
// predictor-corrector loop and its stopping test (reduced_algorithm.cpp has
// the Newton system).
#include <algorithm>
#include <cmath>
#include <limits>

#include "reduced_internal.hpp"

namespace catchopt::detail::reduced {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// mu this many times the cold or warm start's: the iteration diverges.
constexpr double kDivergence = 1e8;

int complementarityCount(const ReducedProgram& p) {
  int count = static_cast<int>(p.rows.size()) + p.n + (p.has_t_catch ? 1 : 0);
  for (int j = 0; j < p.n; ++j) count += p.upper[j] < kInf ? 1 : 0;
  return count;
}
}  // namespace

void ReducedInteriorPoint::coldStart(const ReducedProgram& p) {
  // The largest constant profile each interval's rows allow, b_i = b_{i+1}
  // = r / (c0 + c1) (rows with c0 + c1 > 0), halved: inside the rows where
  // their right-hand sides are positive, and of the optimum's magnitude.
  x_trial_.setConstant(kInf);
  for (const Row& row : p.rows) {
    const double sum = row.c0 + row.c1;
    if (sum > 0.0 && row.rhs > 0.0) {
      const double cap = row.rhs / sum;
      x_trial_[row.var0] = std::min(x_trial_[row.var0], cap);
      x_trial_[row.var1] = std::min(x_trial_[row.var1], cap);
    }
  }
  for (int j = 0; j < p.n; ++j) {
    const double guess = std::isfinite(x_trial_[j]) ? 0.5 * x_trial_[j] : 1.0;
    const double lo = p.lower[j], hi = p.upper[j];
    const double inner = hi < kInf ? 0.05 * (hi - lo) : 0.05 * std::max(1.0, guess);
    x_[j] = std::clamp(guess, lo + inner, hi < kInf ? hi - inner : kInf);
  }
  evaluate(p, x_, false);
  const double mu0 = std::max(std::abs(f_), 1e-6) / complementarityCount(p);
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const auto e = static_cast<Eigen::Index>(k);
    const double slack = row.rhs - row.c0 * x_[row.var0] - row.c1 * x_[row.var1];
    s_[e] = std::max(slack, 0.1 * (std::abs(row.rhs) + 1e-3));
    z_[e] = mu0 / s_[e];
  }
  for (int j = 0; j < p.n; ++j) {
    zl_[j] = mu0 / (x_[j] - p.lower[j]);
    zu_[j] = p.upper[j] < kInf ? mu0 / (p.upper[j] - x_[j]) : 0.0;
  }
  st_ = p.has_t_catch ? std::max(p.t_catch - t_, 0.1 * std::abs(p.t_catch) + 1e-6) : 0.0;
  zt_ = p.has_t_catch ? mu0 / st_ : 0.0;
}

void ReducedInteriorPoint::warmStart(const ReducedProgram& p, const Eigen::VectorXd& x) {
  // The previous point, x clipped inside its (new) bounds, the slacks
  // recomputed from the new rows and raised, with the multipliers, to
  // warm_start_push times their mean complementarity measure.
  for (int j = 0; j < p.n; ++j) {
    // Strictly inside [lower, upper], moved as little as possible: a
    // warm start's b may sit at a bound (the speed limit) or near 0.
    const double lo = p.lower[j], hi = p.upper[j];
    const double width = hi < kInf ? hi - lo : std::max(std::abs(x[j] - lo), 1e-6);
    const double inner = 1e-6 * width;
    x_[j] = std::clamp(x[j], lo + inner, hi < kInf ? hi - inner : kInf);
  }
  evaluate(p, x_, false);
  const double mu = options_.warm_start_push * std::max(std::abs(f_), 1e-6) / complementarityCount(p);
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    const Row& row = p.rows[k];
    const auto e = static_cast<Eigen::Index>(k);
    s_[e] = std::max(row.rhs - row.c0 * x_[row.var0] - row.c1 * x_[row.var1], std::sqrt(mu) * 1e-3);
    z_[e] = std::max(kept_z_[rowKey(p, k)], mu / s_[e]);
  }
  for (int j = 0; j < p.n; ++j) {
    zl_[j] = std::max(zl_[j], mu / (x_[j] - p.lower[j]));
    zu_[j] = p.upper[j] < kInf ? std::max(zu_[j], mu / (p.upper[j] - x_[j])) : 0.0;
  }
  if (p.has_t_catch) {
    st_ = std::max(p.t_catch - t_, 1e-3 * std::sqrt(mu));
    zt_ = std::max(zt_, mu / st_);
  }
}

const ReducedSolution& ReducedInteriorPoint::solve(const ReducedProgram& p) {
  coldStart(p);
  return iterate(p);
}

const ReducedSolution& ReducedInteriorPoint::solveWarm(const ReducedProgram& p, const Eigen::VectorXd& x) {
  if (!has_duals_) return solve(p);
  warmStart(p, x);
  return iterate(p);
}

double ReducedInteriorPoint::affineGap(const ReducedProgram& p, const Steps& affine) const {
  // The complementarity the affine step would leave (Mehrotra's sigma).
  const auto m = static_cast<Eigen::Index>(p.rows.size());
  const double ap = affine.primal, ad = affine.dual;
  double gap = (s_.head(m) + ap * ds_.head(m)).dot(z_.head(m) + ad * dz_.head(m)) +
               (p.has_t_catch ? (st_ + ap * dst_) * (zt_ + ad * dzt_) : 0.0);
  for (int j = 0; j < p.n; ++j) {
    gap += (x_[j] - p.lower[j] + ap * dx_[j]) * (zl_[j] + ad * dzl_[j]);
    if (p.upper[j] < kInf) gap += (p.upper[j] - x_[j] - ap * dx_[j]) * (zu_[j] + ad * dzu_[j]);
  }
  return gap;
}

void ReducedInteriorPoint::correctorTargets(const ReducedProgram& p, double target, double second) {
  // Adds to the predictor's targets (rc_, rcl_, rcu_, rct_) the centring
  // target and the second-order term, scaled by second = the affine step
  // lengths' product: the product the affine step would really
  // leave (cf. Salahi, Peng and Terlaky, SIAM J. Optim. 18, 2007, on
  // safeguarding Mehrotra's corrector). The unscaled term reads the full
  // affine direction; where that direction is long and its step short (a
  // b far from its bounds with little curvature of T), the term pushed b
  // by hundreds the other way, and a bound-only time-optimal problem
  // cycled for 60 iterations (it converges in 15 with the scaling).
  const auto m = static_cast<Eigen::Index>(p.rows.size());
  rc_.head(m) += second * ds_.head(m).cwiseProduct(dz_.head(m)) - Eigen::VectorXd::Constant(m, target);
  for (int j = 0; j < p.n; ++j) {
    rcl_[j] += second * dx_[j] * dzl_[j] - target;
    if (p.upper[j] < kInf) rcu_[j] += -second * dx_[j] * dzu_[j] - target;
  }
  rct_ += second * dst_ * dzt_ - target;
}

const ReducedSolution& ReducedInteriorPoint::iterate(const ReducedProgram& p) {
  solution_ = ReducedSolution{};
  has_duals_ = false;
  const int count = complementarityCount(p);
  const auto m = static_cast<Eigen::Index>(p.rows.size());
  double mu_start = 0.0;
  for (int iteration = 0;; ++iteration) {
    evaluate(p, x_, true);
    residuals(p);
    const double gap = complementarity(p), mu = gap / count;
    // Relative measures: rows are unit-norm, so r_p in the units of b; the
    // dual residual times the size of x is the objective change it allows.
    double primal = p.has_t_catch ? std::abs(rpt_) / std::max(1.0, p.t_catch) : 0.0;
    for (Eigen::Index k = 0; k < m; ++k) {
      primal = std::max(primal, std::abs(rp_[k]) / std::max(1.0, std::abs(p.rows[static_cast<std::size_t>(k)].rhs)));
    }
    const double scale = std::max(std::abs(f_), 1e-12);
    const double dual = rd_.lpNorm<Eigen::Infinity>() * std::max(1.0, x_.lpNorm<Eigen::Infinity>()) / scale;
    solution_ = {ReducedStatus::kIterationLimit, iteration, f_, gap, primal, dual};
    if (primal <= options_.feasibility_tolerance && dual <= options_.feasibility_tolerance &&
        gap <= options_.relative_tolerance * std::max(std::abs(f_), 1e-2)) {
      solution_.status = ReducedStatus::kOptimal;
      keepRowMultipliers(p);
      has_duals_ = true;
      return solution_;
    }
    if (iteration >= options_.max_iterations) return solution_;
    // An infeasible problem has no central path: its multipliers and mu grow
    // geometrically (T_catch below the time optimum: mu x 1e2-1e6 per
    // iteration from the fifth on), where a feasible one's mu falls. Stop
    // there rather than at max_iter; the conic fallback decides.
    if (iteration == 0) mu_start = mu;
    if (!(mu <= kDivergence * mu_start)) {
      solution_.status = ReducedStatus::kDiverging;
      return solution_;
    }
    if (!factor(p)) {
      solution_.status = ReducedStatus::kNumericalError;
      return solution_;
    }
    // Predictor: the affine direction (no centring).
    rc_.head(m) = s_.head(m).cwiseProduct(z_.head(m));
    rcl_ = (x_ - p.lower).cwiseProduct(zl_);
    for (int j = 0; j < p.n; ++j) rcu_[j] = p.upper[j] < kInf ? (p.upper[j] - x_[j]) * zu_[j] : 0.0;
    rct_ = st_ * zt_;
    direction(p);
    const Steps affine = stepToBoundary(p);
    const double ap = affine.primal, ad = affine.dual;
    const double sigma = std::pow(std::clamp(affineGap(p, affine) / gap, 0.0, 1.0), 3);
    // Corrector: centring sigma mu and the second-order term (correctorTargets).
    correctorTargets(p, sigma * mu, ap * ad);
    direction(p);
    // Separate primal and dual step lengths (as Ipopt's for the bound
    // multipliers): f and T are nonlinear in x only, and the dual residual
    // is recomputed at the new x with the new multipliers.
    const Steps boundary = stepToBoundary(p);
    const double primal_step = std::min(1.0, options_.step_fraction * boundary.primal);
    const double dual_step = std::min(1.0, options_.step_fraction * boundary.dual);
    x_ += primal_step * dx_;
    s_.head(m) += primal_step * ds_.head(m);
    st_ += primal_step * dst_;
    z_.head(m) += dual_step * dz_.head(m);
    zl_ += dual_step * dzl_;
    zu_ += dual_step * dzu_;
    zt_ += dual_step * dzt_;
  }
}

}  // namespace catchopt::detail::reduced
