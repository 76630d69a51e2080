// Barrier-problem helpers of the ipm backend: distances to the bounds, the
// log-barrier objective, the fraction-to-the-boundary rule and the push of
// a start point inside its bounds (WB06 sec. 2.1, 3.6).
#include <algorithm>
#include <cmath>
#include <limits>

#include "ipm_internal.hpp"

namespace catchopt::detail::ipm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

/// Distance to each bound (inf where absent).
void slacks(const SlackProblem& p, const Eigen::VectorXd& w, Eigen::VectorXd& to_lower, Eigen::VectorXd& to_upper) {
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    to_lower[i] = p.has_lower[u] ? w[i] - p.w_lower[i] : kInf;
    to_upper[i] = p.has_upper[u] ? p.w_upper[i] - w[i] : kInf;
  }
}

/// Barrier objective phi_mu(w) = sigma_f f - mu sum log(distances); +inf
/// outside the bounds or where f is not finite.
double boundDamping(const SlackProblem& p, int i, double mu) {
  const auto u = static_cast<std::size_t>(i);
  if (p.has_lower[u] == p.has_upper[u]) return 0.0;
  return p.has_lower[u] ? kBoundDamping * mu : -kBoundDamping * mu;
}

double barrierObjective(const SlackProblem& p, const Eigen::VectorXd& w, double objective, double mu) {
  if (!std::isfinite(objective)) return kInf;
  double value = objective;
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (p.has_lower[u]) {
      const double d = w[i] - p.w_lower[i];
      if (!(d > 0.0)) return kInf;
      value -= mu * std::log(d);
      if (!p.has_upper[u]) value += kBoundDamping * mu * d;
    }
    if (p.has_upper[u]) {
      const double d = p.w_upper[i] - w[i];
      if (!(d > 0.0)) return kInf;
      value -= mu * std::log(d);
      if (!p.has_lower[u]) value += kBoundDamping * mu * d;
    }
  }
  return value;
}

/// Largest alpha in (0, 1] with v + alpha dv >= (1 - tau) v wherever
/// `active` (WB06 eq. 15), v > 0.
double fractionToBoundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv, double tau) {
  double alpha = 1.0;
  for (int i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i]) && dv[i] < 0.0) alpha = std::min(alpha, -tau * v[i] / dv[i]);
  }
  return alpha;
}

/// Push a start point inside its bounds. Cold (WB06 eqs. 14): relative push
/// kappa max(1, |bound|), at most kappa of the range; warm: absolute push.
double pushInside(double value, double lower, double upper, bool has_lower, bool has_upper, double push,
                  bool relative) {
  const double range = upper - lower;
  if (has_lower) {
    double p = relative ? push * std::max(1.0, std::abs(lower)) : push;
    if (has_upper) p = std::min(p, relative ? push * range : 0.5 * range);
    value = std::max(value, lower + p);
  }
  if (has_upper) {
    double p = relative ? push * std::max(1.0, std::abs(upper)) : push;
    if (has_lower) p = std::min(p, relative ? push * range : 0.5 * range);
    value = std::min(value, upper - p);
  }
  return value;
}


}  // namespace catchopt::detail::ipm
