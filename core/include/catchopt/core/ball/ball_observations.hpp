#pragma once
// Noisy camera observations of a ball flight: positions at a fixed rate with
// independent Gaussian noise per axis, from a seeded std::mt19937_64 so that
// every run with the same seed sees the same observations.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/core/ball/ball_flight.hpp"

namespace catchopt {

/// One camera measurement of the ball centre.
struct BallObservation {
  double t = 0.0;                                      ///< time stamp [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< measured position [m]
};

struct BallObservationOptions {
  /// Camera frame rate [Hz]; the report's camera runs at 100 Hz.
  double rate = 100.0;
  /// Standard deviation of the position noise per axis [m] (0: noiseless).
  double noise_std = 0.005;
  /// Time stamp of the first observation [s].
  double start_time = 0.0;
  /// Seed of the std::mt19937_64 engine.
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

/// Yields observations of a true flight one frame at a time.
class BallObservationGenerator {
 public:
  /// Throws InputError on invalid options.
  BallObservationGenerator(BallTrajectory truth, const BallObservationOptions& options = {});
  ~BallObservationGenerator();
  BallObservationGenerator(BallObservationGenerator&&) noexcept;
  BallObservationGenerator& operator=(BallObservationGenerator&&) noexcept;

  /// The next frame: t = start_time + k / rate for k = 0, 1, ...
  BallObservation next();
  /// Every frame with time stamp <= t_end (continuing from the last one).
  std::vector<BallObservation> until(double t_end);

  const BallTrajectory& truth() const { return truth_; }

 private:
  struct Engine;
  BallTrajectory truth_;
  BallObservationOptions options_;
  long frame_ = 0;
  std::unique_ptr<Engine> engine_;
};

}  // namespace catchopt
