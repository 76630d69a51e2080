#pragma once
// Actuation delay and its compensation.
//
// On a real robot the command computed from the measurement at t_k reaches
// the drives at t_k + d, d = delay_samples Ts at the least one sample: the
// estimate, the solve and the interpolation take their time, and the bus
// delivers at the next sample. Meanwhile the drives still apply the commands
// sent before. A controller that plans from the measurement as if it were
// the state at t_k + d tracks late; a state predictor estimates the state at
// t_k + d from the measurement and the commands already sent, and the
// controller plans from that (the report's future work names a linear
// predictor):
//   kNone      q^ = q_m, qd^ = qd_m, and the plan is made for t_k (no
//              compensation: the loop as if there were no delay);
//   kLinear    q^ = q_m + qd_m d, qd^ = qd_m (constant velocity over d);
//   kModel     the controller's own model integrated over d under the
//              pending commands with the drives' PD law (core/plant/plant.hpp),
//              from the measured state: as exact as the model.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/plant/plant.hpp"

namespace catchopt {

enum class StatePredictorKind { kNone, kLinear, kModel };
constexpr std::array<EnumName<StatePredictorKind>, 3> enumNames(StatePredictorKind) {
  return {{{StatePredictorKind::kNone, "none"}, {StatePredictorKind::kLinear, "linear"}, {StatePredictorKind::kModel, "model"}}};
}

/// The commands sent but not yet applied, oldest first: a ring of fixed
/// capacity (the delay in samples) that allocates nothing once its slots
/// have their sizes.
class PendingCommands {
 public:
  /// delay_samples >= 0 slots, each filled with initial (the command the
  /// drives apply before the first computed one arrives).
  void reset(int delay_samples, const PlantCommand& initial);
  /// Pushes the newest command and returns the one the drives apply now
  /// (command itself when there is no delay).
  const PlantCommand& exchange(const PlantCommand& command);
  int size() const { return static_cast<int>(slots_.size()); }
  /// i-th pending command, 0 = the next to be applied.
  const PlantCommand& operator[](int i) const;

 private:
  std::vector<PlantCommand> slots_;
  PlantCommand applied_;
  int head_ = 0;
};

class StatePredictor {
 public:
  /// model: the controller's; kp, kd: the drives' gains (dim nq); saturate:
  /// whether the drives clip at the effort limits; sample_time: Ts > 0.
  StatePredictor(const Model& model, StatePredictorKind kind, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                 bool saturate, double sample_time);
  ~StatePredictor();

  /// The state at t_k + pending.size() Ts from the measurement at t_k.
  void predict(const Eigen::VectorXd& q_measured, const Eigen::VectorXd& qd_measured, const PendingCommands& pending,
               Eigen::VectorXd& q, Eigen::VectorXd& qd);

  StatePredictorKind kind() const { return kind_; }

 private:
  StatePredictorKind kind_;
  double sample_time_;
  std::unique_ptr<PlantSimulator> model_plant_;  ///< kModel: the controller's model as a noise-free plant
};

}  // namespace catchopt
