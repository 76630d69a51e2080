#include "catchopt/core/ball/catch_plan.hpp"

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

CatchPlan planCatch(const Model& model, Data& data, const InverseKinematics& ik, const BallTrajectory& flight,
                    double t_now, const Eigen::VectorXd& q_current, const CatchPointOptions& options) {
  if (q_current.size() != model.nq) {
    throw InputError("catch plan: q_current has dim " + std::to_string(q_current.size()) + ", the model " +
                     std::to_string(model.nq));
  }
  if (!q_current.allFinite()) throw InputError("catch plan: q_current must be finite");
  forwardKinematics(model, data, q_current);
  CatchPlan plan;
  plan.point = computeCatchPoint(flight, t_now, flangePlacement(model, data), options);
  if (!plan.point.catchable) {
    plan.reason = plan.point.reason;
    return plan;
  }
  plan.ik = ik.solve(plan.point.flange_pose, q_current);
  if (!plan.ik.success) {
    plan.reason = "no joint configuration reaches the catch pose: " + plan.ik.reason;
    return plan;
  }
  plan.catchable = true;
  plan.q_catch = plan.ik.q;
  return plan;
}

}  // namespace catchopt
