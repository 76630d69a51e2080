#pragma once
// Ball flight: a point-mass ballistic model with gravity and optional
// quadratic air drag.
//
//   p'' = g - (k / m) |p'| p',   k = 1/2 rho C_d pi r^2
//
// Without drag the flight is the closed-form parabola
// p(t) = p_ref + v_ref (t - t_ref) + 1/2 g (t - t_ref)^2; with drag it is
// integrated by classical fourth-order Runge-Kutta with a fixed maximum step.

#include <Eigen/Core>
#include <string>

namespace catchopt {

/// Physical parameters of the ball and the air. Defaults: a tennis ball
/// (ITF: diameter 6.54-6.86 cm, mass 56.0-59.4 g) in air at 20 C.
struct BallParameters {
  /// Ball radius [m].
  double radius = 0.0335;
  /// Ball mass [kg].
  double mass = 0.057;
  /// Drag coefficient of a sphere at Re ~ 1e5 (subcritical): about 0.5.
  double drag_coefficient = 0.5;
  /// Air density [kg/m^3] at 20 C, sea level.
  double air_density = 1.204;
  /// Quadratic drag on or off. Off by default: over the ~1 s flights of the
  /// report drag moves a tennis ball by a few cm, and the parabola is the
  /// model the report's estimator assumes.
  bool drag_enabled = false;
  /// Gravitational acceleration [m/s^2], world frame (z up).
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  /// Largest Runge-Kutta step when drag is on [s].
  double integration_step = 1e-3;

  /// k / m in p'' = g - (k/m)|v| v [1/m]; 0 when drag is off.
  double dragPerMass() const;
  bool IsValid(std::string* error) const;
};

/// Position and velocity of the ball at a time t.
struct BallState {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// Acceleration of the ball at velocity v (gravity plus drag).
Eigen::Vector3d ballAcceleration(const BallParameters& parameters, const Eigen::Vector3d& velocity);

/// One flight, defined by its state at a reference time. Immutable.
class BallTrajectory {
 public:
  BallTrajectory() = default;
  /// Throws InputError on non-finite state or invalid parameters.
  BallTrajectory(const BallState& reference, const BallParameters& parameters);

  const BallState& reference() const { return reference_; }
  const BallParameters& parameters() const { return parameters_; }

  /// State at time t (t may lie before the reference time: the flight is
  /// integrated backwards). Closed form without drag; with drag RK4 from the
  /// reference with steps of at most parameters().integration_step.
  BallState stateAt(double t) const;
  Eigen::Vector3d position(double t) const { return stateAt(t).position; }
  Eigen::Vector3d velocity(double t) const { return stateAt(t).velocity; }

  /// Advances a state by dt (any sign) with the same method as stateAt.
  BallState propagate(const BallState& from, double dt) const;

 private:
  BallState reference_;
  BallParameters parameters_;
};

}  // namespace catchopt
