// Actuation delay and its compensation (state_predictor.hpp).
#include "catchopt/control/state_predictor.hpp"

#include "catchopt/core/error.hpp"

namespace catchopt {

void PendingCommands::reset(int delay_samples, const PlantCommand& initial) {
  if (delay_samples < 0) throw InputError("pending commands: delay_samples must be >= 0");
  slots_.assign(static_cast<std::size_t>(delay_samples), initial);
  head_ = 0;
}

const PlantCommand& PendingCommands::exchange(const PlantCommand& command) {
  if (slots_.empty()) return command;
  PlantCommand& oldest = slots_[static_cast<std::size_t>(head_)];
  // Copy-assignments between vectors of equal size: no allocation.
  applied_ = oldest;
  oldest = command;
  head_ = (head_ + 1) % size();
  return applied_;
}

const PlantCommand& PendingCommands::operator[](int i) const {
  return slots_[static_cast<std::size_t>((head_ + i) % size())];
}

StatePredictor::StatePredictor(const Model& model, StatePredictorKind kind, const Eigen::VectorXd& kp,
                               const Eigen::VectorXd& kd, bool saturate, double sample_time)
    : kind_(kind), sample_time_(sample_time) {
  if (!(sample_time > 0.0)) throw InputError("state predictor: sample_time must be > 0");
  if (kind_ == StatePredictorKind::kModel) {
    PlantOptions options;
    options.kp = kp;
    options.kd = kd;
    options.saturate = saturate;
    model_plant_ = std::make_unique<PlantSimulator>(model, options);
  }
}

StatePredictor::~StatePredictor() = default;

void StatePredictor::predict(const Eigen::VectorXd& q_measured, const Eigen::VectorXd& qd_measured,
                             const PendingCommands& pending, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const double delay = pending.size() * sample_time_;
  switch (kind_) {
    case StatePredictorKind::kNone:
      q = q_measured;
      qd = qd_measured;
      return;
    case StatePredictorKind::kLinear:
      q = q_measured + delay * qd_measured;
      qd = qd_measured;
      return;
    case StatePredictorKind::kModel:
      model_plant_->reset(q_measured, qd_measured, 0.0);
      for (int i = 0; i < pending.size(); ++i) model_plant_->advance(pending[i], sample_time_);
      q = model_plant_->q();
      qd = model_plant_->qd();
      return;
  }
}

}  // namespace catchopt
