// sampleTrajectory and PathTimeLaw (problems/time_trajectory.hpp) on the IRB
// 120 reference path with hand-made profiles b: the samples follow the
// problem's own interpolation (b linear in s, the problem's dt_i), q(t) is
// the path at s(t), and the velocities, accelerations and torques are the
// time derivatives and the inverse dynamics of that motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/problems/time_trajectory.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace catchopt {
namespace {

struct Case {
  double b_init;
  double s_begin;
  double curvature;
};

// b(x) = b_init (1 - x) + 12 x (1 - x) on x = (s - s_begin) / (1 - s_begin):
// from b_init to rest at s = 1, positive inside.
Eigen::VectorXd handProfile(const PathParameterData& data, double b_init) {
  Eigen::VectorXd b(data.num_points);
  for (int i = 0; i < data.num_points; ++i) {
    const double x = static_cast<double>(i) / (data.num_points - 1);
    b[i] = b_init * (1.0 - x) + 12.0 * x * (1.0 - x);
  }
  return b;
}

class TimeTrajectoryTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    path_ = std::make_unique<CubicPath>(reference_.path(GetParam().curvature));
    data_ = reference_.build(21, GetParam().b_init, GetParam().s_begin, GetParam().curvature);
    b_ = handProfile(data_, GetParam().b_init);
    options_.sample_rate = 2000.0;
    trajectory_ = sampleTrajectory(reference_.model, *path_, data_, b_, options_);
  }
  testing::Irb120Reference reference_;
  std::unique_ptr<CubicPath> path_;
  PathParameterData data_;
  Eigen::VectorXd b_;
  TrajectorySamplingOptions options_;
  TimeTrajectory trajectory_;
};

TEST_P(TimeTrajectoryTest, SamplesAreUniformInTimeAndEndAtTExactlyAtThePathsEnd) {
  const TimeTrajectory& tr = trajectory_;
  const int K = tr.numSamples();
  // T from the problem's dt_i, summed here, and from the verifier.
  double T = 0.0;
  for (int i = 0; i + 1 < data_.num_points; ++i) T += 2.0 * data_.ds / (std::sqrt(b_[i]) + std::sqrt(b_[i + 1]));
  const Eigen::VectorXd a = (b_.tail(data_.num_points - 1) - b_.head(data_.num_points - 1)) / (2.0 * data_.ds);
  const PathVerification verification = verifyPathSolution(data_, {PathObjective::kTime, 1.0}, a, b_);
  EXPECT_NEAR(tr.duration(), T, 1e-12 * T);
  EXPECT_NEAR(tr.duration(), verification.duration, 1e-12 * T);
  ASSERT_EQ(K, static_cast<int>(std::ceil(T * options_.sample_rate)) + 1);
  for (int k = 0; k + 1 < K; ++k) EXPECT_DOUBLE_EQ(tr.t[k], k / options_.sample_rate);
  EXPECT_EQ(tr.t[K - 1], T);
  EXPECT_GT(tr.t[K - 1] - tr.t[K - 2], 0.0);
  EXPECT_LE(tr.t[K - 1] - tr.t[K - 2], 1.0 / options_.sample_rate);
  EXPECT_EQ(tr.s[0], data_.s_begin);
  EXPECT_EQ(tr.s[K - 1], 1.0);
  EXPECT_NEAR(tr.sdot[0], std::sqrt(GetParam().b_init), 1e-12);
  EXPECT_NEAR(tr.sdot[K - 1], 0.0, 1e-7);
  Eigen::VectorXd q_end(6), dq(6), ddq(6);
  path_->evaluate(1.0, q_end, dq, ddq);
  EXPECT_EQ(tr.q.col(K - 1), q_end);
  EXPECT_LT(tr.qd.col(K - 1).norm(), 1e-7);
  for (int k = 0; k + 1 < K; ++k) EXPECT_LE(tr.s[k], tr.s[k + 1]) << "k = " << k;
}

TEST_P(TimeTrajectoryTest, FollowsTheProblemsInterpolationOfB) {
  // b = s'^2 linear in s on each interval, and t(s) from the problem's own
  // interval time 2 (s - s_i) / (sqrt(b_i) + sqrt(b(s))).
  const TimeTrajectory& tr = trajectory_;
  const PathTimeLaw law(data_, b_);
  for (int k = 0; k < tr.numSamples(); ++k) {
    const int i = std::min(static_cast<int>((tr.s[k] - data_.s_begin) / data_.ds), data_.num_points - 2);
    const double x = (tr.s[k] - data_.gridPoint(i)) / data_.ds;
    const double b_linear = (1.0 - x) * b_[i] + x * b_[i + 1];
    EXPECT_NEAR(tr.sdot[k] * tr.sdot[k], b_linear, 1e-9 * std::max(1.0, b_linear)) << "k = " << k;
    const double speeds = std::sqrt(b_[i]) + std::sqrt(std::max(b_linear, 0.0));
    const double t_of_s = law.gridTimes()[i] + (speeds > 0.0 ? 2.0 * (tr.s[k] - data_.gridPoint(i)) / speeds : 0.0);
    // Where s' -> 0 (b = 0 at the end) t(s) is a square root of s: a rounding
    // of s by 1e-16 moves it by sqrt(2e-16 / |a|).
    const double conditioning = std::sqrt(1e-15 / std::max(std::abs(law.accelerations()[i]), 1e-3));
    EXPECT_NEAR(tr.t[k], t_of_s, 1e-10 + conditioning) << "k = " << k;
  }
}

TEST_P(TimeTrajectoryTest, PositionsAreThePathAtSOfT) {
  const TimeTrajectory& tr = trajectory_;
  Eigen::VectorXd q(6), dq(6), ddq(6);
  const PathTimeLaw law(data_, b_);
  for (int k = 0; k < tr.numSamples(); ++k) {
    double s = 0.0, sdot = 0.0, sddot = 0.0;
    law.evaluate(tr.t[k], s, sdot, sddot);
    EXPECT_NEAR(s, tr.s[k], 1e-14) << "k = " << k;
    path_->evaluate(tr.s[k], q, dq, ddq);
    EXPECT_LT((tr.q.col(k) - q).cwiseAbs().maxCoeff(), 1e-15) << "k = " << k;
  }
}

// Central differences of the uniform samples: for f with |f'| <= L the error
// of (f(t + h) - f(t - h)) / 2h against f'(t) is at most h L / 2, kinks
// included (qd is continuous, qdd jumps where s'' does).
TEST_P(TimeTrajectoryTest, FiniteDifferenceVelocityMatchesQd) {
  const TimeTrajectory& tr = trajectory_;
  const double h = 1.0 / options_.sample_rate;
  const double qdd_max = tr.qdd.cwiseAbs().maxCoeff();
  for (int k = 1; k + 2 < tr.numSamples(); ++k) {
    const Eigen::VectorXd fd = (tr.q.col(k + 1) - tr.q.col(k - 1)) / (2.0 * h);
    EXPECT_LE((fd - tr.qd.col(k)).cwiseAbs().maxCoeff(), 0.5 * h * qdd_max + 1e-9) << "k = " << k;
    EXPECT_LE(std::abs((tr.s[k + 1] - tr.s[k - 1]) / (2.0 * h) - tr.sdot[k]),
              0.5 * h * tr.sddot.cwiseAbs().maxCoeff() + 1e-9);
  }
}

TEST_P(TimeTrajectoryTest, FiniteDifferenceAccelerationMatchesQddInsideIntervals) {
  // qdd is smooth inside an interval; there the same bound holds with the
  // jerk, estimated from the samples' own qdd differences (twice, for safety).
  const TimeTrajectory& tr = trajectory_;
  const PathTimeLaw law(data_, b_);
  const double h = 1.0 / options_.sample_rate;
  auto sameInterval = [&](int k0, int k1) { return law.intervalAt(tr.t[k0]) == law.intervalAt(tr.t[k1]); };
  double jerk_max = 0.0;
  for (int k = 0; k + 2 < tr.numSamples(); ++k) {
    if (sameInterval(k, k + 1)) jerk_max = std::max(jerk_max, (tr.qdd.col(k + 1) - tr.qdd.col(k)).cwiseAbs().maxCoeff() / h);
  }
  int checked = 0;
  for (int k = 1; k + 2 < tr.numSamples(); ++k) {
    if (!sameInterval(k - 1, k + 1)) continue;
    const Eigen::VectorXd fd = (tr.qd.col(k + 1) - tr.qd.col(k - 1)) / (2.0 * h);
    EXPECT_LE((fd - tr.qdd.col(k)).cwiseAbs().maxCoeff(), h * jerk_max + 1e-9) << "k = " << k;
    ++checked;
  }
  EXPECT_GT(checked, tr.numSamples() / 2);
}

TEST_P(TimeTrajectoryTest, TorqueIsThePathDynamicsAtEverySample) {
  // tau = m(s) s'' + c(s) s'^2 + g(s), the coefficients of the problem
  // (three RNEA passes each) against one RNEA on (q, qd, qdd).
  const TimeTrajectory& tr = trajectory_;
  PathDynamicsCoefficients coefficients;
  computePathDynamics(reference_.model, reference_.data, *path_, tr.s, coefficients);
  for (int k = 0; k < tr.numSamples(); ++k) {
    const Eigen::VectorXd expected = coefficients.m.col(k) * tr.sddot[k] +
                                     coefficients.c.col(k) * tr.sdot[k] * tr.sdot[k] + coefficients.g.col(k);
    EXPECT_LT((tr.tau.col(k) - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()))
        << "k = " << k;
  }
  // At a grid time the sample takes the acceleration of the interval that
  // starts there: tau = m_grid a_i + c_grid b_i + g_grid, as the verifier has it.
  const PathTimeLaw law(data_, b_);
  for (int i = 0; i + 1 < data_.num_points; ++i) {
    EXPECT_EQ(law.intervalAt(law.gridTimes()[i]), i);
    double s = 0.0, sdot = 0.0, sddot = 0.0;
    law.evaluate(law.gridTimes()[i], s, sdot, sddot);
    EXPECT_NEAR(s, data_.gridPoint(i), 1e-12);
    EXPECT_NEAR(sdot * sdot, b_[i], 1e-9);
    EXPECT_DOUBLE_EQ(sddot, law.accelerations()[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Profiles, TimeTrajectoryTest,
                         ::testing::Values(Case{0.0, 0.0, 0.0},   // rest to rest: b = 0 at both ends
                                           Case{2.5, 0.0, 0.5},   // moving start, curved path
                                           Case{1.0, 0.3, 0.5}),  // shrinking horizon: s_begin > 0
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.index == 0 ? "RestToRest" : info.index == 1 ? "MovingStart" : "SBeginAbove0");
                         });

TEST(TimeTrajectory, SampleCountIsEveryKOverRateBelowTPlusT) {
  EXPECT_EQ(trajectorySampleCount(0.5, 1000.0), 501);    // k = 0..499, then T
  EXPECT_EQ(trajectorySampleCount(0.5005, 1000.0), 502); // k = 0..500, then T
  EXPECT_EQ(trajectorySampleCount(0.3, 10.0), 4);         // 0, 0.1, 0.2, then T (3 / 10 is not < 0.3)
  EXPECT_EQ(trajectorySampleCount(1e-4, 1000.0), 2);      // t = 0 and T
}

TEST(TimeTrajectory, RefusesBadOptionsAndProfiles) {
  testing::Irb120Reference reference;
  const CubicPath path = reference.path();
  const PathParameterData data = reference.build(11);
  const Eigen::VectorXd b = handProfile(data, 0.0);
  for (const double rate : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TrajectorySamplingOptions options;
    options.sample_rate = rate;
    EXPECT_FALSE(options.IsValid(nullptr));
    EXPECT_THROW(sampleTrajectory(reference.model, path, data, b, options), InputError) << rate;
  }
  TrajectorySamplingOptions huge;
  huge.sample_rate = 1e12;
  EXPECT_THROW(sampleTrajectory(reference.model, path, data, b, huge), InputError);
  huge.sample_rate = 1e5;
  huge.max_samples = 1000;  // T is about 0.5 s: 5e4 samples
  EXPECT_THROW(sampleTrajectory(reference.model, path, data, b, huge), InputError);
  Eigen::VectorXd stalled = b;
  stalled[1] = 0.0;  // b_0 = b_1 = 0: interval 0 never ends
  EXPECT_THROW(sampleTrajectory(reference.model, path, data, stalled), InputError);
  Eigen::VectorXd negative = b;
  negative[3] = -0.1;
  EXPECT_THROW(sampleTrajectory(reference.model, path, data, negative), InputError);
  EXPECT_THROW(sampleTrajectory(reference.model, path, data, b.head(5)), InputError);
  Eigen::VectorXd tiny_negative = b;
  tiny_negative[10] = -1e-12;  // an interior-point solver's b_end = 0
  EXPECT_NO_THROW(sampleTrajectory(reference.model, path, data, tiny_negative));
}

}  // namespace
}  // namespace catchopt
