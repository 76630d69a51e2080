#pragma once
// The `path:` section of a configuration file, as read today.
//
// STAND-IN: readPathConfig (experiments/path_config.hpp, with the path kinds
// cubic | quartic | smooth | waypoints | samples) replaces this reader; every
// caller goes through readPathSection and pathSectionKeys only, so that swap
// touches these two calls. Shapes accepted here:
//
//   path:
//     type: cubic                  # the only kind here
//     q_init: [nq numbers]         # rad, q(0)
//     q_catch: [nq numbers]        # rad, q(1); left out when a ball section gives it
//     tangent_factors: [f0, f1]    # q'(0) = f0 (q_catch - q_init), q'(1) = f1 (...); default [0.5, 1.5]
//     dq_start: [nq numbers]       # or both tangents given explicitly
//     dq_end: [nq numbers]
//     quartic: {s_now, q_catch_new, num_samples}   # `catchopt path --kind quartic`
//     smooth: {num_points, weight_gravity, weight_velocity, weight_acceleration, solver}  # --kind smooth

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "catchopt/experiments/config_schema.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "catchopt/problems/path_smoothing.hpp"

namespace catchopt::experiments {

/// The regenerated quartic of `catchopt path --kind quartic`.
struct QuarticSection {
  double s_now = 0.0;
  Eigen::VectorXd q_catch_new;
  int num_samples = 50;
};

/// The path-smoothing NLP of `--kind smooth` (problems/path_smoothing.hpp).
struct SmoothSection {
  PathSmoothingSettings settings;
  std::string solver = "ceres";
};

struct PathSection {
  std::string type = "cubic";
  Eigen::VectorXd q_init;
  std::optional<Eigen::VectorXd> q_catch;  ///< unset: from the ball section
  Eigen::Vector2d tangent_factors{0.5, 1.5};
  bool explicit_tangents = false;          ///< dq_start and dq_end given
  bool tangent_factors_given = false;
  Eigen::VectorXd dq_start, dq_end;        ///< set when explicit_tangents
  std::optional<QuarticSection> quartic;
  std::optional<SmoothSection> smooth;

  /// The cubic's end tangents for a known q_catch.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> tangents(const Eigen::VectorXd& q_catch_value) const;
};

/// Reads the section strictly (unknown keys refused with their path).
/// base_dir: the folder of the file, for relative file names (none today).
PathSection readPathSection(const YamlReader& path, const std::string& base_dir);

/// The ConfigKey rows of `path:`.
const std::vector<ConfigKey>& pathSectionKeys();

}  // namespace catchopt::experiments
