// The reachability analysis on hand-made data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "reachability_test_data.hpp"

namespace catchopt {
namespace {

using testing::doubleIntegrator;
using testing::emptyData;
using testing::greedyIsNotOptimalData;

// Closed-form discrete optimum of the double integrator with |s''| <= A and
// b_0 = b_{N-1} = 0: the greatest feasible profile is
// b_i = 2 A ds min(i, N-1-i), and T telescopes (sqrt(i+1) - sqrt(i)).
double discreteDoubleIntegratorTime(int num_points, double accel) {
  const int intervals = num_points - 1;
  const double ds = 1.0 / intervals;
  const int half = intervals / 2;
  const double ramp = std::sqrt(2.0 * ds * half / accel);  // time of one ramp of `half` intervals
  if (intervals % 2 == 0) return 2.0 * ramp;
  return 2.0 * ramp + ds / std::sqrt(2.0 * accel * ds * half);  // a middle coasting interval
}

TEST(ReachabilityOptions, DefaultsAreValidAndBadValuesRefused) {
  ReachabilityOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.interval_tolerance = -1.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("interval_tolerance"), std::string::npos);
  options = ReachabilityOptions{};
  options.zero_coefficient_tolerance = std::nan("");
  EXPECT_FALSE(options.IsValid(&error));
}

TEST(DoubleIntegrator, GreedyProfileIsTheBangBangProfile) {
  const double length = 0.8, a_max = 5.0, accel = a_max / length;
  for (const int n : {2, 3, 4, 11, 50, 51}) {
    const PathParameterData data = doubleIntegrator(n, length, a_max);
    const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
    ASSERT_TRUE(profile.report.feasible) << profile.message;
    if (n == 2) {
      // b_0 = b_1 = 0: the only feasible profile takes infinite time.
      EXPECT_FALSE(profile.feasible);
      EXPECT_TRUE(std::isinf(profile.duration));
      continue;
    }
    ASSERT_TRUE(profile.feasible) << profile.message;
    EXPECT_TRUE(profile.optimality_certified);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(profile.b[i], 2.0 * accel * data.ds * std::min(i, n - 1 - i), 1e-12) << "N " << n << " i " << i;
    }
    EXPECT_NEAR(profile.duration, discreteDoubleIntegratorTime(n, accel), 1e-12) << "N " << n;
    EXPECT_LE(profile.a.cwiseAbs().maxCoeff(), accel * (1.0 + 1e-12));
  }
}

TEST(DoubleIntegrator, EvenIntervalCountsGiveTheContinuousOptimum) {
  // With an even number of intervals the discrete profile is exactly the
  // sampled bang-bang one, so T = 2 sqrt(L / a_max) for every such N.
  const double length = 1.3, a_max = 2.0;
  const double continuous = 2.0 * std::sqrt(length / a_max);
  for (const int n : {3, 5, 21, 201}) {
    EXPECT_NEAR(computeTimeOptimalProfile(doubleIntegrator(n, length, a_max)).duration, continuous, 1e-12);
  }
  // Odd interval counts coast over the middle interval: slower, converging.
  const double t10 = computeTimeOptimalProfile(doubleIntegrator(11 + 1, length, a_max)).duration;
  const double t100 = computeTimeOptimalProfile(doubleIntegrator(101 + 1, length, a_max)).duration;
  EXPECT_GT(t10, t100);
  EXPECT_GT(t100, continuous);
  EXPECT_LT(t100 - continuous, 1e-3 * continuous);
}

TEST(DoubleIntegrator, ControllableSetOfBInitIsExact) {
  // From b_0 the arm can stop within the path iff b_0 <= 2 A (1 - s_begin).
  const double length = 0.5, a_max = 3.0, accel = a_max / length;
  const int n = 40;
  PathParameterData data = doubleIntegrator(n, length, a_max);
  const ReachabilityReport report = analyzeReachability(data);
  EXPECT_NEAR(report.b_init_interval.lower, 0.0, 1e-15);
  EXPECT_NEAR(report.b_init_interval.upper, 2.0 * accel, 1e-12);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(report.controllable[static_cast<std::size_t>(i)].upper, 2.0 * accel * data.ds * (n - 1 - i), 1e-11);
  }

  data.b_init = 2.0 * accel * (1.0 - 1e-7);  // just inside
  EXPECT_TRUE(analyzeReachability(data).feasible);
  EXPECT_TRUE(computeTimeOptimalProfile(data).feasible);

  data.b_init = 2.0 * accel * (1.0 + 1e-6);  // just outside
  const ReachabilityReport outside = analyzeReachability(data);
  EXPECT_FALSE(outside.feasible);
  // Braking at the limit all the way still arrives with b > 0: the last
  // interval cannot meet b_end = 0, and joint 1's lower torque limit is why.
  EXPECT_EQ(outside.first_empty_stage, n - 2);
  EXPECT_EQ(outside.limiting_joint, 0);
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  EXPECT_FALSE(profile.feasible);
  EXPECT_EQ(profile.b.size(), 0);
}

TEST(DoubleIntegrator, NonZeroInitialSpeedIsSquaredSpeed) {
  // b_init is s'^2. Starting at s' = 2 (b = 4) with |s''| <= A, the greedy
  // profile is b_i = min(4 + 2 A s_i, 2 A (1 - s_i)) at every grid point.
  const double length = 1.0, a_max = 10.0, accel = a_max / length;
  const int n = 101;
  PathParameterData data = doubleIntegrator(n, length, a_max);
  data.b_init = 4.0;
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  ASSERT_TRUE(profile.feasible) << profile.message;
  for (int i = 0; i < n; ++i) {
    const double s = data.gridPoint(i);
    EXPECT_NEAR(profile.b[i], std::min(4.0 + 2.0 * accel * s, 2.0 * accel * (1.0 - s)), 1e-10) << i;
  }
}

TEST(DoubleIntegrator, TimeConstraintVerdict) {
  const double length = 1.0, a_max = 4.0;
  PathParameterData data = doubleIntegrator(21, length, a_max);
  const double t_min = 2.0 * std::sqrt(length / a_max);
  data.t_catch = t_min * 1.001;
  TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  EXPECT_TRUE(profile.feasible);
  EXPECT_FALSE(profile.exceeds_t_catch);
  data.t_catch = t_min * 0.999;
  profile = computeTimeOptimalProfile(data);
  EXPECT_FALSE(profile.feasible);
  EXPECT_TRUE(profile.exceeds_t_catch);
  EXPECT_TRUE(profile.optimality_certified);
  EXPECT_NE(profile.message.find("T_catch"), std::string::npos);
}

TEST(Diagnostics, LargeBInitEmptiesTheFirstStageAtTheRightJoint) {
  // The report's inequality: joint 2 has m = 0 and c = 1 on interval 0, so
  // tau_2 = (b_0 + b_1) / 2 <= 1 needs b_0 <= 2 - b_1 <= 2 (b_1 >= 0; joint
  // 1 can brake hard enough to reach b_1 = 0 in one interval).
  PathParameterData data = doubleIntegrator(10, 1.0, 1000.0);
  data = [&] {
    PathParameterData two = emptyData(10, 2);
    two.m_mid.row(0) = data.m_mid.row(0);
    two.tau_min[0] = data.tau_min[0];
    two.tau_max[0] = data.tau_max[0];
    two.c_mid(1, 0) = 1.0;
    two.b_end.reset();
    return two;
  }();
  data.b_init = 1.9;
  EXPECT_TRUE(analyzeReachability(data).feasible);
  data.b_init = 2.1;
  const ReachabilityReport report = analyzeReachability(data);
  EXPECT_FALSE(report.feasible);
  EXPECT_EQ(report.first_empty_stage, 0);
  EXPECT_EQ(report.limiting_joint, 1);
  EXPECT_NEAR(report.b_init_interval.upper, 2.0, 1e-12);
  EXPECT_NE(report.message.find("torque_max of joint 2"), std::string::npos) << report.message;
}

TEST(Diagnostics, MinimumSpeedConstraintEmptiesALaterStage) {
  // Joint 2 needs (b_k + b_{k+1}) / 2 >= 3 on interval k only (tau_min = 3
  // with g = 0 there, g = 5 elsewhere); joint 1 limits |s''| so that b can
  // reach at most 2 A s_k < 3 there.
  const int n = 30, k = 12;
  PathParameterData data = emptyData(n, 2);
  data.m_mid.row(0).setConstant(1.0);
  data.tau_min[0] = -1.0;  // |s''| <= 1: b_i <= 2 s_i
  data.tau_max[0] = 1.0;
  data.tau_min[1] = 3.0;
  data.tau_max[1] = 10.0;
  data.g_mid.row(1).setConstant(5.0);
  data.g_mid(1, k) = 0.0;
  data.c_mid(1, k) = 1.0;
  data.b_end.reset();
  const ReachabilityReport report = analyzeReachability(data);
  ASSERT_FALSE(report.feasible);
  EXPECT_EQ(report.first_empty_stage, k);
  EXPECT_EQ(report.limiting_joint, 1);
  bool names_torque_min = false;
  for (const LimitRef& limit : report.limiting_limits) {
    if (limit.kind == LimitKind::kTorqueMin && limit.joint == 1) names_torque_min = true;
  }
  EXPECT_TRUE(names_torque_min) << report.message;
  // Joint 1's acceleration limit caps the speed: it is listed too.
  bool names_joint_one = false;
  for (const LimitRef& limit : report.limiting_limits) names_joint_one |= limit.joint == 0;
  EXPECT_TRUE(names_joint_one) << report.message;
  // Starting fast enough makes it feasible: b_k can then be >= 3.
  data.b_init = 4.0;
  EXPECT_TRUE(analyzeReachability(data).feasible);
}

TEST(Degenerate, ConstantRowsHoldOrEmptyTheirStage) {
  // A joint that does not move (m = c = 0) but must hold g: fine within the
  // limit, infeasible for every b beyond it -- at that stage, that joint.
  PathParameterData data = doubleIntegrator(12, 1.0, 2.0);
  PathParameterData two = emptyData(12, 2);
  two.m_mid.row(0) = data.m_mid.row(0);
  two.tau_min[0] = -2.0;
  two.tau_max[0] = 2.0;
  two.g_mid.row(1).setConstant(0.5);
  EXPECT_TRUE(analyzeReachability(two).feasible);
  two.g_mid(1, 7) = 1.5;  // beyond tau_max = 1
  const ReachabilityReport report = analyzeReachability(two);
  EXPECT_FALSE(report.feasible);
  EXPECT_TRUE(report.b_init_interval.empty());
  EXPECT_EQ(report.first_empty_stage, 7);
  EXPECT_EQ(report.limiting_joint, 1);
}

TEST(Degenerate, NearZeroInertiaCoefficientActsAsZero) {
  PathParameterData data = emptyData(8, 2);
  data.m_mid.row(0).setConstant(1.0);
  data.c_mid.row(1).setConstant(1.0);
  data.b_end.reset();
  const TimeOptimalProfile exact = computeTimeOptimalProfile(data);
  data.m_mid.row(1).setConstant(1e-15);  // round-off residue of a zero
  const TimeOptimalProfile perturbed = computeTimeOptimalProfile(data);
  ASSERT_TRUE(exact.feasible);
  ASSERT_TRUE(perturbed.feasible);
  EXPECT_NEAR(exact.duration, perturbed.duration, 1e-12);
  EXPECT_LT((exact.b - perturbed.b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Certificate, GreedyIsNotOptimalWhenACouplingRowBinds) {
  // A coupling row b_1 + b_2 <= 2 (greedyIsNotOptimalData): greedy takes
  // b_1 = 2, forcing b_2 = 0; b_1 = b_2 = 1 is faster. The certificate must not hold.
  const PathParameterData data = greedyIsNotOptimalData();
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  ASSERT_TRUE(profile.report.feasible);
  EXPECT_FALSE(profile.optimality_certified);
  EXPECT_EQ(profile.uncertified_stage, 1);
  Eigen::VectorXd better(3);
  better << 2.0, 1.0, 1.0;
  EXPECT_LT(profileDuration(data, better), profile.duration);
}

TEST(Certificate, CertifiedGreedyDominatesRandomFeasibleProfiles) {
  // The certified greedy profile is the greatest feasible one: any profile
  // built by random choices inside R intersect K stays below it and is slower.
  PathParameterData data = emptyData(25, 3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int j = 0; j < 3; ++j) {
      data.m_mid(j, i) = 1.0 + 0.5 * unit(random);
      data.c_mid(j, i) = 0.3 * unit(random);
      data.g_mid(j, i) = 0.2 * unit(random);
    }
  }
  data.b_init = 0.5;
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  ASSERT_TRUE(profile.feasible) << profile.message;
  ASSERT_TRUE(profile.optimality_certified);
  for (int trial = 0; trial < 50; ++trial) {
    // Walk forward picking b_{i+1} uniformly in [lo, hi] of K_{i+1}, then
    // keep the walk only if every stage torque holds.
    Eigen::VectorXd b(data.num_points);
    b[0] = data.b_init;
    bool ok = true;
    for (int i = 0; i + 1 < data.num_points && ok; ++i) {
      const BInterval& next = profile.report.controllable[static_cast<std::size_t>(i + 1)];
      b[i + 1] = next.lower + (0.5 + 0.5 * unit(random)) * (next.upper - next.lower);
      for (int j = 0; j < 3; ++j) {
        const double tau = data.m_mid(j, i) * (b[i + 1] - b[i]) / (2.0 * data.ds) +
                           data.c_mid(j, i) * 0.5 * (b[i] + b[i + 1]) + data.g_mid(j, i);
        if (tau < data.tau_min[j] || tau > data.tau_max[j]) ok = false;
      }
    }
    if (!ok) continue;
    EXPECT_TRUE((b.array() <= profile.b.array() + 1e-12).all());
    EXPECT_GE(profileDuration(data, b), profile.duration);
  }
}

TEST(BadInput, MalformedDataIsRefused) {
  PathParameterData data = doubleIntegrator(10, 1.0, 1.0);
  PathParameterData bad = data;
  bad.m_mid.resize(1, 3);
  EXPECT_THROW(analyzeReachability(bad), InputError);
  bad = data;
  bad.c_mid(0, 2) = std::nan("");
  EXPECT_THROW(analyzeReachability(bad), InputError);
  bad = data;
  bad.b_init = -1.0;
  EXPECT_THROW(analyzeReachability(bad), InputError);
  bad = data;
  bad.tau_min[0] = 2.0;
  EXPECT_THROW(analyzeReachability(bad), InputError);
  bad = data;
  bad.num_points = 1;
  EXPECT_THROW(analyzeReachability(bad), InputError);
  bad = data;
  bad.velocity_limit = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_THROW(analyzeReachability(bad), InputError);
  ReachabilityOptions options;
  options.interval_tolerance = 1.0;
  EXPECT_THROW(analyzeReachability(data, options), InputError);
}

TEST(Limits, VelocityAndAccelerationLimitsBoundTheProfile) {
  const int n = 41;
  PathParameterData data = doubleIntegrator(n, 1.0, 100.0);  // torque hardly limits
  testing::setVelocityLimits(data, Eigen::VectorXd::Constant(1, 2.0));  // |q'| s' <= 2: b <= 4
  data.acceleration_limit = Eigen::VectorXd::Constant(1, 10.0);  // |s''| <= 10
  const TimeOptimalProfile profile = computeTimeOptimalProfile(data);
  ASSERT_TRUE(profile.feasible) << profile.message;
  for (int i = 0; i < n; ++i) {
    const double s = data.gridPoint(i);
    EXPECT_NEAR(profile.b[i], std::min({4.0, 20.0 * s, 20.0 * (1.0 - s)}), 1e-10) << i;
  }
  data.b_init = 5.0;  // above the velocity limit at point 0
  const ReachabilityReport report = analyzeReachability(data);
  EXPECT_FALSE(report.feasible);
  EXPECT_EQ(report.first_empty_stage, 0);
  EXPECT_EQ(report.limiting_joint, 0);
}

}  // namespace
}  // namespace catchopt
