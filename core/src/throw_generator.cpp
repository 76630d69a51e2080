// Seeded random throws (throw_generator.hpp).
#include "catchopt/core/ball/throw_generator.hpp"

#include <cmath>

#include "catchopt/core/error.hpp"

namespace catchopt {

bool ThrowDistribution::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& text) {
    if (error) *error = "throw distribution: " + text;
    return false;
  };
  if (!nominal_position.allFinite() || !nominal_velocity.allFinite() || !aim_centre.allFinite() ||
      !std::isfinite(ground_height))
    return fail("positions and velocities must be finite");
  if (!(nominal_velocity.norm() > 0.0)) return fail("nominal_velocity must be nonzero");
  if (!(launch_radius >= 0.0 && std::isfinite(launch_radius))) return fail("launch_radius must be >= 0 [m]");
  if (!(speed_factor_min > 0.0 && speed_factor_min <= speed_factor_max && std::isfinite(speed_factor_max)))
    return fail("speed factors must satisfy 0 < speed_factor_min <= speed_factor_max");
  constexpr double kRightAngle = 1.5707963267948966;
  if (!(azimuth_spread >= 0.0 && azimuth_spread < kRightAngle) ||
      !(elevation_spread >= 0.0 && elevation_spread < kRightAngle))
    return fail("azimuth_spread and elevation_spread must be in [0, pi/2) [rad]");
  return true;
}

ThrowGenerator::ThrowGenerator(const ThrowDistribution& distribution, std::uint64_t seed)
    : distribution_(distribution), engine_(seed) {
  std::string error;
  if (!distribution_.IsValid(&error)) throw InputError(error);
}

double ThrowGenerator::uniform(double lo, double hi) {
  // 53 random bits mapped onto [0, 1): the same on every standard library.
  const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

Eigen::Vector3d ThrowGenerator::uniformInBall(const Eigen::Vector3d& centre, double radius) {
  // Rejection from the enclosing cube: uniform in volume, no special cases.
  for (;;) {
    const Eigen::Vector3d p(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
    if (p.squaredNorm() <= 1.0) return centre + radius * p;
  }
}

Throw ThrowGenerator::next() {
  const ThrowDistribution& d = distribution_;
  Throw result;
  Eigen::Vector3d p0 = uniformInBall(d.nominal_position, d.launch_radius);
  if (p0.z() < d.ground_height) p0.z() = 2.0 * d.ground_height - p0.z();
  result.state.position = p0;
  result.speed = d.nominal_velocity.norm() * uniform(d.speed_factor_min, d.speed_factor_max);
  const Eigen::Vector2d to_robot = d.aim_centre.head<2>() - p0.head<2>();
  const double towards = to_robot.squaredNorm() > 0.0 ? std::atan2(to_robot.y(), to_robot.x()) : 0.0;
  const Eigen::Vector3d& v = d.nominal_velocity;
  const double nominal_elevation = std::atan2(v.z(), v.head<2>().norm());
  result.azimuth = towards + uniform(-d.azimuth_spread, d.azimuth_spread);
  result.elevation = nominal_elevation + uniform(-d.elevation_spread, d.elevation_spread);
  const double horizontal = result.speed * std::cos(result.elevation);
  result.state.velocity = Eigen::Vector3d(horizontal * std::cos(result.azimuth), horizontal * std::sin(result.azimuth),
                                          result.speed * std::sin(result.elevation));
  return result;
}

}  // namespace catchopt
