// The catch check at the ball's arrival (catch_check.hpp).
#include "catchopt/control/catch_check.hpp"

#include <utility>

namespace catchopt {

CatchCheck::CatchCheck(const ClosedLoopOptions& options, std::optional<BallTrajectory> ball)
    : options_(options), ball_(std::move(ball)) {}

void CatchCheck::advance(PlantSimulator& plant, const PlantCommand& command, double t, bool active,
                         const CatchTarget& target) {
  const double ts = options_.sample_time;
  const double t_catch = target.t_catch;
  if (checked_ || !active || !(t_catch >= t && t_catch < t + ts)) {
    plant.advance(command, ts);
    return;
  }
  // Split the sample at the ball's arrival to look at the tool there.
  if (t_catch > t) plant.advance(command, t_catch - t);
  judge(plant, target);
  if (t + ts - t_catch > 1e-12) plant.advance(command, t + ts - t_catch);
}

void CatchCheck::judge(PlantSimulator& plant, const CatchTarget& target) {
  Data plant_data(plant.model());
  Eigen::Vector3d p, v;
  toolState(plant.model(), plant_data, plant.q(), plant.qd(), options_.tool_offset, p, v);
  const Eigen::Vector3d ball = ball_ ? ball_->position(target.t_catch) : target.position;
  position_error_ = (p - ball).norm();
  velocity_error_ = v.norm();
  joint_error_ = (plant.q() - target.q_catch).norm();
  caught_ = position_error_ <= options_.catch_radius && velocity_error_ <= options_.rest_speed;
  checked_ = true;
}

void CatchCheck::report(ClosedLoopSummary& summary) const {
  if (!checked_) return;
  summary.caught = caught_;
  summary.catch_position_error_m = position_error_;
  summary.catch_velocity_error = velocity_error_;
  summary.final_joint_error = joint_error_;
}

}  // namespace catchopt
