#pragma once
// Resource caps: the largest work a single request may ask for, checked
// where the request is read (the options' IsValid), before anything is
// allocated. Each protects against a typo (N: 1000000 for 100, a step of
// 1e-12 s) turning into minutes of work or gigabytes of memory; the values
// and their units are listed in docs/cli.md ("Resource caps"). A request
// above a cap is refused with one line naming the cap.

namespace catchopt::caps {

/// Grid points N of a path-parameter problem (a solve, the closed loop). At
/// N = 10^5 a solve needs about 300 MB; the report's grids are 50-200.
inline constexpr int kMaxGridPoints = 100'000;
/// Dense sub-samples per grid interval of the verifier and the safe discretization.
inline constexpr int kMaxDenseSamplesPerInterval = 1'000;
/// Points of a smoothed path (an NLP of 6 N variables).
inline constexpr int kMaxSmoothingPoints = 10'000;
/// Samples printed by `catchopt path`.
inline constexpr int kMaxPathSamples = 1'000'000;
/// Trajectory sample rate [Hz] (the number of samples is capped by TrajectorySamplingOptions::max_samples).
inline constexpr double kMaxSampleRateHz = 1e6;
/// Controller sample time Ts [s]: at least 0.1 ms (10 kHz), at most 1 s.
inline constexpr double kMinSampleTime = 1e-4;
inline constexpr double kMaxSampleTime = 1.0;
/// Plant integration step [s]: at least 1 us, at most 0.1 s.
inline constexpr double kMinIntegrationStep = 1e-6;
inline constexpr double kMaxIntegrationStep = 0.1;
/// Camera observation rate [Hz].
inline constexpr double kMaxCameraRateHz = 1e4;
/// Simulated time after the catch [s] and camera period [s].
inline constexpr double kMaxTimeAfterCatch = 60.0;
inline constexpr double kMinCameraPeriod = 1e-4;
inline constexpr double kMaxCameraPeriod = 10.0;
/// Actuation delay of the closed loop [samples]: a second at 1 kHz.
inline constexpr int kMaxDelaySamples = 1000;

}  // namespace catchopt::caps
