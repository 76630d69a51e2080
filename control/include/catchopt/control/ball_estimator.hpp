#pragma once
// Ball trajectory estimation from the camera observations received so far.
//
// Without drag the flight p(t) = p_ref + v_ref tau + 1/2 g tau^2 (tau = t -
// t_ref, g known) is linear in the six unknowns (p_ref, v_ref), and the three
// axes share one design matrix A = [1, tau_k] (K x 2). The least-squares
// solution is found from a QR factorisation of A, the covariance of the
// estimate is sigma^2 (A^T A)^-1 per axis (the axes are independent, so the
// 6 x 6 covariance is block-structured), and sigma is either the given noise
// level or the residual estimate sigma^2 = SSR / (3K - 6).
//
// BallTrajectoryEstimator keeps the 2 x 2 triangular factor R of A (and Q^T b)
// and updates it with two Givens rotations per observation (Golub & Van Loan,
// "Matrix Computations", 4th ed., sec. 6.5.1, QR updating), so an update and
// an estimate cost O(1) regardless of the number of observations; the batch
// fit fitBallTrajectory() uses Eigen's Householder QR on the whole A, and the
// tests check that the two agree.
//
// With drag the model is nonlinear in (p_ref, v_ref): the estimate is a Ceres
// least-squares fit through the RK4-integrated flight, started from the
// drag-free solution, and its covariance is sigma^2 (J^T J)^-1 at the optimum
// (the usual Gauss-Newton linearisation).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "catchopt/core/ball/ball_flight.hpp"
#include "catchopt/core/ball/ball_observations.hpp"

namespace catchopt {

struct BallEstimatorOptions {
  /// The ball model assumed by the fit (gravity, drag on/off, parameters).
  BallParameters ball;
  /// Known observation noise per axis [m]. > 0: sigma = noise_std in the
  /// covariance. 0: sigma is estimated from the residuals (needs >= 3
  /// observations for a non-degenerate estimate).
  double noise_std = 0.0;
  /// Gauss-Newton/LM iterations of the drag fit (Ceres).
  int max_iterations = 50;

  bool IsValid(std::string* error) const;
};

/// An estimated flight and its uncertainty.
struct BallEstimate {
  /// False until enough observations (2 with known noise, 3 otherwise).
  bool valid = false;
  std::string message;  ///< why not valid, or "" when valid
  /// The estimated flight; its reference time is the first observation's.
  BallTrajectory trajectory;
  /// Covariance of (p_ref, v_ref) (6 x 6, position first).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double sigma = 0.0;                 ///< the noise level used in covariance [m]
  bool sigma_from_residuals = false;  ///< true: sigma^2 = SSR / (3K - 6)
  double residual_sum_of_squares = 0.0;
  int num_observations = 0;

  /// Covariance of the predicted position at time t (3 x 3), by the linear
  /// map d p(t) / d (p_ref, v_ref): exact without drag ([I, tau I]); with
  /// drag the map is taken by central finite differences of the flight.
  Eigen::Matrix3d positionCovariance(double t) const;
};

/// Batch fit over all observations (Eigen Householder QR without drag, Ceres
/// with drag). Throws InputError on invalid options or a non-finite observation.
BallEstimate fitBallTrajectory(const std::vector<BallObservation>& observations, const BallEstimatorOptions& options);

/// Online estimator: add observations as they arrive, ask for the estimate
/// at any time.
class BallTrajectoryEstimator {
 public:
  /// Throws InputError on invalid options.
  explicit BallTrajectoryEstimator(const BallEstimatorOptions& options = {});

  /// O(1) without drag (two Givens rotations). Throws InputError on a
  /// non-finite observation.
  void addObservation(const BallObservation& observation);
  void reset();
  int numObservations() const { return static_cast<int>(observations_.size()); }
  const std::vector<BallObservation>& observations() const { return observations_; }

  /// Without drag: O(1) from the updated factor. With drag: a Ceres fit over
  /// every observation so far, warm-started from the drag-free estimate.
  BallEstimate estimate() const;

 private:
  BallEstimatorOptions options_;
  std::vector<BallObservation> observations_;
  double t_ref_ = 0.0;
  // [R | Q^T b] of the drag-free problem: 2 x (2 + 3), R upper triangular.
  Eigen::Matrix<double, 2, 5> factor_ = Eigen::Matrix<double, 2, 5>::Zero();
  Eigen::Vector3d residual_squares_ = Eigen::Vector3d::Zero();  // SSR per axis
};

}  // namespace catchopt
