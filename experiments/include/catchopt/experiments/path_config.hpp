#pragma once
// The `path:` section of every configuration file: which joint path q(s),
// s in [0, 1], the path-parameter problem moves along. One key `kind:`
// selects it (docs/paths.md describes each kind with an example):
//
//   cubic      Hermite cubic: q(0) = q_init, q(1) = q_catch, q'(0), q'(1)
//              from tangent_factors [f0, f1] (q' = f (q_catch - q_init),
//              default [0.5, 1.5]) or dq_start / dq_end (core CubicPath).
//   quartic    the report's regeneration: the cubic from q_init to
//              q_catch_previous (default q_catch, tangents as for cubic) is
//              left at s_now (default 0) towards q_catch at rest, the fifth
//              coefficient minimising the change from the cubic over
//              num_samples points (core QuarticPath::regenerate). With
//              s_now = 0 and no q_catch_previous: the quartic from q_init
//              with the cubic's start tangent to q_catch at rest, closest to
//              that cubic.
//   smooth     the path-smoothing heuristic (problems/path_smoothing.hpp)
//              between q_init and q_catch: num_points, weight_gravity,
//              weight_velocity, weight_acceleration, solved by the backend
//              `solver` (default ceres), as a natural C2 spline; with
//              waypoint_count K, the waypoints path through K of its points.
//   waypoints  the C2 spline through a list of configurations, inline
//              (`waypoints: [[q1..qn], ...]`) or from a CSV `file` (one row
//              per waypoint, columns q1..qn, optional header), knots at the
//              normalized chord length unless `s: [...]` (strictly
//              increasing, 0 first, 1 last); optional dq_start / dq_end
//              (dq/ds at s = 0 / 1; natural ends otherwise).
//   samples    a dense table q(s) from a CSV `file` (columns s, q1..qn, s
//              strictly increasing from 0 to 1, >= 4 rows), the C2 spline
//              through it with not-a-knot ends (core SampledPath).
//
// q_catch: cubic, quartic and smooth need one; a ball section elsewhere in
// the file may supply it (PathConfig::q_catch is then unset and the caller
// sets it before makePath). waypoints and samples fix their own end and take
// neither q_init nor q_catch.
//
// CSV files: '#' starts a comment line, blank lines are skipped, values are
// separated by commas; a first line without any number is the header.
// Relative file names are resolved against the folder of the file naming
// them (readPathConfig's base_dir).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/experiments/config_schema.hpp"
#include "catchopt/experiments/yaml_reader.hpp"
#include "catchopt/problems/path_smoothing.hpp"

namespace catchopt::experiments {

struct PathConfig {
  std::string kind = "cubic";  ///< cubic | quartic | smooth | waypoints | samples
  std::string source;          ///< the configuration file, for messages
  std::string key_path = "path";  ///< the section's key path, for messages
  /// Key path of the data defining the path ("path", "path.waypoints",
  /// "path.file"), named when the path leaves a joint range.
  std::string data_key = "path";

  // cubic, quartic, smooth.
  std::optional<Eigen::VectorXd> q_init;
  std::optional<Eigen::VectorXd> q_catch;  ///< unset: the caller (a ball section) sets it
  // cubic and the cubic a quartic regenerates from.
  Eigen::Vector2d tangent_factors = Eigen::Vector2d(0.5, 1.5);
  /// cubic: explicit q'(0), q'(1) (both or neither); waypoints: end tangents
  /// (each optional).
  std::optional<Eigen::VectorXd> dq_start, dq_end;
  // quartic.
  double s_now = 0.0;
  std::optional<Eigen::VectorXd> q_catch_previous;
  int num_samples = 50;
  // smooth.
  PathSmoothingSettings smoothing;
  std::string smoothing_solver = "ceres";
  /// smooth: 0 for the spline through every point of the optimum, else the
  /// waypoints path (chord-length knots) through this many of them, evenly
  /// spaced by index with both ends kept.
  int waypoint_count = 0;
  // waypoints (points, optional knots) and samples (points at knots).
  Eigen::MatrixXd points;  ///< N x n
  Eigen::VectorXd knots;   ///< dim N, or empty (waypoints: chord length)

  /// cubic, quartic and smooth run from q_init to q_catch.
  bool needsCatch() const;
  /// q(0) and q(1) of the waypoints and samples kinds (their first and last
  /// rows); q_init and q_catch of the others (throws InputError when unset).
  Eigen::VectorXd start() const;
  Eigen::VectorXd end() const;
  /// The cubic's q'(0), q'(1): dq_start / dq_end, or tangent_factors times
  /// (q_catch - q_init). q_init and q_catch must be set.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> cubicTangents() const;
};

/// Reads a `path:` map strictly (keys of its kind only; `type:` is refused
/// as renamed to `kind:`), with CSV files relative to base_dir. Throws
/// InputError, one line naming the file and key path.
PathConfig readPathConfig(const YamlReader& path_section, const std::string& base_dir);

/// Builds the path for model (joint counts checked) and refuses, with
/// InputError "FILE: path...: the path leaves joint 3's range [...] rad at
/// s = 0.42 (q = 1.52)", a path leaving the model's joint ranges
/// (checkPathJointLimits, core/path/path_joint_limits.hpp). smooth solves
/// the smoothing problem with makeSolver(smoothing_solver); a failed
/// smoothing solve throws std::runtime_error.
std::unique_ptr<GeometricPath> makePath(const PathConfig& config, const Model& model);

/// One row per key of the section (path, type, default, unit, meaning).
const std::vector<ConfigKey>& pathConfigKeys();

}  // namespace catchopt::experiments
