#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "ball_drag_fit.hpp"

namespace catchopt::detail {

namespace {
// Residuals of every observation in one functor: the flight is integrated once
// through the sorted time stamps (RK4, steps <= integration_step), so a
// residual evaluation is O(flight time / step), not O(K x that).
struct DragFlightResiduals {
  std::vector<BallObservation> observations;  // sorted by time
  double t_ref = 0.0;
  double drag_per_mass = 0.0;
  Eigen::Vector3d gravity;
  double max_step = 1e-3;

  template <typename T>
  void acceleration(const T* v, T* a) const {
    // sqrt(|v|^2 + tiny) keeps the derivative finite at v = 0.
    const T speed = ceres::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + T(1e-24));
    for (int i = 0; i < 3; ++i) a[i] = T(gravity(i)) - T(drag_per_mass) * speed * v[i];
  }

  template <typename T>
  void step(T* p, T* v, double h) const {
    T k1v[3], k2v[3], k3v[3], k4v[3], a1[3], a2[3], a3[3], a4[3];
    for (int i = 0; i < 3; ++i) k1v[i] = v[i];
    acceleration(k1v, a1);
    for (int i = 0; i < 3; ++i) k2v[i] = v[i] + T(0.5 * h) * a1[i];
    acceleration(k2v, a2);
    for (int i = 0; i < 3; ++i) k3v[i] = v[i] + T(0.5 * h) * a2[i];
    acceleration(k3v, a3);
    for (int i = 0; i < 3; ++i) k4v[i] = v[i] + T(h) * a3[i];
    acceleration(k4v, a4);
    for (int i = 0; i < 3; ++i) {
      p[i] += T(h / 6.0) * (k1v[i] + T(2.0) * k2v[i] + T(2.0) * k3v[i] + k4v[i]);
      v[i] += T(h / 6.0) * (a1[i] + T(2.0) * a2[i] + T(2.0) * a3[i] + a4[i]);
    }
  }

  template <typename T>
  bool operator()(const T* const state, T* residuals) const {
    T p[3] = {state[0], state[1], state[2]};
    T v[3] = {state[3], state[4], state[5]};
    double t = t_ref;
    for (std::size_t k = 0; k < observations.size(); ++k) {
      const double dt = observations[k].t - t;
      if (dt > 0.0) {
        const int steps = std::max(1, static_cast<int>(std::ceil(dt / max_step)));
        for (int s = 0; s < steps; ++s) step(p, v, dt / steps);
        t = observations[k].t;
      }
      for (int i = 0; i < 3; ++i) residuals[3 * k + i] = p[i] - T(observations[k].position(i));
    }
    return true;
  }
};
}  // namespace

BallEstimate fitWithDrag(const std::vector<BallObservation>& observations, const BallState& start,
                         const BallEstimatorOptions& options) {
  auto* functor = new DragFlightResiduals;
  functor->observations = observations;
  std::sort(functor->observations.begin(), functor->observations.end(),
            [](const BallObservation& a, const BallObservation& b) { return a.t < b.t; });
  functor->t_ref = start.t;
  functor->drag_per_mass = options.ball.dragPerMass();
  functor->gravity = options.ball.gravity;
  functor->max_step = options.ball.integration_step;
  const int count = static_cast<int>(observations.size());

  double state[6];
  for (int i = 0; i < 3; ++i) {
    state[i] = start.position(i);
    state[3 + i] = start.velocity(i);
  }
  ceres::Problem problem;
  auto* cost = new ceres::AutoDiffCostFunction<DragFlightResiduals, ceres::DYNAMIC, 6>(functor, 3 * count);
  problem.AddResidualBlock(cost, nullptr, state);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.gradient_tolerance = 1e-16;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  BallEstimate estimate;
  estimate.num_observations = count;
  if (!summary.IsSolutionUsable()) {
    estimate.message = "drag fit failed: " + summary.message;
    return estimate;
  }
  // Covariance sigma^2 (J^T J)^-1 from the Jacobian at the optimum.
  double ssr = 0.0;
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian_crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &residuals, nullptr, &jacobian_crs);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(jacobian_crs.num_rows, jacobian_crs.num_cols);
  for (int row = 0; row < jacobian_crs.num_rows; ++row) {
    for (int k = jacobian_crs.rows[row]; k < jacobian_crs.rows[row + 1]; ++k) {
      jacobian(row, jacobian_crs.cols[k]) = jacobian_crs.values[k];
    }
  }
  for (double r : residuals) ssr += r * r;
  estimate.valid = true;
  estimate.residual_sum_of_squares = ssr;
  if (options.noise_std > 0.0) {
    estimate.sigma = options.noise_std;
  } else {
    estimate.sigma = std::sqrt(ssr / static_cast<double>(3 * count - 6));
    estimate.sigma_from_residuals = true;
  }
  const Eigen::Matrix<double, 6, 6> normal = jacobian.transpose() * jacobian;
  estimate.covariance = estimate.sigma * estimate.sigma * normal.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
  BallState reference;
  reference.t = start.t;
  reference.position = Eigen::Vector3d(state[0], state[1], state[2]);
  reference.velocity = Eigen::Vector3d(state[3], state[4], state[5]);
  estimate.trajectory = BallTrajectory(reference, options.ball);
  return estimate;
}

}  // namespace catchopt::detail
