// Wilson interval and McNemar test (catch_statistics.hpp).
#include "catchopt/experiments/catch_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

ProportionInterval wilsonInterval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials || !(z > 0.0))
    throw InputError("wilson interval: need 0 <= successes <= trials and z > 0");
  ProportionInterval out;
  if (trials == 0) return out;
  const double n = trials, p = successes / n, z2 = z * z;
  const double scale = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / scale;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / scale;
  out.estimate = p;
  // At 0 or n successes one end is exactly 0 or 1 (centre -+ half in exact
  // arithmetic); rounding must not move it.
  out.lower = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  out.upper = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return out;
}

McNemarResult mcNemarTest(int only_first, int only_second) {
  if (only_first < 0 || only_second < 0) throw InputError("mcnemar test: counts must be >= 0");
  McNemarResult out;
  out.only_first = only_first;
  out.only_second = only_second;
  const int n = only_first + only_second;
  if (n == 0) return out;
  const double gap = std::abs(only_first - only_second) - 1.0;
  out.chi_square = gap > 0.0 ? gap * gap / n : 0.0;
  // sum_{k <= m} C(n, k) 2^-n by log-gamma terms (no overflow for large n).
  const int m = std::min(only_first, only_second);
  double tail = 0.0;
  for (int k = 0; k <= m; ++k)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) - n * std::log(2.0));
  out.p_exact = std::min(1.0, 2.0 * tail);
  return out;
}

}  // namespace catchopt::experiments
