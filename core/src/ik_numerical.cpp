#include <Eigen/LU>
#include <cmath>
#include <algorithm>
#include <limits>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/numerical_inverse_kinematics.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

bool NumericalIkOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (num_starts < 1) return fail("num_starts must be >= 1");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(std::isfinite(damping) && damping > 0.0)) return fail("damping must be > 0");
  if (!(std::isfinite(tolerance) && tolerance > 0.0)) return fail("tolerance must be > 0");
  if (!(std::isfinite(distinct_distance) && distinct_distance > 0.0)) return fail("distinct_distance must be > 0");
  return true;
}

NumericalInverseKinematics::NumericalInverseKinematics(const Model& model, const Options& options)
    : InverseKinematics(model), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("numerical inverse kinematics: " + error);
}

void NumericalInverseKinematics::solveImpl(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current,
                                           IkResult& result) const {
  const Model& robot = model();
  const int n = robot.nq;
  Data data(robot);
  Eigen::MatrixXd jacobian(6, n);
  std::mt19937_64 random(options_.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double best_error = std::numeric_limits<double>::infinity();

  for (int start = 0; start < options_.num_starts; ++start) {
    Eigen::VectorXd q(n);
    if (start == 0) {
      q = q_current.cwiseMax(robot.position_lower).cwiseMin(robot.position_upper);
    } else {
      for (int j = 0; j < n; ++j) {
        q(j) = robot.position_lower(j) + unit(random) * (robot.position_upper(j) - robot.position_lower(j));
      }
    }
    bool converged = false;
    for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
      computeToolJacobian(robot, data, q, jacobian);
      const Eigen::Isometry3d& reached = toolPlacement(robot, data);
      Vector6d error;
      error.head<3>() = target.translation() - reached.translation();
      const Eigen::AngleAxisd rotation_error(target.linear() * reached.linear().transpose());
      error.tail<3>() = rotation_error.angle() * rotation_error.axis();
      const double size = std::max(error.head<3>().norm(), std::abs(rotation_error.angle()));
      best_error = std::min(best_error, size);
      if (size < options_.tolerance) {
        converged = true;
        break;
      }
      // Damped least squares step dq = J^T (J J^T + lambda^2 I)^-1 e, the
      // damping shrinking with the error so that the last steps are
      // Gauss-Newton steps (quadratic convergence) away from singularities.
      const double lambda = options_.damping * std::min(1.0, size);
      const Matrix6d damped = jacobian * jacobian.transpose() + lambda * lambda * Matrix6d::Identity();
      const Eigen::VectorXd step = jacobian.transpose() * damped.partialPivLu().solve(error);
      q = (q + step).cwiseMax(robot.position_lower).cwiseMin(robot.position_upper);
    }
    if (!converged) continue;
    bool duplicate = false;
    for (const auto& known : result.solutions) duplicate = duplicate || (known - q).norm() < options_.distinct_distance;
    if (!duplicate) result.solutions.push_back(q);
  }
  if (result.solutions.empty()) {
    result.reason = "no start converged within the joint limits (smallest pose error " + std::to_string(best_error) +
                    " after " + std::to_string(options_.num_starts) + " starts)";
  }
}

}  // namespace catchopt
