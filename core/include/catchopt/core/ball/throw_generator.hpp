#pragma once
// Seeded random throws about a nominal one, for studies over many throws.
//
// A throw is drawn in three steps, each from its own documented range:
//  1. the launch point, uniform in the ball of radius launch_radius about the
//     nominal launch point, mirrored above the floor (a point below
//     ground_height is reflected in it, so a floor-level nominal launch keeps
//     its density);
//  2. the launch speed, |v_nominal| times a factor uniform in
//     [speed_factor_min, speed_factor_max];
//  3. the direction, aimed at the robot: its azimuth points from the launch
//     point at the vertical axis through aim_centre (the robot's workspace
//     centre) turned by an angle uniform in +-azimuth_spread, its elevation
//     is the nominal velocity's turned by an angle uniform in
//     +-elevation_spread.
// Whether a throw can be caught is not the generator's business: that is the
// catchability classification (control/catchability.hpp), which a study
// applies to every throw drawn.
//
// The same seed gives the same sequence of throws on every platform
// (std::mt19937_64 and our own mapping of its bits onto [0, 1), not
// std::uniform_real_distribution, whose algorithm the standard leaves open).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

#include "catchopt/core/ball/ball_flight.hpp"

namespace catchopt {

struct ThrowDistribution {
  /// The nominal throw: the report's ball, from the floor 2 m in front of the robot.
  Eigen::Vector3d nominal_position = Eigen::Vector3d(2.0, 0.0, 0.0);      ///< [m]
  Eigen::Vector3d nominal_velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);   ///< [m/s]
  /// Radius of the launch-point ball about nominal_position [m], >= 0.
  double launch_radius = 0.35;
  /// The floor [m]: launch points below it are mirrored above it.
  double ground_height = 0.0;
  /// Launch speed factors on |nominal_velocity|, 0 < min <= max.
  double speed_factor_min = 0.9;
  double speed_factor_max = 1.1;
  /// The robot the throws are aimed at: the vertical axis through aim_centre
  /// [m] (the IRB 120's workspace centre, its shoulder).
  Eigen::Vector3d aim_centre = Eigen::Vector3d(0.0, 0.0, 0.29);
  /// Half-widths of the direction's spread [rad], in [0, pi/2).
  double azimuth_spread = 5.0 * 3.14159265358979323846 / 180.0;
  double elevation_spread = 5.0 * 3.14159265358979323846 / 180.0;

  bool IsValid(std::string* error) const;
};

struct Throw {
  BallState state;                                 ///< at t = 0
  double speed = 0.0;      ///< launch speed [m/s]
  double azimuth = 0.0;    ///< of the velocity, from the x axis [rad]
  double elevation = 0.0;  ///< of the velocity above the horizontal [rad]
};

class ThrowGenerator {
 public:
  /// distribution: valid (throws InputError otherwise).
  ThrowGenerator(const ThrowDistribution& distribution, std::uint64_t seed);

  /// The next throw of the sequence.
  Throw next();

  const ThrowDistribution& distribution() const { return distribution_; }

 private:
  double uniform(double lo, double hi);
  Eigen::Vector3d uniformInBall(const Eigen::Vector3d& centre, double radius);

  ThrowDistribution distribution_;
  std::mt19937_64 engine_;
};

}  // namespace catchopt
