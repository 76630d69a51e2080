// The seeded throw generator: every draw inside its documented ranges, the
// same seed the same throws.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/core/ball/throw_generator.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

double wrapped(double angle) { return std::remainder(angle, 2.0 * 3.14159265358979323846); }

TEST(ThrowGenerator, EveryThrowIsInsideItsRanges) {
  const ThrowDistribution d;
  ThrowGenerator generator(d, 11);
  const double nominal_speed = d.nominal_velocity.norm();
  const double nominal_elevation = std::atan2(d.nominal_velocity.z(), d.nominal_velocity.head<2>().norm());
  double lowest_factor = 2.0, highest_factor = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Throw t = generator.next();
    // Launch point: within launch_radius of the nominal one, above the floor.
    EXPECT_LE((t.state.position - d.nominal_position).norm(), d.launch_radius + 1e-12);
    EXPECT_GE(t.state.position.z(), d.ground_height);
    // Speed: the factor band; the velocity has that speed.
    const double factor = t.speed / nominal_speed;
    EXPECT_GE(factor, d.speed_factor_min);
    EXPECT_LE(factor, d.speed_factor_max);
    EXPECT_NEAR(t.state.velocity.norm(), t.speed, 1e-12);
    lowest_factor = std::min(lowest_factor, factor);
    highest_factor = std::max(highest_factor, factor);
    // Direction: towards the robot's axis within the azimuth spread, the
    // nominal elevation within its spread, as the velocity itself says.
    const Eigen::Vector2d to_robot = d.aim_centre.head<2>() - t.state.position.head<2>();
    const double heading = std::atan2(t.state.velocity.y(), t.state.velocity.x());
    EXPECT_LE(std::abs(wrapped(heading - std::atan2(to_robot.y(), to_robot.x()))), d.azimuth_spread + 1e-12);
    const double elevation = std::atan2(t.state.velocity.z(), t.state.velocity.head<2>().norm());
    EXPECT_LE(std::abs(elevation - nominal_elevation), d.elevation_spread + 1e-12);
  }
  // The band is filled, not collapsed onto one value.
  EXPECT_LT(lowest_factor, 0.91);
  EXPECT_GT(highest_factor, 1.09);
}

TEST(ThrowGenerator, TheSameSeedGivesTheSameThrows) {
  ThrowGenerator a(ThrowDistribution{}, 7), b(ThrowDistribution{}, 7), c(ThrowDistribution{}, 8);
  bool differs = false;
  for (int i = 0; i < 50; ++i) {
    const Throw ta = a.next(), tb = b.next(), tc = c.next();
    EXPECT_EQ(ta.state.position, tb.state.position);
    EXPECT_EQ(ta.state.velocity, tb.state.velocity);
    differs = differs || ta.state.position != tc.state.position;
  }
  EXPECT_TRUE(differs);
}

TEST(ThrowGenerator, ANarrowDistributionGivesTheNominalThrow) {
  ThrowDistribution d;
  d.launch_radius = 0.0;
  d.speed_factor_min = d.speed_factor_max = 1.0;
  d.azimuth_spread = d.elevation_spread = 0.0;
  ThrowGenerator generator(d, 3);
  const Throw t = generator.next();
  EXPECT_LT((t.state.position - d.nominal_position).norm(), 1e-15);
  // The report's ball is aimed straight at the robot's axis: the nominal velocity back.
  EXPECT_LT((t.state.velocity - d.nominal_velocity).norm(), 1e-12);
}

TEST(ThrowGenerator, RefusesBadRanges) {
  ThrowDistribution d;
  d.speed_factor_min = 1.2;
  EXPECT_THROW(ThrowGenerator(d, 1), InputError);
  d = ThrowDistribution{};
  d.launch_radius = std::nan("");
  EXPECT_THROW(ThrowGenerator(d, 1), InputError);
  d = ThrowDistribution{};
  d.azimuth_spread = 100.0 * kDegree;
  EXPECT_THROW(ThrowGenerator(d, 1), InputError);
}

}  // namespace
}  // namespace catchopt
