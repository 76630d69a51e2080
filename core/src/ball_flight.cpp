#include "catchopt/core/ball/ball_flight.hpp"

#include <cmath>
#include <numbers>

#include "catchopt/core/error.hpp"

namespace catchopt {

double BallParameters::dragPerMass() const {
  if (!drag_enabled) return 0.0;
  const double area = std::numbers::pi * radius * radius;
  return 0.5 * air_density * drag_coefficient * area / mass;
}

bool BallParameters::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(std::isfinite(radius) && radius > 0.0)) return fail("ball radius must be finite and > 0");
  if (!(std::isfinite(mass) && mass > 0.0)) return fail("ball mass must be finite and > 0");
  if (!(std::isfinite(drag_coefficient) && drag_coefficient >= 0.0)) return fail("drag coefficient must be >= 0");
  if (!(std::isfinite(air_density) && air_density >= 0.0)) return fail("air density must be >= 0");
  if (!gravity.allFinite()) return fail("gravity must be finite");
  if (!(std::isfinite(integration_step) && integration_step > 0.0)) return fail("integration step must be > 0");
  return true;
}

Eigen::Vector3d ballAcceleration(const BallParameters& parameters, const Eigen::Vector3d& velocity) {
  return parameters.gravity - parameters.dragPerMass() * velocity.norm() * velocity;
}

BallTrajectory::BallTrajectory(const BallState& reference, const BallParameters& parameters)
    : reference_(reference), parameters_(parameters) {
  std::string error;
  if (!parameters.IsValid(&error)) throw InputError("ball parameters: " + error);
  if (!std::isfinite(reference.t) || !reference.position.allFinite() || !reference.velocity.allFinite()) {
    throw InputError("ball state: time, position and velocity must be finite");
  }
}

namespace {
// One classical RK4 step of the first-order system (p, v)' = (v, a(v)).
BallState rk4Step(const BallParameters& parameters, const BallState& x, double h) {
  const Eigen::Vector3d v1 = x.velocity;
  const Eigen::Vector3d a1 = ballAcceleration(parameters, v1);
  const Eigen::Vector3d v2 = x.velocity + 0.5 * h * a1;
  const Eigen::Vector3d a2 = ballAcceleration(parameters, v2);
  const Eigen::Vector3d v3 = x.velocity + 0.5 * h * a2;
  const Eigen::Vector3d a3 = ballAcceleration(parameters, v3);
  const Eigen::Vector3d v4 = x.velocity + h * a3;
  const Eigen::Vector3d a4 = ballAcceleration(parameters, v4);
  BallState next;
  next.t = x.t + h;
  next.position = x.position + h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
  next.velocity = x.velocity + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  return next;
}
}  // namespace

BallState BallTrajectory::propagate(const BallState& from, double dt) const {
  if (!parameters_.drag_enabled || parameters_.dragPerMass() == 0.0) {
    BallState out;
    out.t = from.t + dt;
    out.position = from.position + dt * from.velocity + 0.5 * dt * dt * parameters_.gravity;
    out.velocity = from.velocity + dt * parameters_.gravity;
    return out;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / parameters_.integration_step)));
  const double h = dt / steps;
  BallState x = from;
  for (int i = 0; i < steps; ++i) x = rk4Step(parameters_, x, h);
  x.t = from.t + dt;
  return x;
}

BallState BallTrajectory::stateAt(double t) const {
  if (!std::isfinite(t)) throw InputError("ball trajectory: time must be finite");
  return propagate(reference_, t - reference_.t);
}

}  // namespace catchopt
