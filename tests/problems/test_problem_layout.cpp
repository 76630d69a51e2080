// Layouts, bounds, names and input validation of the path-parameter problems.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/bound_violation.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/test_support/synthetic_data.hpp"

namespace catchopt {
namespace {

TEST(PathProblemLayout, NamesCarryObjectiveDeviceAndLayout) {
  PathParameterData d = testing::randomData(2, 6, 3);
  EXPECT_EQ(makePathParameterProblem(d, {PathObjective::kTimeEnergy})->name(),
            "path_parameter/time-energy/speed_variables");
  PathProblemOptions options;
  options.device = SqrtDevice::kFloor;
  options.eliminate_acceleration = true;
  EXPECT_EQ(makePathParameterProblem(d, {PathObjective::kEnergy}, options)->name(),
            "path_parameter/energy/floor/eliminated");
}

TEST(PathProblemLayout, SizesAndFixedBoundaryValues) {
  PathParameterData d = testing::randomData(3, 8, 4);
  d.b_init = 0.5;
  d.b_end = 0.0;
  d.t_catch = 2.0;
  const int N = 8, K = 7, nq = 3;
  auto p = makePathParameterProblem(d, {PathObjective::kTime});
  EXPECT_EQ(p->numVariables(), K + 2 * N);
  // dynamics + torque + speed rows (free b_1..b_{N-2}) + time.
  EXPECT_EQ(p->numConstraints(), K + K * nq + (N - 2) + 1);
  Eigen::VectorXd lo(p->numVariables()), hi(p->numVariables());
  p->variableBounds(lo, hi);
  EXPECT_EQ(lo[K], 0.5);
  EXPECT_EQ(hi[K], 0.5);
  EXPECT_EQ(lo[K + N - 1], 0.0);
  EXPECT_EQ(hi[K + N - 1], 0.0);
  EXPECT_NEAR(hi[K + N], std::sqrt(0.5), 1e-15);  // e_0 <= sqrt(b_init)
  EXPECT_EQ(hi[K + 2 * N - 1], 0.0);              // e_{N-1} <= sqrt(b_end)
  Eigen::VectorXd x0(p->numVariables());
  p->startingPoint(x0);
  EXPECT_TRUE(((x0.array() >= lo.array()) && (x0.array() <= hi.array())).all());
}

TEST(PathProblemLayout, EliminatedLayoutHasOnlyInequalityRows) {
  PathParameterData d = testing::randomData(2, 9, 5);
  d.t_catch = 3.0;
  for (SqrtDevice device : {SqrtDevice::kSpeedVariables, SqrtDevice::kFloor}) {
    PathProblemOptions options;
    options.device = device;
    options.eliminate_acceleration = true;
    auto p = makePathParameterProblem(d, {PathObjective::kTime}, options);
    Eigen::VectorXd lo(p->numConstraints()), hi(p->numConstraints());
    p->constraintBounds(lo, hi);
    for (int k = 0; k < p->numConstraints(); ++k) EXPECT_LT(lo[k], hi[k]) << "row " << k;
  }
}

TEST(PathProblemLayout, PackUnpackRoundTripAndObjectiveMatchesVerifier) {
  PathParameterData d = testing::randomData(2, 10, 6);
  d.b_init = 1.0;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(10, 1.0, 0.0);
  const Eigen::VectorXd a = (b.tail(9) - b.head(9)) / (2.0 * d.ds);
  for (bool eliminate : {false, true}) {
    PathProblemOptions options;
    options.eliminate_acceleration = eliminate;
    auto p = makePathParameterProblem(d, {PathObjective::kEnergy}, options);
    Eigen::VectorXd a2, b2;
    const Eigen::VectorXd x = p->pack(a, b);
    p->unpack(x, a2, b2);
    EXPECT_LE((a2 - a).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LE((b2 - b).lpNorm<Eigen::Infinity>(), 1e-15);
    // With e = sqrt(b) the speed-variable objective is the physical E.
    EXPECT_NEAR(p->objective(x), verifyPathSolution(d, {PathObjective::kEnergy}, a, b).energy, 1e-12);
  }
}

TEST(PathProblemLayout, VelocityLimitsBecomeBoundsOnB) {
  PathParameterData d = testing::randomData(2, 5, 7);
  testing::setVelocityLimits(d, Eigen::Vector2d(1.0, 2.0));
  auto p = makePathParameterProblem(d, {PathObjective::kTime});
  EXPECT_TRUE(p->knownInfeasibility().empty());
  Eigen::VectorXd lo(p->numVariables()), hi(p->numVariables());
  p->variableBounds(lo, hi);
  // b_i <= v_j^2 / Q over both intervals next to point i.
  for (int i = 1; i < 4; ++i) {
    double expected = kInfinity;
    for (int interval : {i - 1, i}) {
      for (int j = 0; j < 2; ++j) {
        expected = std::min(expected, std::pow(d.velocity_limit[j], 2) / d.dq_squared_max(j, interval));
      }
    }
    EXPECT_NEAR(hi[4 + i], expected, 1e-12);
    EXPECT_LT(hi[4 + i], std::min(std::pow(1.0 / d.dq_grid(0, i), 2), std::pow(2.0 / d.dq_grid(1, i), 2)) + 1e-12);
  }
  // Faster than the joint speed limit allows: an infeasible problem, not bad input.
  d.b_init = 100.0;
  std::unique_ptr<PathParameterProblem> fast;
  ASSERT_NO_THROW(fast = makePathParameterProblem(d, {PathObjective::kTime}));
  EXPECT_NE(fast->knownInfeasibility().find("b_init = 100"), std::string::npos) << fast->knownInfeasibility();
  EXPECT_NE(fast->knownInfeasibility().find("velocity limit of joint"), std::string::npos);
  d.b_init = 0.0;
  d.b_end = 100.0;
  EXPECT_NE(makePathParameterProblem(d, {PathObjective::kTime})->knownInfeasibility().find("b_end = 100"),
            std::string::npos);
}

TEST(PathProblemLayout, MalformedDataIsRefused) {
  const PathParameterData good = testing::randomData(2, 6, 8);
  EXPECT_NO_THROW(makePathParameterProblem(good, {PathObjective::kTime}));
  auto expectRefused = [](PathParameterData d) { EXPECT_THROW(makePathParameterProblem(d, {PathObjective::kTime}), InputError); };
  PathParameterData d = good;
  d.num_points = 1;
  expectRefused(d);
  d = good;
  d.b_init = -0.1;
  expectRefused(d);
  d = good;
  d.b_init = std::nan("");
  expectRefused(d);
  d = good;
  d.m_mid(0, 0) = std::nan("");
  expectRefused(d);
  d = good;
  d.c_grid.resize(2, 3);
  expectRefused(d);
  d = good;
  d.tau_min[1] = d.tau_max[1];
  expectRefused(d);
  d = good;
  d.t_catch = 0.0;
  expectRefused(d);
  d = good;
  d = good;
  d.ds *= 1.01;
  expectRefused(d);
  PathProblemOptions options;
  options.device = SqrtDevice::kFloor;
  options.floor_epsilon = 0.0;
  EXPECT_THROW(makePathParameterProblem(good, {PathObjective::kTime}, options), InputError);
  EXPECT_THROW(makePathParameterProblem(good, {PathObjective::kTimeEnergy, -1.0}), InputError);  // gamma < 0
}

TEST(PathProblemLayout, DeviceNamesRoundTrip) {
  for (SqrtDevice device : {SqrtDevice::kSpeedVariables, SqrtDevice::kFloor}) {
    EXPECT_EQ(sqrtDeviceFromString(toString(device)), device);
  }
  EXPECT_FALSE(sqrtDeviceFromString("sqrt"));
}

TEST(BoundViolation, IsScaledByTheBoundAndIgnoresAbsentBounds) {
  const double tol = 1e-6;
  EXPECT_FALSE(isFiniteBound(kInfinity));
  EXPECT_FALSE(isFiniteBound(-2e19));
  EXPECT_TRUE(isFiniteBound(1e18));
  EXPECT_DOUBLE_EQ(rowTolerance(tol, 0.5), tol);          // absolute near zero
  EXPECT_DOUBLE_EQ(rowTolerance(tol, -400.0), 400 * tol);  // relative for large bounds
  EXPECT_DOUBLE_EQ(rowTolerance(tol, kInfinity), tol);

  Eigen::VectorXd x(2), x_lower(2), x_upper(2), g(1), g_lower(1), g_upper(1);
  x << 0.0, 5.0;
  x_lower << -kInfinity, 0.0;
  x_upper << kInfinity, 10.0;
  g << 100.0 + 50 * tol;  // 50 tol above 100 is half its tolerance of 100 tol
  g_lower << -kInfinity;
  g_upper << 100.0;
  EXPECT_NEAR(scaledViolation(x, x_lower, x_upper, g, g_lower, g_upper, tol), 0.5, 1e-6);
  x[1] = -3 * tol;  // 3 tolerances below the lower bound 0
  EXPECT_NEAR(scaledViolation(x, x_lower, x_upper, g, g_lower, g_upper, tol), 3.0, 1e-6);
  x[0] = std::nan("");
  EXPECT_EQ(scaledViolation(x, x_lower, x_upper, g, g_lower, g_upper, tol), std::numeric_limits<double>::infinity());
}

TEST(SolveStatusNames, AreTheResultFilesNamesAndRoundTrip) {
  EXPECT_EQ(toString(SolveStatus::kIterationLimit), "iteration_limit");
  EXPECT_EQ(toString(SolveStatus::kVerificationFailed), "verification_failed");
  for (const auto& entry : enumNames(SolveStatus{})) EXPECT_EQ(parseEnum<SolveStatus>(entry.name), entry.value);
  EXPECT_EQ(enumNames(SolveStatus{}).size(), 7u);
  EXPECT_FALSE(parseEnum<SolveStatus>("success"));
}

}  // namespace
}  // namespace catchopt
