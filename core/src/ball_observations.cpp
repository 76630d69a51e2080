#include "catchopt/core/ball/ball_observations.hpp"

#include <cmath>
#include <random>

#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"

namespace catchopt {

bool BallObservationOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(std::isfinite(rate) && rate > 0.0)) return fail("observation rate must be finite and > 0");
  if (rate > caps::kMaxCameraRateHz) return fail("observation rate must be <= 1e4 Hz (the cap on the camera rate)");
  if (!(std::isfinite(noise_std) && noise_std >= 0.0)) return fail("observation noise_std must be finite and >= 0");
  if (!std::isfinite(start_time)) return fail("observation start_time must be finite");
  return true;
}

struct BallObservationGenerator::Engine {
  std::mt19937_64 random;
  std::normal_distribution<double> normal{0.0, 1.0};
};

BallObservationGenerator::BallObservationGenerator(BallTrajectory truth, const BallObservationOptions& options)
    : truth_(std::move(truth)), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("ball observations: " + error);
  engine_ = std::make_unique<Engine>();
  engine_->random.seed(options.seed);
}

BallObservationGenerator::~BallObservationGenerator() = default;
BallObservationGenerator::BallObservationGenerator(BallObservationGenerator&&) noexcept = default;
BallObservationGenerator& BallObservationGenerator::operator=(BallObservationGenerator&&) noexcept = default;

BallObservation BallObservationGenerator::next() {
  BallObservation observation;
  // Time stamps from the frame index, not by accumulation, so they do not drift.
  observation.t = options_.start_time + static_cast<double>(frame_) / options_.rate;
  ++frame_;
  observation.position = truth_.position(observation.t);
  if (options_.noise_std > 0.0) {
    for (int axis = 0; axis < 3; ++axis) {
      observation.position(axis) += options_.noise_std * engine_->normal(engine_->random);
    }
  }
  return observation;
}

std::vector<BallObservation> BallObservationGenerator::until(double t_end) {
  std::vector<BallObservation> list;
  while (options_.start_time + static_cast<double>(frame_) / options_.rate <= t_end + 1e-12) list.push_back(next());
  return list;
}

}  // namespace catchopt
