#pragma once
// Recovering torques between grid points: the report's "linear interpolation"
// algorithm ("Online Feedback and Linear Interpolation").
//
// The NLP's solution is coarse: a_k constant on interval k = [s_k, s_{k+1}]
// and b linear in s there (b' = 2a). Inside interval k, at the estimated
// s_now and the measured (q_now, qd_now):
//
//   alpha    = (b_{k+1} - b_k) / (s_{k+1} - s_k)          (= 2 a_k)
//   b_inter  = alpha (s_now - s_k) + b_k
//   dq/ds    = qd_now / sqrt(b_inter)                      (the measured slope)
//   tau      = m a_k + c b_inter + g,   evaluated at the current state:
//              m = M(q_now) dq/ds,
//              c = M(q_now) q''(s_now) + C(q_now, dq/ds) dq/ds,
//              g = G(q_now) + Fs sgn(dq/ds)
//   Delta s  = Ts sqrt(b_inter) + alpha Ts^2 / 4
//   q_ref    = q(s_now + Delta s),  qd_ref = q'(s_ref) sqrt(b(s_ref))
//
// Delta s is the path advance in one sample at constant s'' = a_k = alpha/2:
// s' Ts + a Ts^2 / 2 = sqrt(b) Ts + alpha Ts^2 / 4. The report writes qd_ref
// as "q-dot(s_now + Delta s)", the path velocity there; with b linear on the
// interval that is q'(s_ref) sqrt(alpha (s_ref - s_k) + b_k) (b clamped >= 0).
//
// Near rest (b_inter below slope_floor_b) qd_now / sqrt(b_inter) is 0/0: the
// path's own slope q'(s_now) is used instead (the measured slope and the
// path's agree on the path; it is the report's formula's continuous limit).

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

struct Model;
struct Data;

/// One interval of an NLP solution, in the path's own s.
struct SolutionInterval {
  double s_begin = 0.0;  ///< s_k
  double s_end = 0.0;    ///< s_{k+1} > s_k
  double a = 0.0;        ///< a_k [1/s^2]
  double b_begin = 0.0;  ///< b_k [1/s^2]
  double b_end = 0.0;    ///< b_{k+1} [1/s^2]
};

struct InterpolationOptions {
  /// Below this b_inter [1/s^2] the path's slope replaces qd_now / sqrt(b).
  double slope_floor_b = 1e-4;
  /// Use the measured slope qd_now / sqrt(b_inter) (the report); false: the
  /// path's q'(s_now) always (a variant for the tests and the comparison).
  bool measured_slope = true;
  /// Add the viscous friction Fv q' sqrt(b_inter) (the optimizer's model with
  /// Friction::kCoulombViscous; the controller sets it from its friction).
  bool viscous_friction = false;
};

struct InterpolatedCommand {
  Eigen::VectorXd tau;     ///< feed-forward torque [Nm], dim nq
  Eigen::VectorXd q_ref;   ///< [rad]
  Eigen::VectorXd qd_ref;  ///< [rad/s]
  double b_inter = 0.0;    ///< [1/s^2]
  double delta_s = 0.0;    ///< path advance in one sample
  double s_ref = 0.0;      ///< s_now + delta_s, clamped to [0, 1]

  /// Scratch of interpolateTorque(), sized by its first call: a command
  /// reused from sample to sample makes it allocation-free.
  struct Scratch {
    Eigen::VectorXd q_path, dq_path, ddq_path, dq_ds, path_acceleration, inertial, coriolis;
    Eigen::MatrixXd mass;
  } scratch;
};

/// The algorithm above. model/data: the controller's model; path.dof() ==
/// model.nq; q_now, qd_now: dim nq; sample_time > 0. data is workspace.
/// Throws InputError on wrong sizes or a degenerate interval.
void interpolateTorque(const Model& model, Data& data, const GeometricPath& path, const SolutionInterval& interval,
                       double s_now, const Eigen::VectorXd& q_now, const Eigen::VectorXd& qd_now, double sample_time,
                       InterpolatedCommand& out, const InterpolationOptions& options = {});

}  // namespace catchopt
