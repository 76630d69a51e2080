#pragma once
// The reference problems of the reachability tests and benchmark: the
// shipped IRB 120 model and the CubicPath from q = 0 to
// (0.5, 0.6, -0.3, 0.3, -0.5, 0.2) with end tangents q'(0) = q'(1) = q_end
// (a straight joint-space line, so q' never vanishes), torque limits
// -/+ effort_limit.

#include <Eigen/Core>
#include <memory>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"

namespace catchopt::testing {

inline Eigen::VectorXd referenceEnd() {
  Eigen::VectorXd q_end(6);
  q_end << 0.5, 0.6, -0.3, 0.3, -0.5, 0.2;
  return q_end;
}

struct Irb120Reference {
  Model model = loadUrdf(defaultRobotPath());
  Data data{model};
  /// curvature 0: tangents q_end at both ends (a line); otherwise
  /// q'(0) = (1 - curvature) q_end, q'(1) = (1 + curvature) q_end.
  CubicPath path(double curvature = 0.0) const {
    const Eigen::VectorXd q_end = referenceEnd();
    return CubicPath(Eigen::VectorXd::Zero(6), q_end, (1.0 - curvature) * q_end, (1.0 + curvature) * q_end);
  }
  PathParameterData build(int num_points, double b_init = 0.0, double s_begin = 0.0, double curvature = 0.0) {
    PathParameterSettings settings;
    settings.num_points = num_points;
    settings.b_init = b_init;
    settings.s_begin = s_begin;
    settings.objective = PathObjective::kTime;
    return buildPathParameterData(model, data, path(curvature), settings);
  }
};

}  // namespace catchopt::testing
