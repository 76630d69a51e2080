// The interval terms of the programme in b alone and their exact
// derivatives (reduced_internal.hpp).
#include <algorithm>
#include <cmath>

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

}  // namespace catchopt::detail::reduced
