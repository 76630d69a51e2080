#pragma once
// CatchCheck: the plant advanced sample by sample, with the catch judged at
// the ball's arrival time (closed_loop.hpp: a catch is the tool within
// catch_radius of the ball, moving slower than rest_speed).

#include <Eigen/Core>
#include <optional>

#include "catchopt/control/closed_loop.hpp"
#include "catchopt/core/ball/ball_flight.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/plant/plant.hpp"

namespace catchopt {

class CatchCheck {
 public:
  /// options: tool_offset, catch_radius, rest_speed, sample_time are read.
  /// ball: the true flight (empty: the target's own position is the ball's).
  CatchCheck(const ClosedLoopOptions& options, std::optional<BallTrajectory> ball);

  /// Advances plant over [t, t + Ts) under command. When active and the
  /// target's t_catch falls in this sample (the first time), the sample is
  /// split there and the tool is judged against the ball.
  void advance(PlantSimulator& plant, const PlantCommand& command, double t, bool active, const CatchTarget& target);

  bool checked() const { return checked_; }
  /// caught, catch_position_error_m, catch_velocity_error, final_joint_error.
  void report(ClosedLoopSummary& summary) const;

 private:
  void judge(PlantSimulator& plant, const CatchTarget& target);

  const ClosedLoopOptions& options_;
  std::optional<BallTrajectory> ball_;
  bool checked_ = false, caught_ = false;
  double position_error_ = 0.0, velocity_error_ = 0.0, joint_error_ = 0.0;
};

}  // namespace catchopt
