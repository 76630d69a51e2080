#include "catchopt/core/kinematics/inverse_kinematics.hpp"

#include <cmath>
#include <limits>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/kinematics/numerical_inverse_kinematics.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

double rotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

IkResult InverseKinematics::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current) const {
  const Model& robot = *model_;
  if (!target.matrix().allFinite()) throw InputError("inverse kinematics: target pose must be finite");
  if (q_current.size() != robot.nq) {
    throw InputError("inverse kinematics: q_current has dim " + std::to_string(q_current.size()) + ", the model " +
                     std::to_string(robot.nq));
  }
  if (!q_current.allFinite()) throw InputError("inverse kinematics: q_current must be finite");
  const Eigen::Matrix3d r = target.linear();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-9 || r.determinant() < 0.0) {
    throw InputError("inverse kinematics: target rotation is not orthonormal");
  }

  IkResult result;
  solveImpl(target, q_current, result);

  Data data(robot);
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    forwardKinematics(robot, data, result.solutions[k]);
    const Eigen::Isometry3d& reached = flangePlacement(robot, data);
    result.max_position_error =
        std::max(result.max_position_error, (reached.translation() - target.translation()).norm());
    result.max_orientation_error =
        std::max(result.max_orientation_error, rotationDistance(reached.linear(), target.linear()));
    const double distance = (result.solutions[k] - q_current).norm();
    if (distance < best_distance) {
      best_distance = distance;
      result.best = static_cast<int>(k);
    }
  }
  result.success = !result.solutions.empty();
  if (result.success) {
    result.q = result.solutions[result.best];
    result.reason.clear();
  } else if (result.reason.empty()) {
    result.reason = "no joint configuration reaches the pose";
  }
  return result;
}

std::unique_ptr<InverseKinematics> makeInverseKinematics(const Model& model) {
  if (Irb120InverseKinematics::applies(model, nullptr)) return std::make_unique<Irb120InverseKinematics>(model);
  return std::make_unique<NumericalInverseKinematics>(model);
}

}  // namespace catchopt
