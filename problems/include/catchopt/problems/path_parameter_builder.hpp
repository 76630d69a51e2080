#pragma once
// From a robot, a path and a few settings to PathParameterData: the grid of
// the shrinking horizon, the path-dynamics coefficients at its midpoints,
// grid points and dense samples, the safe scheme's curvature bounds, and
// the limits.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

struct Model;
struct Data;

struct PathParameterSettings {
  /// N grid points s_i = s_begin + i ds, ds = (1 - s_begin) / (N - 1); N >= 2.
  /// 50 is the report's online grid.
  int num_points = 50;
  /// s_now of the shrinking horizon, in [0, 1); 0 gives the whole path.
  double s_begin = 0.0;
  /// b_0 = s'(s_begin)^2 [1/s^2], >= 0 (a squared path speed, not s').
  double b_init = 0.0;
  /// b_{N-1} [1/s^2], >= 0; 0: the arm stops at the catch point; nullopt: free.
  std::optional<double> b_end = 0.0;
  /// T <= t_catch [s], > 0; nullopt: no time constraint.
  std::optional<double> t_catch;
  /// The objective of the problem to build on this data: not part of the
  /// data (buildPathParameterData does not read it); pass objectiveSpec() to
  /// makePathParameterProblem.
  PathObjective objective = PathObjective::kTime;
  /// Weight of E in PathObjective::kTimeEnergy, >= 0 (dimensionless: E is in s).
  double gamma = 1.0;
  PathObjectiveSpec objectiveSpec() const { return {objective, gamma}; }
  /// Torque limits [Nm], dim nq each, tau_min < tau_max; empty: -/+ model.effort_limit.
  Eigen::VectorXd tau_min, tau_max;
  /// Impose q'(s_i)^2 b_i <= model.velocity_limit^2 at the grid points.
  bool velocity_limits = false;
  /// Impose |q' a_i + q'' (b_i + b_{i+1})/2| <= acceleration_limit at the
  /// midpoints; acceleration_limit [rad/s^2] must then be dim nq, > 0.
  bool acceleration_limits = false;
  Eigen::VectorXd acceleration_limit;
  /// Where the torque limits hold (path_parameter_data.hpp, constraint/joint_torque.hpp):
  /// kSafe (default) on the whole interval between grid points, kMidpoint
  /// at the midpoints only (the report's collocation).
  Discretization discretization = Discretization::kSafe;
  /// Dense samples of the coefficients per interval (sub-intervals, >= 0):
  /// the verifier's max_torque_violation_dense resamples the motion there,
  /// and kSafe's curvature bounds are taken from them (kSafe needs >= 4).
  /// 10 gives 11 samples per interval, its ends included; 0: none (the
  /// dense figure is then not measured).
  int dense_samples = 10;

  bool IsValid(std::string* error) const;
};

/// Evaluates the path dynamics (computePathDynamics) at the N - 1 midpoints
/// and N grid points of settings' grid and fills PathParameterData.
/// model, data: the robot (data is workspace); path.dof() == model.nq.
/// Throws InputError for invalid settings, limits of the wrong size, or an
/// effort limit that is not positive when tau_min/tau_max are empty.
PathParameterData buildPathParameterData(const Model& model, Data& data, const GeometricPath& path,
                                         const PathParameterSettings& settings);

/// buildPathParameterData() on a workspace, for a loop that builds the
/// data of one grid size again and again (the shrinking horizon): the grid,
/// the path-dynamics coefficients and the data live here, so a build with
/// the sizes of the previous one allocates nothing. The numbers are those
/// of buildPathParameterData(); a build with new sizes validates the data
/// in full, one with the previous sizes checks that the coefficients are
/// finite (the rest holds by construction once the settings are valid).
class PathParameterBuilder {
 public:
  /// Same arguments and errors as buildPathParameterData(); the result
  /// stays valid until the next build.
  const PathParameterData& build(const Model& model, Data& data, const GeometricPath& path,
                                 const PathParameterSettings& settings);
  const PathParameterData& data() const { return data_; }

 private:
  // The dense samples and, with kSafe, the curvature bounds into data_.
  void buildDense(const Model& model, Data& data, const GeometricPath& path, const PathParameterSettings& settings);

  PathParameterData data_;
  Eigen::VectorXd s_mid_, s_grid_;
  PathDynamicsCoefficients mid_, grid_, dense_;
  Eigen::VectorXd s_dense_;
};

}  // namespace catchopt
