#include "catchopt/core/path/path_joint_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

namespace {

struct PathSampler {
  const GeometricPath& path;
  Eigen::VectorXd q, dq, ddq;
  explicit PathSampler(const GeometricPath& p) : path(p), q(p.dof()), dq(p.dof()), ddq(p.dof()) {}
  void at(double s) { path.evaluate(s, q, dq, ddq); }
};

// The zero of q'_j in [a, b], where q'_j(a) and q'_j(b) have opposite signs:
// Newton steps kept inside the shrinking bracket, bisection otherwise.
double stationaryPoint(PathSampler& sampler, int j, double a, double b, double slope_a) {
  double s = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100 && b - a > 1e-13; ++iteration) {
    sampler.at(s);
    const double slope = sampler.dq(j);
    if (slope == 0.0) return s;
    if ((slope > 0.0) == (slope_a > 0.0)) {
      a = s;
      slope_a = slope;
    } else {
      b = s;
    }
    const double curvature = sampler.ddq(j);
    const double newton = curvature != 0.0 ? s - slope / curvature : a - 1.0;
    s = (newton > a && newton < b) ? newton : 0.5 * (a + b);
  }
  return s;
}

void consider(const Model& model, int j, double s, double q, std::optional<JointRangeExcursion>& worst) {
  const double lower = model.position_lower(j), upper = model.position_upper(j);
  const double excess = std::max(lower - q, q - upper);
  if (!worst || excess > worst->excess) worst = JointRangeExcursion{j, s, q, lower, upper, excess};
}

}  // namespace

std::optional<JointRangeExcursion> checkPathJointLimits(const GeometricPath& path, const Model& model,
                                                        const PathJointLimitOptions& options) {
  if (path.dof() != model.nq) {
    throw InputError("joint limits: the path has " + std::to_string(path.dof()) + " joints, the robot " +
                     std::to_string(model.nq));
  }
  if (options.intervals < 1 || !std::isfinite(options.tolerance) || options.tolerance < 0.0) {
    throw InputError("joint limits: intervals must be >= 1 and tolerance finite and >= 0");
  }
  const int n = model.nq, cells = options.intervals;
  Eigen::MatrixXd q(cells + 1, n), dq(cells + 1, n);
  PathSampler sampler(path);
  for (int i = 0; i <= cells; ++i) {
    sampler.at(static_cast<double>(i) / cells);
    q.row(i) = sampler.q.transpose();
    dq.row(i) = sampler.dq.transpose();
  }
  std::optional<JointRangeExcursion> worst;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= cells; ++i) consider(model, j, static_cast<double>(i) / cells, q(i, j), worst);
    for (int i = 0; i < cells; ++i) {
      if (!((dq(i, j) > 0.0 && dq(i + 1, j) < 0.0) || (dq(i, j) < 0.0 && dq(i + 1, j) > 0.0))) continue;
      const double s = stationaryPoint(sampler, j, static_cast<double>(i) / cells,
                                       static_cast<double>(i + 1) / cells, dq(i, j));
      sampler.at(s);
      consider(model, j, s, sampler.q(j), worst);
    }
  }
  if (worst && worst->excess > options.tolerance) return worst;
  return std::nullopt;
}

std::string describeExcursion(const JointRangeExcursion& excursion) {
  char text[200];
  std::snprintf(text, sizeof text, "the path leaves joint %d's range [%.6g, %.6g] rad at s = %.6g (q = %.6g)",
                excursion.joint + 1, excursion.lower, excursion.upper, excursion.s, excursion.q);
  return text;
}

}  // namespace catchopt
