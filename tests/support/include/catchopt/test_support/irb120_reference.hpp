#pragma once
// The reference problems of the reachability tests and benchmark: the
// shipped IRB 120 model and data, kept, with the reference path of
// reference_problems.hpp (a straight joint-space line from q = 0 to
// referenceEnd(), so q' never vanishes, or a curved variant), torque limits
// -/+ effort_limit.

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt::testing {

struct Irb120Reference {
  Model model = loadUrdf(defaultRobotPath());
  Data data{model};
  /// referencePath(curvature) (reference_problems.hpp).
  CubicPath path(double curvature = 0.0) const { return referencePath(curvature); }
  PathParameterData build(int num_points, double b_init = 0.0, double s_begin = 0.0, double curvature = 0.0) {
    PathParameterSettings settings;
    settings.num_points = num_points;
    settings.b_init = b_init;
    settings.s_begin = s_begin;
    settings.objective = PathObjective::kTime;
    settings.velocity_limits = false;  // the report's torque-only problem
    settings.friction = Friction::kCoulomb;  // the report's model
    return buildPathParameterData(model, data, path(curvature), settings);
  }
};

}  // namespace catchopt::testing
