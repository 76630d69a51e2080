#pragma once
// PathParameterData: the discretized path-parameter problem as plain numbers.
//
// The report's decoupled reformulation (Verscheure et al. 2009): along a path
// q(s), with b = s'^2 and a = s'', inverse dynamics is
//   tau = m(s) a + c(s) b + g(s)
// and b' = 2a. On the (shrinking) grid s_i = s_begin + i ds,
// ds = (1 - s_begin)/(N - 1), i = 0..N-1, with a_i constant on interval i and
// b_i at grid points:
//   b_{i+1} - b_i = 2 a_i ds,       b_0 = b_init,   b_{N-1} = b_end,  b_i >= 0
//   tau_i = m_{i+1/2} a_i + c_{i+1/2} (b_i + b_{i+1})/2 + g_{i+1/2}   (midpoint collocation)
//   tau_min <= tau_i <= tau_max                                 (Discretization::kMidpoint)
// The problem interpolates b linearly in s and a constant on each interval,
// so on [s_i, s_{i+1}]
//   tau(s) = m(s) a_i + c(s) b(s) + g(s),   b(s) = b_i + 2 a_i (s - s_i),
// which the midpoint rows do not bound between the midpoints.
// Discretization::kSafe bounds it on the whole interval by linear rows
// (constraint/joint_torque.hpp); the dense samples below let the verifier
// measure tau(s) between the grid points.
//   dt_i = 2 ds / (sqrt(b_i) + sqrt(b_{i+1})),   T = sum_i dt_i <= T_catch
//   E = sum_i sum_j (tau_ij / tau_max_j)^2 dt_i   (normalized thermal energy, s)
//
// Which of T, E or T + gamma E is minimized is a parameter of the problem
// (path_objective.hpp, makePathParameterProblem), not of the data; each
// limit below is read by its constraint kind (constraint/, constraint.hpp).
//
// Every path-parameter problem (problems/path_parameter/), the verifier and
// the reachability analysis (solvers/reachability/) read this struct, so the
// discretization is defined once.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "catchopt/core/enum_text.hpp"

namespace catchopt {

/// Where the torque limits are imposed.
enum class Discretization {
  kMidpoint,  ///< at the interval midpoints only (the report's collocation)
  kSafe,      ///< on the whole interval: grid-point torques plus a curvature margin
};

/// The names of Discretization in files and flags (enum_text.hpp).
constexpr std::array<EnumName<Discretization>, 2> enumNames(Discretization) {
  return {{{Discretization::kMidpoint, "midpoint"}, {Discretization::kSafe, "safe"}}};
}
/// Inverse of toString; nullopt for an unknown name.
inline std::optional<Discretization> discretizationFromString(std::string_view name) {
  return parseEnum<Discretization>(name);
}

/// Which friction the torque rows carry (docs/formulation.md, viscous_friction.hpp).
enum class Friction {
  kCoulomb,         ///< Fs sgn(q') in g(s) only (the report's model)
  kCoulombViscous,  ///< plus Fv q' sqrt(b): the plant's model, through a linear bound at a reference
};

/// The names of Friction in files and flags (enum_text.hpp).
constexpr std::array<EnumName<Friction>, 2> enumNames(Friction) {
  return {{{Friction::kCoulomb, "coulomb"}, {Friction::kCoulombViscous, "coulomb_viscous"}}};
}
/// Inverse of toString; nullopt for an unknown name.
inline std::optional<Friction> frictionFromString(std::string_view name) { return parseEnum<Friction>(name); }

struct PathParameterData {
  int num_points = 0;    ///< N >= 2
  double s_begin = 0.0;  ///< s_0 = s_now of the shrinking horizon, in [0, 1)
  double ds = 0.0;       ///< (1 - s_begin) / (N - 1)

  // Path-dynamics coefficients at the interval midpoints s_{i+1/2}:
  // dim nq x (N - 1), column i for interval i.
  Eigen::MatrixXd m_mid, c_mid, g_mid;
  Eigen::MatrixXd dq_mid, ddq_mid;  ///< q'(s_{i+1/2}), q''(s_{i+1/2})

  // The same at the grid points s_i: dim nq x N (verification, velocity limits).
  Eigen::MatrixXd m_grid, c_grid, g_grid;
  Eigen::MatrixXd dq_grid, ddq_grid;

  /// Dense samples of the coefficients: dense_samples sub-intervals per
  /// interval, column i dense_samples + r at s_i + (r / dense_samples) ds
  /// (r = 0..dense_samples-1; the last column at s_{N-1}), dim nq x
  /// (dense_samples (N - 1) + 1); empty with dense_samples = 0 (then the
  /// verifier cannot measure the torque between grid points).
  int dense_samples = 0;
  Eigen::MatrixXd m_dense, c_dense, g_dense;

  /// How the torque limits are imposed. Hand-made data hold midpoint
  /// coefficients only, hence kMidpoint here; buildPathParameterData sets
  /// PathParameterSettings::discretization (kSafe by default).
  Discretization discretization = Discretization::kMidpoint;
  /// kSafe only, dim nq x (N - 1), column i for interval i: upper bounds over
  /// [s_i, s_{i+1}] of the terms of |tau_j''| (b' = 2a, so
  /// tau'' = (m'' + 4 c') a + c'' b + g''):
  ///   torque_curvature_a >= |m_j''| + 4 |c_j'|,  torque_curvature_b >= |c_j''|,
  ///   torque_curvature_g >= |g_j''| (g without its Coulomb step),
  /// and torque_jump = 2 |Fs_j| where sgn(q'_j) changes on the interval, else 0.
  Eigen::MatrixXd torque_curvature_a, torque_curvature_b, torque_curvature_g, torque_jump;

  Eigen::VectorXd tau_min, tau_max;  ///< dim nq; tau_min < tau_max

  /// The torque's friction. kCoulombViscous adds fv(s) sqrt(b(s)),
  /// fv = Fv q' (path_dynamics.hpp), which is not affine in b: the torque rows
  /// replace sqrt(b) by a linear bound around viscous_reference, tangent
  /// (above) or chords (below) on the side each limit needs
  /// (viscous_friction.hpp), so every step stays a linear-row problem;
  /// sequential convex programming moves the reference to the solution.
  /// Hand-made data and robots with Fv = 0: kCoulomb.
  Friction friction = Friction::kCoulomb;
  /// kCoulombViscous only: fv at the midpoints (nq x (N - 1)), grid points
  /// (nq x N) and dense samples (nq x numDenseSamples(), may be empty).
  Eigen::MatrixXd fv_mid, fv_grid, fv_dense;
  /// kCoulombViscous with kSafe: upper / lower bounds of fv_j(s) over
  /// interval i (nq x (N - 1)), from the dense samples widened by their
  /// largest step.
  Eigen::MatrixXd fv_interval_max, fv_interval_min;
  /// kCoulombViscous only, dim N: the reference profile b_ref of the linear
  /// bound, and the trust region b_i <= viscous_trust_upper_i within which
  /// the chords lie below sqrt (setViscousReference()).
  Eigen::VectorXd viscous_reference, viscous_trust_upper;
  bool hasViscousFriction() const { return friction == Friction::kCoulombViscous; }

  /// dim nq or empty (none): joint speed limits on the whole motion,
  /// |q'_j(s)| sqrt(b(s)) <= velocity_limit_j for every s. b is linear in s
  /// on an interval, so with Q_ij >= max over [s_i, s_{i+1}] of q'_j(s)^2
  ///   b_i Q_ij <= velocity_limit_j^2  and  b_{i+1} Q_ij <= velocity_limit_j^2
  /// hold it on the interval (constraint/joint_velocity.hpp).
  Eigen::VectorXd velocity_limit;
  /// With velocity limits: Q_ij, nq x (N - 1), the upper bound of q'_j(s)^2
  /// over interval i (path_parameter_builder.hpp says how it is computed).
  Eigen::MatrixXd dq_squared_max;
  /// With velocity limits: q'_j at speed_samples_per_interval + 1 equally
  /// spaced points of every interval (ends included, shared by neighbours):
  /// nq x (speed_samples_per_interval (N - 1) + 1), column i M + k at
  /// s_i + k ds / M. The verifier's dense speed check reads it.
  Eigen::MatrixXd dq_dense;
  int speed_samples_per_interval = 0;
  /// dim nq or empty (none): |q' a_i + q'' (b_i + b_{i+1})/2| <= acceleration_limit at midpoints.
  Eigen::VectorXd acceleration_limit;

  double b_init = 0.0;           ///< b_0 = s'(s_begin)^2 (not s'!)
  std::optional<double> b_end = 0.0;  ///< b_{N-1}; nullopt: free
  std::optional<double> t_catch;      ///< T <= t_catch; nullopt: no time constraint

  int numJoints() const { return static_cast<int>(tau_max.size()); }
  int numIntervals() const { return num_points - 1; }
  /// s_i.
  double gridPoint(int i) const { return s_begin + i * ds; }
  /// Columns of the dense samples (0 without them).
  int numDenseSamples() const { return dense_samples > 0 ? dense_samples * numIntervals() + 1 : 0; }
};

}  // namespace catchopt
