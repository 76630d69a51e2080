#pragma once
// A bracketed root of a scalar function: Brent's method (R. P. Brent,
// "Algorithms for Minimization without Derivatives", 1973, ch. 4: inverse
// quadratic interpolation and secant steps, safeguarded by bisection).
//
// Written here rather than taken from Boost.Math (toms748_solve) or GSL
// (gsl_root_fsolver_brent): neither is a dependency of the project, and one
// 60-line routine for the calibration study does not justify a new package
// in scripts/install_deps.sh, the installed CMake package and the
// dependency graph. Tested on known roots (tests/experiments/test_studies.cpp).

#include <functional>
#include <string>

namespace catchopt::experiments {

struct RootFindingOptions {
  /// Stop when the bracket is narrower than x_tolerance_absolute +
  /// x_tolerance_relative |x| (both >= 0, not both 0).
  double x_tolerance_absolute = 1e-12;
  double x_tolerance_relative = 1e-10;
  /// Also stop when |f(x)| <= f_tolerance (>= 0; 0: only the bracket test).
  double f_tolerance = 0.0;
  /// Function evaluations inside the bracket (>= 1).
  int max_evaluations = 100;

  bool IsValid(std::string* error) const;
};

struct RootResult {
  double x = 0.0;   ///< the best point found
  double fx = 0.0;  ///< f(x)
  int evaluations = 0;  ///< evaluations of f inside the bracket (the ends' values are given)
  bool converged = false;  ///< a tolerance was met (false: max_evaluations ran out)
};

/// The root of f in [a, b], given fa = f(a) and fb = f(b) of opposite signs
/// (or one of them 0). Throws InputError for invalid options, a non-finite
/// end value or ends of the same sign; f must be finite inside the bracket.
RootResult findBracketedRoot(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                             const RootFindingOptions& options = {});

}  // namespace catchopt::experiments
