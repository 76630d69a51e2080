// The C2 spline on non-uniform knots (KnotSplinePath), the waypoint and
// sampled paths built on it, and the joint-limit check along a path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/path_joint_limits.hpp"
#include "catchopt/core/path/sampled_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/path/waypoint_path.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {
namespace {

struct Sample {
  Eigen::VectorXd q, dq, ddq;
};
Sample at(const GeometricPath& path, double s) {
  Sample x{Eigen::VectorXd(path.dof()), Eigen::VectorXd(path.dof()), Eigen::VectorXd(path.dof())};
  path.evaluate(s, x.q, x.dq, x.ddq);
  return x;
}

// Five 3-joint waypoints with chords of different lengths.
Eigen::MatrixXd waypoints() {
  Eigen::MatrixXd w(5, 3);
  w << 0.0, 0.0, 0.0,     //
      0.4, -0.2, 0.1,     //
      0.5, 0.3, 0.6,      //
      1.4, 0.1, 0.2,      //
      1.5, -0.4, -0.3;
  return w;
}

void expectC2AndInterpolating(const KnotSplinePath& path) {
  const Eigen::VectorXd& knots = path.knots();
  for (Eigen::Index k = 0; k < knots.size(); ++k) {
    EXPECT_LT((at(path, knots(k)).q - path.points().row(k).transpose()).norm(), 1e-12) << "knot " << k;
  }
  // Left and right limits at the interior knots. Each piece is a cubic, so
  // its values at the knot follow exactly from a Taylor expansion about a
  // point inside it (the third derivative from two values of the linear q''):
  // q(s_k) = q(x) + q'(x) d + q''(x) d^2 / 2 + q''' d^3 / 6 with d = s_k - x.
  auto limit = [&](double knot, double d) {
    const Sample inside = at(path, knot - d), further = at(path, knot - 2 * d);
    const Eigen::VectorXd third = (inside.ddq - further.ddq) / d;
    return Sample{inside.q + inside.dq * d + inside.ddq * (d * d / 2) + third * (d * d * d / 6),
                  inside.dq + inside.ddq * d + third * (d * d / 2), inside.ddq + third * d};
  };
  const double delta = 1e-3;  // below half the smallest knot spacing of the tests
  for (Eigen::Index k = 1; k + 1 < knots.size(); ++k) {
    const Sample left = limit(knots(k), delta), right = limit(knots(k), -delta);
    EXPECT_LT((left.q - right.q).norm(), 1e-9) << "q at knot " << k;
    EXPECT_LT((left.dq - right.dq).norm(), 1e-9) << "q' at knot " << k;
    EXPECT_LT((left.ddq - right.ddq).norm(), 1e-9) << "q'' at knot " << k;
    EXPECT_LT((left.q - path.points().row(k).transpose()).norm(), 1e-9) << "q at knot " << k;
  }
  // q' and q'' against central differences of q and q' (step 1e-5: error
  // ~1e-10 q''' for q', truncation and rounding below 1e-6), away from the
  // knots where the third derivative jumps.
  const double h = 1e-5;
  for (double s : {0.013, 0.21, 0.37, 0.47, 0.63, 0.88, 0.97}) {
    const Sample x = at(path, s), plus = at(path, s + h), minus = at(path, s - h);
    EXPECT_LT((x.dq - (plus.q - minus.q) / (2 * h)).norm(), 1e-7) << "s = " << s;
    EXPECT_LT((x.ddq - (plus.dq - minus.dq) / (2 * h)).norm(), 1e-6) << "s = " << s;
  }
}

TEST(KnotSplinePath, UniformKnotsGiveTheUniformSpline) {
  const Eigen::MatrixXd points = waypoints();
  const Eigen::VectorXd knots = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  const KnotSplinePath natural(knots, points);
  const SplinePath uniform(points);
  const Eigen::VectorXd d0 = Eigen::Vector3d(0.3, -1.0, 0.2), d1 = Eigen::Vector3d(-0.5, 0.0, 1.0);
  const KnotSplinePath clamped(knots, points, SplineEnd::clamped(d0), SplineEnd::clamped(d1));
  const SplinePath uniform_clamped(points, d0, d1);
  for (double s = 0.0; s <= 1.0; s += 0.0625) {
    EXPECT_LT((at(natural, s).q - at(uniform, s).q).norm(), 1e-13);
    EXPECT_LT((at(natural, s).ddq - at(uniform, s).ddq).norm(), 1e-11);
    EXPECT_LT((at(clamped, s).dq - at(uniform_clamped, s).dq).norm(), 1e-12);
  }
}

TEST(KnotSplinePath, NotAKnotReproducesACubicExactly) {
  // A cubic polynomial is a spline with every end condition that it meets;
  // not-a-knot needs no end data, so it must return the cubic itself.
  Eigen::VectorXd knots(6);
  knots << 0.0, 0.07, 0.3, 0.45, 0.8, 1.0;
  auto cubic = [](double s) { return 0.2 - 1.1 * s + 2.5 * s * s - 1.7 * s * s * s; };
  Eigen::MatrixXd points(6, 1);
  for (int k = 0; k < 6; ++k) points(k, 0) = cubic(knots(k));
  const KnotSplinePath path(knots, points, SplineEnd::notAKnot(), SplineEnd::notAKnot());
  for (double s : {0.0, 0.05, 0.2, 0.5, 0.77, 1.0}) {
    const Sample x = at(path, s);
    EXPECT_NEAR(x.q(0), cubic(s), 1e-13);
    EXPECT_NEAR(x.dq(0), -1.1 + 5.0 * s - 5.1 * s * s, 1e-12);
    EXPECT_NEAR(x.ddq(0), 5.0 - 10.2 * s, 1e-11);
  }
}

TEST(WaypointPath, InterpolatesTheWaypointsAndIsC2) {
  const WaypointPath chord(waypoints());
  expectC2AndInterpolating(chord);
  // Natural ends.
  EXPECT_LT(at(chord, 0.0).ddq.norm(), 1e-12);
  EXPECT_LT(at(chord, 1.0).ddq.norm(), 1e-12);
  Eigen::VectorXd knots(5);
  knots << 0.0, 0.1, 0.5, 0.55, 1.0;
  const WaypointPath given(waypoints(), knots);
  expectC2AndInterpolating(given);
  EXPECT_EQ(given.knots(), knots);
}

TEST(WaypointPath, ChordLengthKnotsAreMonotoneAndProportionalToTheChords) {
  const Eigen::MatrixXd w = waypoints();
  const Eigen::VectorXd knots = WaypointPath::chordLengthKnots(w);
  ASSERT_EQ(knots.size(), 5);
  EXPECT_EQ(knots(0), 0.0);
  EXPECT_EQ(knots(4), 1.0);
  double total = 0.0;
  for (int k = 0; k < 4; ++k) total += (w.row(k + 1) - w.row(k)).norm();
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(knots(k + 1), knots(k));
    EXPECT_NEAR(knots(k + 1) - knots(k), (w.row(k + 1) - w.row(k)).norm() / total, 1e-15);
  }
  // Two waypoints: the straight line at unit speed in s times its length.
  Eigen::MatrixXd line(2, 2);
  line << 0.0, 0.0, 3.0, 4.0;
  const WaypointPath straight(line);
  const Sample mid = at(straight, 0.25);
  EXPECT_LT((mid.q - Eigen::Vector2d(0.75, 1.0)).norm(), 1e-14);
  EXPECT_LT((mid.dq - Eigen::Vector2d(3.0, 4.0)).norm(), 1e-13);
}

TEST(WaypointPath, HonoursGivenEndTangents) {
  const Eigen::VectorXd d0 = Eigen::Vector3d(0.5, -0.2, 0.1), d1 = Eigen::Vector3d(0.0, 0.0, 0.0);
  const WaypointPath both(waypoints(), {}, d0, d1);
  EXPECT_LT((at(both, 0.0).dq - d0).norm(), 1e-12);
  EXPECT_LT((at(both, 1.0).dq - d1).norm(), 1e-12);
  expectC2AndInterpolating(both);
  const WaypointPath start_only(waypoints(), {}, d0, std::nullopt);
  EXPECT_LT((at(start_only, 0.0).dq - d0).norm(), 1e-12);
  EXPECT_LT(at(start_only, 1.0).ddq.norm(), 1e-12);
}

TEST(WaypointPath, RefusesBadWaypointsWithOneLine) {
  auto refused = [](auto make, const std::string& expected) {
    try {
      make();
      ADD_FAILURE() << "accepted, expected: " << expected;
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  };
  Eigen::MatrixXd repeated = waypoints();
  repeated.row(3) = repeated.row(2);
  refused([&] { WaypointPath p(repeated); }, "waypoint 4 repeats waypoint 3");
  Eigen::VectorXd knots(5);
  knots << 0.0, 0.4, 0.3, 0.6, 1.0;
  refused([&] { WaypointPath p(waypoints(), knots); }, "knot 3 (s = 0.3) follows s = 0.4");
  knots << 0.1, 0.2, 0.3, 0.6, 1.0;
  refused([&] { WaypointPath p(waypoints(), knots); }, "from s = 0 to s = 1");
  refused([&] { WaypointPath p(waypoints(), Eigen::Vector3d(0.0, 0.5, 1.0)); }, "3 knots for 5 points");
  Eigen::MatrixXd nan = waypoints();
  nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  refused([&] { WaypointPath p(nan); }, "finite");
  refused([&] { WaypointPath p(waypoints(), {}, Eigen::Vector2d(0.0, 0.0)); }, "start slope has 2 entries");
}

// O(h^4): the spline through samples of a smooth function.
double sampledError(int count, bool graded, int derivative) {
  Eigen::VectorXd s(count);
  Eigen::MatrixXd q(count, 2);
  auto f = [](double x) { return Eigen::Vector2d(std::sin(3.0 * x) + 0.5 * x, std::exp(-x) * std::cos(2.0 * x)); };
  auto df = [](double x) {
    return Eigen::Vector2d(3.0 * std::cos(3.0 * x) + 0.5, -std::exp(-x) * (std::cos(2.0 * x) + 2.0 * std::sin(2.0 * x)));
  };
  for (int k = 0; k < count; ++k) {
    const double u = static_cast<double>(k) / (count - 1);
    s(k) = graded ? u * u * (3.0 - 2.0 * u) * 0.5 + 0.5 * u : u;  // non-uniform, spacing ratio 1.5 : 0.5
    q.row(k) = f(s(k)).transpose();
  }
  const SampledPath path(s, q);
  double error = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double x = i / 2000.0;
    const Sample a = at(path, x);
    const Eigen::Vector2d exact = derivative == 0 ? f(x) : df(x);
    error = std::max(error, ((derivative == 0 ? a.q : a.dq) - exact).lpNorm<Eigen::Infinity>());
  }
  return error;
}

TEST(SampledPath, ReproducesASmoothFunctionToFourthOrder) {
  for (bool graded : {false, true}) {
    const double coarse = sampledError(21, graded, 0), fine = sampledError(41, graded, 0);
    // Halving h divides an O(h^4) error by ~16, up to the mesh's ratio.
    EXPECT_GT(coarse / fine, 12.0) << (graded ? "graded" : "uniform") << ": " << coarse << " -> " << fine;
    EXPECT_LT(fine, 2e-6) << (graded ? "graded" : "uniform");
  }
  // q' converges as O(h^3).
  const double coarse = sampledError(21, false, 1), fine = sampledError(41, false, 1);
  EXPECT_GT(coarse / fine, 6.0) << coarse << " -> " << fine;
}

TEST(SampledPath, RefusesTooFewOrUnorderedSamples) {
  EXPECT_THROW(SampledPath(Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::MatrixXd::Zero(3, 2)), InputError);
  Eigen::VectorXd s(4);
  s << 0.0, 0.5, 0.5, 1.0;
  EXPECT_THROW(SampledPath(s, Eigen::MatrixXd::Zero(4, 2)), InputError);
}

TEST(PathJointLimits, FindsTheExcursionBetweenGridPoints) {
  const Model model = loadUrdf(defaultRobotPath());
  // Joint 3 (index 2): q(s) = c (s - 1.5 s^2 + 0.5 s^3) (Hermite with q(0) =
  // q(1) = 0, q'(0) = c, q'(1) = -c/2), maximum at s* = 1 - 1/sqrt(3),
  // between grid points; c puts it 0.05 rad above the upper limit.
  const double s_star = 1.0 - 1.0 / std::sqrt(3.0);
  const double shape = s_star - 1.5 * s_star * s_star + 0.5 * s_star * s_star * s_star;
  const double c = (model.position_upper(2) + 0.05) / shape;
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(6), dq0 = zero, dq1 = zero;
  dq0(2) = c;
  dq1(2) = -0.5 * c;
  const CubicPath leaving(zero, zero, dq0, dq1);
  const auto excursion = checkPathJointLimits(leaving, model, {7, 1e-9});
  ASSERT_TRUE(excursion.has_value());
  EXPECT_EQ(excursion->joint, 2);
  EXPECT_NEAR(excursion->s, s_star, 1e-9);
  EXPECT_NEAR(excursion->q, model.position_upper(2) + 0.05, 1e-12);
  EXPECT_NEAR(excursion->excess, 0.05, 1e-12);
  const std::string message = describeExcursion(*excursion);
  EXPECT_NE(message.find("joint 3's range [-1.91986, 1.22173] rad at s = 0.42265"), std::string::npos) << message;

  // The same shape 0.05 rad below the limit stays inside.
  dq0(2) = (model.position_upper(2) - 0.05) / shape;
  dq1(2) = -0.5 * dq0(2);
  EXPECT_FALSE(checkPathJointLimits(CubicPath(zero, zero, dq0, dq1), model).has_value());
  // A waypoint path whose end leaves joint 1's lower limit.
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(3, 6);
  w(1, 0) = -1.0;
  w(2, 0) = model.position_lower(0) - 0.1;
  const auto end = checkPathJointLimits(WaypointPath(w), model);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->joint, 0);
  EXPECT_EQ(end->s, 1.0);
  EXPECT_THROW(checkPathJointLimits(WaypointPath(w.leftCols(3)), model), InputError);
}

}  // namespace
}  // namespace catchopt
