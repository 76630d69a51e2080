#include "catchopt/experiments/root_finding.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

bool RootFindingOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(x_tolerance_absolute >= 0.0) || !(x_tolerance_relative >= 0.0) ||
      x_tolerance_absolute + x_tolerance_relative <= 0.0) {
    return fail("the x tolerances must be >= 0 and not both 0");
  }
  if (!(f_tolerance >= 0.0)) return fail("f_tolerance must be >= 0");
  if (max_evaluations < 1) return fail("max_evaluations must be >= 1");
  return true;
}

RootResult findBracketedRoot(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                             const RootFindingOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw InputError("root finding: " + error);
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(fa) || !std::isfinite(fb)) {
    throw InputError("root finding: the bracket's ends and their values must be finite");
  }
  if ((fa > 0.0 && fb > 0.0) || (fa < 0.0 && fb < 0.0)) {
    throw InputError("root finding: f(a) and f(b) have the same sign, no root is bracketed");
  }
  RootResult result;
  if (fa == 0.0 || fb == 0.0) {
    result.x = fa == 0.0 ? a : b;
    result.converged = true;
    return result;
  }
  // Brent's zeroin: b is the best point, a the previous one, c the far end
  // of the bracket [b, c] (f(b) f(c) < 0).
  double c = a, fc = fa, d = b - a, e = d;
  while (true) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a, fc = fa, d = b - a, e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 0.5 * (options.x_tolerance_absolute + options.x_tolerance_relative * std::abs(b));
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0 || std::abs(fb) <= options.f_tolerance) {
      result.converged = true;
      break;
    }
    if (result.evaluations >= options.max_evaluations) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Interpolation: secant when a == c, inverse quadratic otherwise.
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double r = fb / fc, t = fa / fc;
        p = s * (2.0 * m * t * (t - r) - (b - a) * (r - 1.0));
        q = (t - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      // Accept the step only if it stays well inside the bracket and shrinks
      // faster than bisection would (Brent's two safeguards).
      if (2.0 * p < 3.0 * m * q - std::abs(tol * q) && p < std::abs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = m, e = m;
      }
    } else {
      d = m, e = m;
    }
    a = b, fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    ++result.evaluations;
    if (!std::isfinite(fb)) throw InputError("root finding: f is not finite at " + std::to_string(b));
  }
  result.x = b;
  result.fx = fb;
  return result;
}

}  // namespace catchopt::experiments
