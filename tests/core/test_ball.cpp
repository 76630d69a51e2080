// Ball flight, observations and the trajectory estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Cholesky>
#include <limits>

#include "catchopt/control/ball_estimator.hpp"
#include "catchopt/core/ball/ball_flight.hpp"
#include "catchopt/core/ball/ball_observations.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt {
namespace {

BallTrajectory reportThrow(bool drag = false) {
  BallState start;
  start.t = 0.0;
  start.position = Eigen::Vector3d(2.0, 0.0, 0.0);
  start.velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);
  BallParameters parameters;
  parameters.drag_enabled = drag;
  return BallTrajectory(start, parameters);
}

TEST(BallFlight, ParabolaMatchesClosedForm) {
  const BallTrajectory flight = reportThrow();
  const double t = 0.4;
  const Eigen::Vector3d expected(2.0 - 3.15 * t, 0.0, 2.86 * t - 0.5 * 9.81 * t * t);
  EXPECT_LT((flight.position(t) - expected).norm(), 1e-14);
  EXPECT_LT((flight.velocity(t) - Eigen::Vector3d(-3.15, 0.0, 2.86 - 9.81 * t)).norm(), 1e-14);
}

TEST(BallFlight, DragDissipatesEnergyAndConvergesWithStep) {
  const BallTrajectory flight = reportThrow(true);
  const BallParameters& p = flight.parameters();
  auto energy = [&](const BallState& x) { return 0.5 * x.velocity.squaredNorm() - p.gravity.dot(x.position); };
  double previous = energy(flight.stateAt(0.0));
  for (double t = 0.05; t <= 0.6; t += 0.05) {
    const double current = energy(flight.stateAt(t));
    EXPECT_LT(current, previous);  // drag only removes mechanical energy
    previous = current;
  }
  // RK4 is fourth order: halving a coarse step changes the result by ~1/16.
  BallParameters coarse = p;
  coarse.integration_step = 0.02;
  BallParameters fine = p;
  fine.integration_step = 0.01;
  const BallTrajectory a(flight.reference(), coarse), b(flight.reference(), fine);
  const double error_coarse = (a.position(0.6) - flight.position(0.6)).norm();
  const double error_fine = (b.position(0.6) - flight.position(0.6)).norm();
  EXPECT_GT(error_coarse / error_fine, 10.0);
  EXPECT_LT(error_coarse / error_fine, 22.0);
  // Drag shortens the flight compared with the parabola.
  EXPECT_GT(flight.position(0.5).x(), reportThrow().position(0.5).x());
}

TEST(BallObservations, ReproducibleBySeed) {
  BallObservationOptions options;
  options.seed = 42;
  BallObservationGenerator a(reportThrow(), options), b(reportThrow(), options);
  options.seed = 43;
  BallObservationGenerator c(reportThrow(), options);
  const auto first = a.until(0.2), second = b.until(0.2), third = c.until(0.2);
  ASSERT_EQ(first.size(), 21u);
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].position, second[k].position);
    EXPECT_DOUBLE_EQ(first[k].t, 0.01 * static_cast<double>(k));
  }
  EXPECT_NE(first[5].position, third[5].position);
}

TEST(BallEstimator, NoiselessObservationsRecoverTheThrowExactly) {
  BallObservationOptions options;
  options.noise_std = 0.0;
  options.start_time = 0.03;
  BallObservationGenerator camera(reportThrow(), options);
  BallTrajectoryEstimator estimator;
  for (const auto& observation : camera.until(0.25)) estimator.addObservation(observation);
  const BallEstimate estimate = estimator.estimate();
  ASSERT_TRUE(estimate.valid) << estimate.message;
  for (double t : {0.0, 0.3, 0.6}) {
    EXPECT_LT((estimate.trajectory.position(t) - reportThrow().position(t)).norm(), 1e-12);
    EXPECT_LT((estimate.trajectory.velocity(t) - reportThrow().velocity(t)).norm(), 1e-11);
  }
  EXPECT_TRUE(estimate.sigma_from_residuals);
  EXPECT_LT(estimate.sigma, 1e-12);
}

TEST(BallEstimator, IncrementalEqualsBatchQr) {
  BallObservationOptions options;
  options.seed = 5;
  BallObservationGenerator camera(reportThrow(), options);
  const auto observations = camera.until(0.3);
  BallTrajectoryEstimator estimator;
  for (const auto& observation : observations) estimator.addObservation(observation);
  const BallEstimate online = estimator.estimate();
  const BallEstimate batch = fitBallTrajectory(observations, {});
  ASSERT_TRUE(online.valid && batch.valid);
  EXPECT_LT((online.trajectory.position(0.5) - batch.trajectory.position(0.5)).norm(), 1e-12);
  EXPECT_LT((online.covariance - batch.covariance).norm(), 1e-12 * batch.covariance.norm());
  EXPECT_NEAR(online.residual_sum_of_squares, batch.residual_sum_of_squares, 1e-12);
}

// Normalised estimation error squared of (p_ref, v_ref) over many seeds: with
// the true noise level in the covariance, NEES ~ chi^2(6), so its mean over
// M trials lies within 6 +- 3 sqrt(12 / M) with probability > 99.7 %.
TEST(BallEstimator, NoisyEstimatesAreConsistentWithTheirCovariance) {
  constexpr int kTrials = 300;
  constexpr double kNoise = 0.005;
  double nees_sum = 0.0;
  double sigma_ratio_sum = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    BallObservationOptions options;
    options.noise_std = kNoise;
    options.seed = 1000 + static_cast<std::uint64_t>(trial);
    BallObservationGenerator camera(reportThrow(), options);
    BallEstimatorOptions known;
    known.noise_std = kNoise;
    BallTrajectoryEstimator estimator(known);
    for (const auto& observation : camera.until(0.2)) estimator.addObservation(observation);
    const BallEstimate estimate = estimator.estimate();
    ASSERT_TRUE(estimate.valid);
    const BallState truth = reportThrow().stateAt(estimate.trajectory.reference().t);
    Eigen::Matrix<double, 6, 1> error;
    error << estimate.trajectory.reference().position - truth.position,
        estimate.trajectory.reference().velocity - truth.velocity;
    nees_sum += error.dot(estimate.covariance.ldlt().solve(error));
    sigma_ratio_sum += fitBallTrajectory(estimator.observations(), {}).sigma / kNoise;
  }
  const double mean_nees = nees_sum / kTrials;
  EXPECT_GT(mean_nees, 6.0 - 3.0 * std::sqrt(12.0 / kTrials));
  EXPECT_LT(mean_nees, 6.0 + 3.0 * std::sqrt(12.0 / kTrials));
  // The residual-based sigma estimates the true noise level.
  EXPECT_NEAR(sigma_ratio_sum / kTrials, 1.0, 0.03);
}

TEST(BallEstimator, PredictionImprovesAsObservationsArrive) {
  BallObservationOptions options;
  options.seed = 9;
  BallObservationGenerator camera(reportThrow(), options);
  BallEstimatorOptions known;
  known.noise_std = options.noise_std;
  BallTrajectoryEstimator estimator(known);
  double previous_trace = std::numeric_limits<double>::infinity();
  for (double t_end : {0.05, 0.1, 0.2, 0.3}) {
    for (const auto& observation : camera.until(t_end)) estimator.addObservation(observation);
    const double trace = estimator.estimate().positionCovariance(0.45).trace();
    EXPECT_LT(trace, previous_trace);
    previous_trace = trace;
  }
}

TEST(BallEstimator, DragFitRecoversADragThrow) {
  BallObservationOptions options;
  options.noise_std = 0.0;
  BallObservationGenerator camera(reportThrow(true), options);
  BallEstimatorOptions fit;
  fit.ball.drag_enabled = true;
  const BallEstimate estimate = fitBallTrajectory(camera.until(0.3), fit);
  ASSERT_TRUE(estimate.valid) << estimate.message;
  EXPECT_LT((estimate.trajectory.position(0.5) - reportThrow(true).position(0.5)).norm(), 1e-8);
  // The drag-free fit of the same data is measurably worse at t = 0.5 s.
  const BallEstimate parabola = fitBallTrajectory(BallObservationGenerator(reportThrow(true), options).until(0.3), {});
  EXPECT_GT((parabola.trajectory.position(0.5) - reportThrow(true).position(0.5)).norm(), 1e-3);
}

TEST(BallEstimator, BadInput) {
  BallTrajectoryEstimator estimator;
  BallObservation bad;
  bad.position.x() = std::nan("");
  EXPECT_THROW(estimator.addObservation(bad), InputError);
  BallEstimatorOptions options;
  options.noise_std = -1.0;
  EXPECT_THROW(BallTrajectoryEstimator{options}, InputError);
  BallObservation one;
  estimator.addObservation(one);
  estimator.addObservation(one);
  EXPECT_FALSE(estimator.estimate().valid);  // 2 observations, unknown noise
  estimator.addObservation(one);
  EXPECT_FALSE(estimator.estimate().valid);  // one time stamp: no velocity
  BallState state;
  state.velocity.y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BallTrajectory(state, BallParameters{}), InputError);
}

}  // namespace
}  // namespace catchopt
