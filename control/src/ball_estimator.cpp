#include "catchopt/control/ball_estimator.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "ball_drag_fit.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt {

bool BallEstimatorOptions::IsValid(std::string* error) const {
  if (!ball.IsValid(error)) return false;
  if (!(std::isfinite(noise_std) && noise_std >= 0.0)) {
    if (error != nullptr) *error = "estimator noise_std must be finite and >= 0";
    return false;
  }
  if (max_iterations < 1) {
    if (error != nullptr) *error = "estimator max_iterations must be >= 1";
    return false;
  }
  return true;
}

namespace {
void checkOptions(const BallEstimatorOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("ball estimator: " + error);
}

void checkObservation(const BallObservation& observation) {
  if (!std::isfinite(observation.t) || !observation.position.allFinite()) {
    throw InputError("ball estimator: observation time and position must be finite");
  }
}

int minimumObservations(const BallEstimatorOptions& options) { return options.noise_std > 0.0 ? 2 : 3; }

// Fills sigma and the 6 x 6 covariance from the per-axis 2 x 2 matrix
// (A^T A)^-1 (the same for the three axes) and the residual sum of squares.
void fillCovariance(const Eigen::Matrix2d& inverse_normal, double ssr, int count, const BallEstimatorOptions& options,
                    BallEstimate& estimate) {
  estimate.residual_sum_of_squares = ssr;
  estimate.num_observations = count;
  if (options.noise_std > 0.0) {
    estimate.sigma = options.noise_std;
    estimate.sigma_from_residuals = false;
  } else {
    estimate.sigma = std::sqrt(ssr / static_cast<double>(3 * count - 6));
    estimate.sigma_from_residuals = true;
  }
  const double variance = estimate.sigma * estimate.sigma;
  estimate.covariance.setZero();
  for (int axis = 0; axis < 3; ++axis) {
    estimate.covariance(axis, axis) = variance * inverse_normal(0, 0);
    estimate.covariance(axis, 3 + axis) = variance * inverse_normal(0, 1);
    estimate.covariance(3 + axis, axis) = variance * inverse_normal(1, 0);
    estimate.covariance(3 + axis, 3 + axis) = variance * inverse_normal(1, 1);
  }
}

/// R of the QR factors of the drag-free fit [1, tau]: a vanishing R_11 means
/// every observation has one time stamp.
bool velocityUnobservable(const Eigen::Matrix2d& r) {
  return std::abs(r(1, 1)) <= 1e-12 * std::max(1.0, std::abs(r(0, 0)));
}

BallEstimate unobservable(int count) {
  BallEstimate estimate;
  estimate.num_observations = count;
  estimate.message = "observations share one time stamp: velocity is unobservable";
  return estimate;
}

/// The ball's state at t_ref from the fit's rows (position; velocity).
BallState referenceState(double t_ref, const Eigen::Matrix<double, 2, 3>& solution) {
  BallState reference;
  reference.t = t_ref;
  reference.position = solution.row(0).transpose();
  reference.velocity = solution.row(1).transpose();
  return reference;
}

BallEstimate notEnough(int count, const BallEstimatorOptions& options) {
  BallEstimate estimate;
  estimate.num_observations = count;
  estimate.message = "need at least " + std::to_string(minimumObservations(options)) + " observations, have " +
                     std::to_string(count);
  return estimate;
}

// The drag-free batch fit with Eigen's Householder QR.
BallEstimate fitParabola(const std::vector<BallObservation>& observations, const BallEstimatorOptions& options) {
  const int count = static_cast<int>(observations.size());
  double t_ref = observations.front().t;
  for (const auto& observation : observations) t_ref = std::min(t_ref, observation.t);
  Eigen::MatrixXd design(count, 2);
  Eigen::MatrixXd targets(count, 3);
  for (int k = 0; k < count; ++k) {
    const double tau = observations[k].t - t_ref;
    design(k, 0) = 1.0;
    design(k, 1) = tau;
    targets.row(k) = (observations[k].position - 0.5 * tau * tau * options.ball.gravity).transpose();
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(design);
  const Eigen::Matrix2d r = qr.matrixQR().topLeftCorner<2, 2>().triangularView<Eigen::Upper>();
  if (velocityUnobservable(r)) return unobservable(count);
  const Eigen::Matrix<double, 2, 3> solution = qr.solve(targets);
  const double ssr = (design * solution - targets).squaredNorm();
  const BallState reference = referenceState(t_ref, solution);
  BallEstimate estimate;
  estimate.valid = true;
  estimate.trajectory = BallTrajectory(reference, options.ball);
  const Eigen::Matrix2d r_inverse = r.inverse();
  fillCovariance(r_inverse * r_inverse.transpose(), ssr, count, options, estimate);
  return estimate;
}
}  // namespace

Eigen::Matrix3d BallEstimate::positionCovariance(double t) const {
  Eigen::Matrix<double, 3, 6> map;
  const BallState& reference = trajectory.reference();
  if (!trajectory.parameters().drag_enabled) {
    const double tau = t - reference.t;
    map << Eigen::Matrix3d::Identity(), tau * Eigen::Matrix3d::Identity();
  } else {
    // Central differences of the flight with respect to its reference state;
    // steps of 1e-6 m and 1e-6 m/s keep the truncation error far below sigma.
    constexpr double kStep = 1e-6;
    for (int i = 0; i < 6; ++i) {
      BallState plus = reference;
      BallState minus = reference;
      if (i < 3) {
        plus.position(i) += kStep;
        minus.position(i) -= kStep;
      } else {
        plus.velocity(i - 3) += kStep;
        minus.velocity(i - 3) -= kStep;
      }
      map.col(i) = (trajectory.propagate(plus, t - reference.t).position -
                    trajectory.propagate(minus, t - reference.t).position) /
                   (2.0 * kStep);
    }
  }
  return map * covariance * map.transpose();
}

BallEstimate fitBallTrajectory(const std::vector<BallObservation>& observations, const BallEstimatorOptions& options) {
  checkOptions(options);
  for (const auto& observation : observations) checkObservation(observation);
  const int count = static_cast<int>(observations.size());
  if (count < minimumObservations(options)) return notEnough(count, options);
  BallEstimate estimate = fitParabola(observations, options);
  if (!estimate.valid || !options.ball.drag_enabled) return estimate;
  return detail::fitWithDrag(observations, estimate.trajectory.reference(), options);
}

BallTrajectoryEstimator::BallTrajectoryEstimator(const BallEstimatorOptions& options) : options_(options) {
  checkOptions(options);
}

void BallTrajectoryEstimator::reset() {
  observations_.clear();
  factor_.setZero();
  residual_squares_.setZero();
}

void BallTrajectoryEstimator::addObservation(const BallObservation& observation) {
  checkObservation(observation);
  if (observations_.empty()) t_ref_ = observation.t;
  observations_.push_back(observation);
  const double tau = observation.t - t_ref_;
  Eigen::Matrix<double, 1, 5> row;
  row << 1.0, tau, (observation.position - 0.5 * tau * tau * options_.ball.gravity).transpose();
  // Two Givens rotations fold the new row into [R | Q^T b] (Golub & Van Loan
  // sec. 6.5.1). Written out because Eigen's QR classes factor a whole matrix
  // and offer no row update; what is left of the row's right-hand side after
  // the rotations is its contribution to the residual sum of squares.
  for (int i = 0; i < 2; ++i) {
    const double a = factor_(i, i);
    const double b = row(i);
    const double radius = std::hypot(a, b);
    if (radius == 0.0) continue;
    const double c = a / radius;
    const double s = b / radius;
    const Eigen::Matrix<double, 1, 5> top = factor_.row(i);
    factor_.row(i) = c * top + s * row;
    row = -s * top + c * row;
  }
  residual_squares_ += row.tail<3>().transpose().cwiseAbs2();
}

BallEstimate BallTrajectoryEstimator::estimate() const {
  const int count = numObservations();
  if (count < minimumObservations(options_)) return notEnough(count, options_);
  const Eigen::Matrix2d r = factor_.leftCols<2>();
  if (velocityUnobservable(r)) return unobservable(count);
  const auto upper = r.triangularView<Eigen::Upper>();
  const Eigen::Matrix<double, 2, 3> solution = upper.solve(factor_.rightCols<3>());
  const BallState reference = referenceState(t_ref_, solution);
  BallEstimate estimate;
  estimate.valid = true;
  estimate.trajectory = BallTrajectory(reference, options_.ball);
  const Eigen::Matrix2d r_inverse = upper.solve(Eigen::Matrix2d::Identity());
  fillCovariance(r_inverse * r_inverse.transpose(), residual_squares_.sum(), count, options_, estimate);
  if (!options_.ball.drag_enabled) return estimate;
  return detail::fitWithDrag(observations_, reference, options_);
}

}  // namespace catchopt
