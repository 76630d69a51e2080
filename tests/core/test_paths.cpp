// QuarticPath (the report's regeneration) and SplinePath.
#include <gtest/gtest.h>

#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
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

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double value : values) v(i++) = value;
  return v;
}

TEST(QuarticPath, MeetsItsFourConditionsExactly) {
  const CubicPath old_path(vec({0, 0.1, -0.2}), vec({1.0, -0.5, 0.4}), vec({0, 0, 0}), vec({0, 0, 0}));
  const Eigen::VectorXd q_new = vec({1.2, -0.4, 0.3});
  const double s_now = 0.3;
  const QuarticPath path = QuarticPath::regenerate(old_path, s_now, q_new, 40);
  const Sample start = at(path, 0.0), end = at(path, 1.0), old_now = at(old_path, s_now);
  EXPECT_LT((start.q - old_now.q).norm(), 1e-13);
  EXPECT_LT((start.dq - (1.0 - s_now) * old_now.dq).norm(), 1e-13);
  EXPECT_LT((end.q - q_new).norm(), 1e-13);
  EXPECT_LT(end.dq.norm(), 1e-13);
}

TEST(QuarticPath, ReducesToTheOldPathWhenTheCatchPointStays) {
  // Old cubic ending at rest: its remaining part is a polynomial meeting all
  // four conditions, so the fit has zero residual and returns it.
  const CubicPath cubic(vec({0, 0.1}), vec({1.0, -0.5}), vec({0.3, -0.2}), vec({0, 0}));
  for (double s_now : {0.0, 0.25, 0.6}) {
    const QuarticPath path = QuarticPath::regenerate(cubic, s_now, vec({1.0, -0.5}));
    for (double s : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      const Sample a = at(path, s), b = at(cubic, s_now + (1.0 - s_now) * s);
      EXPECT_LT((a.q - b.q).norm(), 1e-12);
      EXPECT_LT((a.dq - (1.0 - s_now) * b.dq).norm(), 1e-11);
    }
  }
  // Old quartic: regenerating it from itself returns itself.
  Eigen::MatrixXd c(1, 5);
  c << 0.1, 0.2, 0.3, 0.0, 0.0;
  // enforce q'(1) = 0: 0.2 + 2*0.3 + 3 c3 + 4 c4 = 0 with c3 = 0 -> c4 = -0.2
  c(0, 4) = -0.2;
  const QuarticPath quartic(c);
  const QuarticPath same = QuarticPath::regenerate(quartic, 0.0, at(quartic, 1.0).q, 25);
  EXPECT_LT((same.coefficients() - c).norm(), 1e-12);
}

TEST(QuarticPath, FifthCoefficientMinimisesTheChange) {
  // Perturbing the free direction h(s) = s^2 (1 - s)^2 (which keeps all four
  // conditions) can only increase the fitted sum of squares.
  const CubicPath old_path(vec({0.0}), vec({1.0}), vec({0.0}), vec({0.0}));
  const QuarticPath path = QuarticPath::regenerate(old_path, 0.2, vec({1.3}), 30);
  auto change = [&](double epsilon) {
    double sum = 0.0;
    for (int i = 0; i < 30; ++i) {
      const double s = i / 29.0;
      const double h = s * s * (1 - s) * (1 - s);
      const double diff = at(path, s).q(0) + epsilon * h - at(old_path, 0.2 + 0.8 * s).q(0);
      sum += diff * diff;
    }
    return sum;
  };
  EXPECT_LT(change(0.0), change(1e-3));
  EXPECT_LT(change(0.0), change(-1e-3));
}

// The chord variant: the same four conditions, the free direction fitted to
// the straight line to the new end; after an old path aimed far off it is
// nearer that line (shorter) than the report's regeneration.
TEST(QuarticPath, TowardsChordMeetsTheConditionsAndMinimisesTheChangeFromTheLine) {
  const CubicPath old_path(vec({0.0, 0.0}), vec({3.0, -2.0}), vec({3.0, -2.0}), vec({3.0, -2.0}));
  const Eigen::VectorXd q_new = vec({0.4, 0.5});
  const double s_now = 0.02;
  const QuarticPath path = QuarticPath::regenerateTowardsChord(old_path, s_now, q_new, 30);
  const Sample start = at(path, 0.0), end = at(path, 1.0), old_now = at(old_path, s_now);
  EXPECT_LT((start.q - old_now.q).norm(), 1e-13);
  EXPECT_LT((start.dq - (1.0 - s_now) * old_now.dq).norm(), 1e-13);
  EXPECT_LT((end.q - q_new).norm(), 1e-13);
  EXPECT_LT(end.dq.norm(), 1e-13);
  const auto change = [&](const QuarticPath& p, double epsilon) {
    double sum = 0.0;
    for (int i = 0; i < 30; ++i) {
      const double s = i / 29.0, h = s * s * (1 - s) * (1 - s);
      const Eigen::VectorXd line = old_now.q + s * (q_new - old_now.q);
      sum += (at(p, s).q + epsilon * Eigen::VectorXd::Constant(2, h) - line).squaredNorm();
    }
    return sum;
  };
  EXPECT_LT(change(path, 0.0), change(path, 1e-3));
  EXPECT_LT(change(path, 0.0), change(path, -1e-3));
  // Joint-space length: the report's regeneration follows the old path
  // towards (3, -2) before it turns; the chord variant turns sooner.
  const QuarticPath report = QuarticPath::regenerate(old_path, s_now, q_new, 30);
  const auto length = [&](const QuarticPath& p) {
    double sum = 0.0;
    for (int i = 0; i < 200; ++i) sum += (at(p, (i + 1) / 200.0).q - at(p, i / 200.0).q).norm();
    return sum;
  };
  EXPECT_LT(length(path), 0.8 * length(report));
  EXPECT_THROW(QuarticPath::regenerateTowardsChord(old_path, 1.0, q_new), InputError);
  EXPECT_THROW(QuarticPath::regenerateTowardsChord(old_path, 0.5, vec({1.0})), InputError);
}

TEST(SplinePath, InterpolatesWithContinuousSecondDerivative) {
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd points(11, 2);
  for (int k = 0; k < 11; ++k) points.row(k) << normal(random), normal(random);
  const SplinePath spline(points);
  for (int k = 0; k < 11; ++k) EXPECT_LT((at(spline, k / 10.0).q - points.row(k).transpose()).norm(), 1e-12);
  for (int k = 1; k < 10; ++k) {
    const double s = k / 10.0;
    const Sample left = at(spline, s - 1e-9), right = at(spline, s + 1e-9);
    // A jump would be O(1); across 2e-9 the smooth change is ~1e-6.
    EXPECT_LT((left.dq - right.dq).norm(), 1e-5);
    EXPECT_LT((left.ddq - right.ddq).norm(), 1e-4);
  }
  EXPECT_LT(at(spline, 0.0).ddq.norm(), 1e-12);  // natural ends
  EXPECT_LT(at(spline, 1.0).ddq.norm(), 1e-12);
  // q' is the derivative of q (central difference).
  const double s = 0.437, h = 1e-6;
  EXPECT_LT(((at(spline, s + h).q - at(spline, s - h).q) / (2 * h) - at(spline, s).dq).norm(), 1e-7);
}

TEST(SplinePath, ClampedSplineReproducesACubicExactly) {
  const CubicPath cubic(vec({0, 0.1}), vec({1.0, -0.5}), vec({0.3, -0.2}), vec({-0.4, 0.6}));
  Eigen::MatrixXd points(7, 2);
  for (int k = 0; k < 7; ++k) points.row(k) = at(cubic, k / 6.0).q.transpose();
  const SplinePath spline(points, vec({0.3, -0.2}), vec({-0.4, 0.6}));
  for (double s : {0.0, 0.05, 0.33, 0.5, 0.91, 1.0}) {
    const Sample a = at(spline, s), b = at(cubic, s);
    EXPECT_LT((a.q - b.q).norm(), 1e-12);
    EXPECT_LT((a.dq - b.dq).norm(), 1e-11);
    EXPECT_LT((a.ddq - b.ddq).norm(), 1e-10);
  }
}

// Quartic and spline paths feed the path dynamics: m(s) = M(q) q'(s) and
// c(s) = M q'' + C(q, q') q' with the paths' own derivatives.
TEST(Paths, FeedThePathDynamics) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  Eigen::VectorXd q_catch(6);
  q_catch << 0.0, 1.0486, -0.1952, 0.0, -1.3381, 0.0;
  const CubicPath cubic(Eigen::VectorXd::Zero(6), q_catch, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  const QuarticPath quartic = QuarticPath::regenerate(cubic, 0.2, q_catch + Eigen::VectorXd::Constant(6, 0.05));
  Eigen::MatrixXd points(9, 6);
  for (int k = 0; k < 9; ++k) points.row(k) = at(cubic, k / 8.0).q.transpose();
  const SplinePath spline(points);
  Eigen::VectorXd s(3);
  s << 0.1, 0.45, 0.8;
  for (const GeometricPath* path : {static_cast<const GeometricPath*>(&quartic), static_cast<const GeometricPath*>(&spline)}) {
    PathDynamicsCoefficients out;
    computePathDynamics(model, data, *path, s, out);
    for (int k = 0; k < 3; ++k) {
      const Sample x = at(*path, s(k));
      crba(model, data, x.q);
      const Eigen::MatrixXd mass = data.M;
      EXPECT_LT((out.m.col(k) - mass * x.dq).norm(), 1e-9);
      computeCoriolisMatrix(model, data, x.q, x.dq);
      EXPECT_LT((out.c.col(k) - (mass * x.ddq + data.C * x.dq)).norm(), 1e-8);
    }
  }
}

TEST(Paths, BadInput) {
  EXPECT_THROW(SplinePath(Eigen::MatrixXd::Zero(1, 3)), InputError);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(4, 2);
  bad(2, 1) = std::nan("");
  EXPECT_THROW(SplinePath{bad}, InputError);
  EXPECT_THROW(QuarticPath(Eigen::MatrixXd::Zero(2, 4)), InputError);
  const CubicPath cubic(vec({0.0}), vec({1.0}), vec({0.0}), vec({0.0}));
  EXPECT_THROW(QuarticPath::regenerate(cubic, 1.0, vec({1.0})), InputError);
  EXPECT_THROW(QuarticPath::regenerate(cubic, 0.5, vec({1.0, 2.0})), InputError);
  EXPECT_THROW(QuarticPath::regenerate(cubic, 0.5, vec({std::nan("")})), InputError);
}

}  // namespace
}  // namespace catchopt
