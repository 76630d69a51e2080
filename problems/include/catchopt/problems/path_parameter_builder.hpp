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
#include "catchopt/problems/viscous_friction.hpp"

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
  /// Impose the joint speed limits model.velocity_limit on the whole motion,
  /// between the grid points as well (constraint/joint_velocity.hpp). On by
  /// default: the report's torque-only problem sets it false.
  bool velocity_limits = true;
  /// A b_init above point 0's speed bound by at most this fraction (>= 0) is
  /// lowered to the bound; above it, the problem is infeasible. The bound
  /// covers the whole first interval, while a measured b_init is the speed
  /// at one point of it: an arm riding its speed limit where |q'| grows
  /// along the path measures a b_init just above the bound every sample.
  /// 0 for offline problems (a b_init above the bound is infeasible); the
  /// closed loop's ClosedLoopOptions::b_init_speed_slack.
  double b_init_speed_slack = 0.0;
  /// Impose |q' a_i + q'' (b_i + b_{i+1})/2| <= acceleration_limit at the
  /// midpoints; acceleration_limit [rad/s^2] must then be dim nq, > 0.
  bool acceleration_limits = false;
  Eigen::VectorXd acceleration_limit;
  /// Where the torque limits hold (path_parameter_data.hpp, constraint/joint_torque.hpp):
  /// kSafe (default) on the whole interval between grid points, kMidpoint
  /// at the midpoints only (the report's collocation).
  Discretization discretization = Discretization::kSafe;
  /// The torque's friction (path_parameter_data.hpp): kCoulombViscous
  /// (default, the plant's model) adds the URDF's viscous friction Fv q' s'
  /// through a linear bound at a reference profile (viscous_friction.hpp);
  /// kCoulomb leaves it out (the report's model). A robot with Fv = 0 gives
  /// kCoulomb data either way.
  Friction friction = Friction::kCoulombViscous;
  /// Dense samples of the coefficients per interval (sub-intervals, >= 0):
  /// the verifier's max_torque_violation_dense resamples the motion there,
  /// and kSafe's curvature bounds are taken from them (kSafe needs >= 4).
  /// 10 gives 11 samples per interval, its ends included; 0: none (the
  /// dense figure is then not measured).
  int dense_samples = 10;

  bool IsValid(std::string* error) const;
};

/// Sub-intervals per grid interval of the bound Q_ij of q'_j(s)^2
/// (PathParameterData::dq_squared_max) and of the verifier's dense speed
/// samples (dq_dense: every second one of them, 11 points per interval).
inline constexpr int kSpeedBoundSubintervals = 20;
inline constexpr int kSpeedDenseSamplesPerInterval = 10;

/// Q_ij, the upper bound of q'_j(s)^2 on [s_i, s_{i+1}], by dense sampling
/// plus a bound from |q''| between the samples: with the interval cut into
/// kSpeedBoundSubintervals pieces [t_k, t_{k+1}] of width h, samples
/// d_k = q'_j(t_k), e_k = q''_j(t_k), and L_k >= |q''_j| on the piece,
///   |q'_j(s)| <= min(|d_k| + L_k (s - t_k), |d_{k+1}| + L_k (t_{k+1} - s))
///             <= (|d_k| + |d_{k+1}| + L_k h) / 2        on [t_k, t_{k+1}],
/// and Q_ij is the square of the largest of these (and of the samples).
/// L_k = max(|e_k|, |e_{k+1}|) + max_m |e_{m+1} - e_m|: the piece's end
/// values of |q''| widened by the largest step of q'' between neighbouring
/// samples of the interval. This bounds |q''| on the piece whenever q'' is
/// monotone there (exact for the cubic path, whose q'' is linear) or bulges
/// beyond its ends by less than that step (for a C^4 path the bulge is
/// O(h^2), the step O(h)). Checked against 4000-point sampling for cubic and
/// quartic paths (tests/problems/test_speed_bound.cpp). Also fills dq_dense.
/// Allocates nothing once out's matrices have their sizes.
class JointSpeedBound {
 public:
  void compute(const GeometricPath& path, PathParameterData& out);

 private:
  Eigen::VectorXd q_, dq_, ddq_;
  Eigen::MatrixXd dq_samples_, ddq_samples_;  ///< nq x (kSpeedBoundSubintervals + 1)
};

/// Evaluates the path dynamics at the N - 1 midpoints, the N grid points and
/// the dense samples of settings' grid (PathDynamicsEvaluation::kFused) and
/// fills PathParameterData. Both discretizations keep all three sets: the
/// midpoint scheme's torque rows and the energy use the midpoints, the safe
/// scheme's rows the grid points and its curvature bounds the dense samples,
/// and the verifier checks the torque on all three.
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
/// How PathParameterBuilder evaluates the path-dynamics coefficients.
enum class PathDynamicsEvaluation {
  /// The fused recursion (computePathDynamics) once per distinct point: the
  /// dense samples contain the grid points (column i dense_samples) and, for
  /// an even dense_samples, the midpoints (column i dense_samples +
  /// dense_samples / 2), which are copied from them; without dense samples
  /// the midpoints and grid points are evaluated.
  kFused,
  /// Three inverse-dynamics passes per point (computePathDynamicsThreePass)
  /// on the midpoints, grid points and dense samples, each evaluated: the
  /// former evaluation, the reference of the tests and the benchmarks'
  /// baseline. The same numbers as kFused to round-off.
  kThreePassEverySet,
};

class PathParameterBuilder {
 public:
  explicit PathParameterBuilder(PathDynamicsEvaluation evaluation = PathDynamicsEvaluation::kFused)
      : evaluation_(evaluation) {}

  /// Same arguments and errors as buildPathParameterData(); the result
  /// stays valid until the next build.
  const PathParameterData& build(const Model& model, Data& data, const GeometricPath& path,
                                 const PathParameterSettings& settings);
  const PathParameterData& data() const { return data_; }
  /// The viscous bound's reference of the data built last
  /// (catchopt::setViscousReference; no-op for kCoulomb data).
  void setViscousReference(const Eigen::Ref<const Eigen::VectorXd>& b_ref) {
    catchopt::setViscousReference(data_, b_ref);
  }

 private:
  // mid_, grid_ and (dense_samples > 0) dense_ at s_mid_, s_grid_ and the
  // dense samples, as evaluation_ says.
  void evaluateCoefficients(const Model& model, Data& data, const GeometricPath& path, int dense_samples);

  // The dense samples and, with kSafe, the curvature bounds into data_.
  void buildDense(const Model& model, const PathParameterSettings& settings);

  // fv and the viscous bound's reference into data_ (viscous: kCoulombViscous).
  void fillViscous(bool viscous);

  PathDynamicsEvaluation evaluation_;
  PathParameterData data_;
  Eigen::VectorXd s_mid_, s_grid_;
  PathDynamicsCoefficients mid_, grid_, dense_;
  Eigen::VectorXd s_dense_;
  JointSpeedBound speed_bound_;
};

}  // namespace catchopt
