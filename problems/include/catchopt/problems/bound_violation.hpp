#pragma once
// Bounds and their violation, as every backend that checks its own result
// measures them: a bound with |value| >= kInfinity is absent, and a row or
// variable holds when it is violated by at most
//   tolerance * max(1, |bound|)
// (absolute near zero, relative for large bounds).

#include <Eigen/Core>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt {

/// False for an absent bound (|value| >= kInfinity).
bool isFiniteBound(double value);

/// The violation a row or variable with this bound may have and still hold.
double rowTolerance(double tolerance, double bound);

/// Largest violation of the bounds x_L <= x <= x_U and g_L <= g <= g_U,
/// each scaled by its rowTolerance: <= 1 means every bound holds; infinity
/// where a value is not finite.
double scaledViolation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower, const Eigen::VectorXd& x_upper,
                       const Eigen::VectorXd& g, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper,
                       double tolerance);

/// The same at x, with problem's bounds and g(x).
double scaledViolation(const NonlinearProgram& problem, const Eigen::VectorXd& x, double tolerance);

}  // namespace catchopt
