#pragma once
// Catch point plus inverse kinematics: where and in which joint configuration
// to catch. Not catchable (with the reason) when the heuristic finds no catch
// point or when no joint configuration within the limits reaches the catch pose.

#include <Eigen/Core>
#include <string>

#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"

namespace catchopt {

struct Model;
struct Data;

struct CatchPlan {
  bool catchable = false;
  std::string reason;  ///< "" if catchable
  CatchPoint point;
  IkResult ik;
  Eigen::VectorXd q_catch;  ///< dim nq, the solution nearest q_current (empty if none)
};

/// The current flange pose comes from forwardKinematics(q_current).
/// q_current: dim model.nq. Throws InputError on bad input (see
/// computeCatchPoint and InverseKinematics::solve).
CatchPlan planCatch(const Model& model, Data& data, const InverseKinematics& ik, const BallTrajectory& flight,
                    double t_now, const Eigen::VectorXd& q_current, const CatchPointOptions& options);

}  // namespace catchopt
