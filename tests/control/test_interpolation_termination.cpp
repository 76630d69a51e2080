// Torque interpolation against the NLP's torque; the termination operation.
#include <gtest/gtest.h>

#include "catchopt/control/termination.hpp"
#include "catchopt/control/torque_interpolation.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/plant/plant.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

CubicPath testPath() {
  return test::sixJointCubic({0.0, 0.0, 0.0, 0.0, 0.5, 0.0}, {0.6, 0.5, -0.2, 0.3, -0.3, 0.7},
                             {0.3, 0.8, -0.4, 0.1, -0.6, 1.0}, {0.9, 0.1, 0.2, 0.4, -1.0, 0.5});
}

TEST(Interpolation, ReproducesTheNlpTorqueAtGridPoints) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  const CubicPath path = testPath();
  PathParameterSettings settings;
  settings.num_points = 12;
  settings.s_begin = 0.2;
  settings.b_init = 1.5;
  settings.b_end = 0.0;
  const PathParameterData problem_data = buildPathParameterData(model, data, path, settings);
  // Any b profile: the NLP's torque at s_k with a_k is m a_k + c b_k + g.
  const int N = problem_data.num_points;
  Eigen::VectorXd b(N), a(N - 1);
  for (int i = 0; i < N; ++i) b[i] = 1.5 + 2.0 * std::sin(0.4 * i) * (N - 1 - i) / (N - 1.0) + 0.01 * i;
  b[N - 1] = 0.0;
  for (int i = 0; i + 1 < N; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * problem_data.ds);
  const PathVerification verification = verifyPathSolution(problem_data, settings.objectiveSpec(), a, b);
  Eigen::VectorXd q(6), dq(6), ddq(6);
  InterpolatedCommand out;
  // The data carry the URDF's viscous friction (the default): so does the interpolation.
  ASSERT_TRUE(problem_data.hasViscousFriction());
  InterpolationOptions options;
  options.viscous_friction = true;
  for (int k = 0; k + 1 < N; ++k) {
    const double s = problem_data.gridPoint(k);
    path.evaluate(s, q, dq, ddq);
    const Eigen::VectorXd qd = dq * std::sqrt(b[k]);  // the state on the path at s_k
    const SolutionInterval interval{s, problem_data.gridPoint(k + 1), a[k], b[k], b[k + 1]};
    interpolateTorque(model, data, path, interval, s, q, qd, 4e-3, out, options);
    EXPECT_LT((out.tau - verification.tau_grid.col(k)).norm(), 1e-8 * (1.0 + out.tau.norm())) << "k " << k;
    EXPECT_NEAR(out.b_inter, b[k], 1e-12);
  }
}

TEST(Interpolation, ReferenceAdvancesByTheConstantAccelerationStep) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  const CubicPath path = testPath();
  const double ts = 4e-3, b0 = 2.0, a = 1.5;
  const SolutionInterval interval{0.3, 0.4, a, b0, b0 + 2.0 * a * 0.1};
  Eigen::VectorXd q(6), dq(6), ddq(6);
  path.evaluate(0.3, q, dq, ddq);
  InterpolatedCommand out;
  interpolateTorque(model, data, path, interval, 0.3, q, dq * std::sqrt(b0), ts, out);
  // s(Ts) = s0 + sqrt(b0) Ts + a Ts^2 / 2 at constant s'' = a.
  EXPECT_NEAR(out.s_ref, 0.3 + std::sqrt(b0) * ts + 0.5 * a * ts * ts, 1e-14);
  Eigen::VectorXd q_expected(6);
  path.evaluate(out.s_ref, q_expected, dq, ddq);
  EXPECT_LT((out.q_ref - q_expected).norm(), 1e-14);
  EXPECT_LT((out.qd_ref - dq * std::sqrt(b0 + 2.0 * a * (out.s_ref - 0.3))).norm(), 1e-12);
  EXPECT_THROW(interpolateTorque(model, data, path, {0.4, 0.4, 0, 0, 0}, 0.4, q, dq, ts, out), InputError);
}

TEST(Termination, AveragesIntervalsPerSampleAndRampsToTheEnd) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  Eigen::MatrixXd tau(6, 5);
  for (int k = 0; k < 5; ++k) tau.col(k).setConstant(k + 1.0);
  Eigen::VectorXd dt(5);
  dt << 1e-3, 1e-3, 1e-3, 1e-3, 3e-3;  // 4 ms in the first sample, 3 ms in the second
  Eigen::VectorXd q_now = Eigen::VectorXd::Zero(6), qd_now = Eigen::VectorXd::Constant(6, 0.2);
  Eigen::VectorXd q_end = Eigen::VectorXd::Constant(6, 0.1);
  const auto steps = planTermination(model, data, tau, dt, 4e-3, q_now, qd_now, q_end);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].num_intervals, 4);
  EXPECT_TRUE(steps[0].tau.isApprox(Eigen::VectorXd::Constant(6, 2.5)));  // (1+2+3+4)/4
  EXPECT_TRUE(steps[1].tau.isApprox(Eigen::VectorXd::Constant(6, 5.0)));
  EXPECT_TRUE(steps[0].q_ref.isApprox(Eigen::VectorXd::Constant(6, 0.05)));
  EXPECT_TRUE(steps[0].qd_ref.isApprox(Eigen::VectorXd::Constant(6, 0.1)));
  EXPECT_TRUE(steps[1].q_ref.isApprox(q_end));
  EXPECT_LT(steps[1].qd_ref.norm(), 1e-15);
  computeGravity(model, data, q_end);
  EXPECT_TRUE(steps[2].tau.isApprox(data.g));
  const auto by_duration =
      planTermination(model, data, tau, dt, 4e-3, q_now, qd_now, q_end, TerminationAveraging::kDuration);
  EXPECT_TRUE(by_duration[0].tau.isApprox(Eigen::VectorXd::Constant(6, 2.5)));
  EXPECT_THROW(planTermination(model, data, tau, Eigen::VectorXd::Zero(5), 4e-3, q_now, qd_now, q_end), InputError);
}

TEST(Termination, BringsTheArmToRestAtTheEnd) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  PlantSimulator plant(model, PlantOptions{});
  Eigen::VectorXd q_end(6), q_now(6), qd_now(6);
  q_end << 0.3, 0.4, -0.1, 0.2, 0.6, 0.1;
  q_now = q_end - Eigen::VectorXd::Constant(6, 0.01);
  qd_now = Eigen::VectorXd::Constant(6, 0.3);
  plant.reset(q_now, qd_now);
  // The last solution's torques: gravity at the end (a slow final approach).
  computeGravity(model, data, q_end);
  Eigen::MatrixXd tau = data.g.replicate(1, 6);
  const Eigen::VectorXd dt = Eigen::VectorXd::Constant(6, 1.5e-3);
  const auto steps = planTermination(model, data, tau, dt, 4e-3, q_now, qd_now, q_end);
  for (const auto& step : steps) plant.advance({step.tau, step.q_ref, step.qd_ref}, 4e-3);
  for (int k = 0; k < 100; ++k) plant.advance({steps.back().tau, steps.back().q_ref, steps.back().qd_ref}, 4e-3);
  // At rest within the stiction band of the PD loop, |q - q_end| ~ Fs / Kp
  // (0.075 tau_max / (10 tau_max / rad) = 7.5 mrad per joint, up to 1.5x
  // through the coupling of the joints).
  EXPECT_LT((plant.q() - q_end).cwiseAbs().maxCoeff(), 1.15e-2);
  EXPECT_LT(plant.qd().cwiseAbs().maxCoeff(), 1e-2);
}

}  // namespace
}  // namespace catchopt
