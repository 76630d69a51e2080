#pragma once
// Statistics of catch rates over many throws.
//
// wilsonInterval: the Wilson score interval of a binomial proportion
// (Wilson, JASA 22, 1927), which, unlike the normal approximation, stays
// inside [0, 1] and keeps its coverage near 0 and 1 successes:
//   centre = (p + z^2 / 2n) / (1 + z^2 / n),
//   half   = z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n).
// mcNemarTest: the paired comparison of two controllers on the same throws
// (McNemar, Psychometrika 12, 1947): only the discordant pairs count, b
// throws caught by the first alone and c by the second alone; the exact
// two-sided p-value is that of b successes in b + c fair coin flips,
//   p = min(1, 2 sum_{k <= min(b, c)} C(b + c, k) / 2^(b + c)),
// and the chi-square statistic with continuity correction is
//   (|b - c| - 1)^2 / (b + c).

namespace catchopt::experiments {

struct ProportionInterval {
  double estimate = 0.0;  ///< successes / trials (0 with no trial)
  double lower = 0.0, upper = 1.0;
};

/// successes in [0, trials]; z > 0 (1.959964 for 95 %). No trial: [0, 1].
ProportionInterval wilsonInterval(int successes, int trials, double z = 1.959963984540054);

struct McNemarResult {
  int only_first = 0;   ///< b: caught by the first controller alone
  int only_second = 0;  ///< c: caught by the second alone
  double chi_square = 0.0;  ///< with continuity correction (0 without discordant pairs)
  double p_exact = 1.0;     ///< exact two-sided binomial p-value
};

/// only_first, only_second >= 0.
McNemarResult mcNemarTest(int only_first, int only_second);

}  // namespace catchopt::experiments
