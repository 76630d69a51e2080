#include "catchopt/problems/bound_violation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catchopt {

bool isFiniteBound(double value) { return std::abs(value) < kInfinity; }

double rowTolerance(double tolerance, double bound) {
  return tolerance * std::max(1.0, isFiniteBound(bound) ? std::abs(bound) : 1.0);
}

double scaledViolation(const Eigen::VectorXd& x, const Eigen::VectorXd& x_lower, const Eigen::VectorXd& x_upper,
                       const Eigen::VectorXd& g, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper,
                       double tolerance) {
  double worst = 0.0;
  auto account = [&](double value, double lower, double upper) {
    if (!std::isfinite(value)) {
      worst = std::numeric_limits<double>::infinity();
      return;
    }
    if (isFiniteBound(lower)) worst = std::max(worst, (lower - value) / rowTolerance(tolerance, lower));
    if (isFiniteBound(upper)) worst = std::max(worst, (value - upper) / rowTolerance(tolerance, upper));
  };
  for (int i = 0; i < x.size(); ++i) account(x[i], x_lower[i], x_upper[i]);
  for (int k = 0; k < g.size(); ++k) account(g[k], g_lower[k], g_upper[k]);
  return worst;
}

double scaledViolation(const NonlinearProgram& problem, const Eigen::VectorXd& x, double tolerance) {
  const int n = problem.numVariables();
  const int m = problem.numConstraints();
  Eigen::VectorXd x_lower(n), x_upper(n), g_lower(m), g_upper(m), g(m);
  problem.variableBounds(x_lower, x_upper);
  problem.constraintBounds(g_lower, g_upper);
  problem.constraints(x, g);
  return scaledViolation(x, x_lower, x_upper, g, g_lower, g_upper, tolerance);
}

}  // namespace catchopt
