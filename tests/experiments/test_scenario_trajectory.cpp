// The trajectory of a solved scenario (solveScenario with
// ScenarioRunOptions::trajectory) against the problem's torque limits:
// collocation imposes them at the interval midpoints only, so between them
// the torque recomputed by inverse dynamics may leave the limits by the
// midpoint scheme's discretization error. That error is measured here on the
// reference scenario and bounded (docs/cli.md states the figures).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/test_support/report_problem.hpp"

namespace catchopt::experiments {
namespace {

struct TorqueExcess {
  double relative = 0.0;  ///< max_k,j excess / max(|tau_min_j|, |tau_max_j|)
  double duration = 0.0;
  double objective = 0.0;
  int samples = 0;
};

TorqueExcess solveAndMeasure(PathObjective objective, int num_points) {
  Scenario scenario = catchopt::testing::loadReportProblemScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  scenario.settings.objective = objective;
  scenario.settings.num_points = num_points;
  ScenarioRunOptions options;
  options.with_oracle = false;
  options.trajectory = TrajectorySamplingOptions{};
  options.trajectory->sample_rate = 20000.0;  // dense: 50 us between samples
  const ScenarioSolve solve = solveScenario(scenario, options);
  EXPECT_TRUE(solve.result.isOptimal()) << solve.result.message;
  EXPECT_TRUE(solve.trajectory.has_value()) << solve.trajectory_message;
  TorqueExcess out;
  if (!solve.trajectory) return out;
  const TimeTrajectory& trajectory = *solve.trajectory;
  const PathParameterData& data = solve.problem->data();
  for (int k = 0; k < trajectory.numSamples(); ++k) {
    for (int j = 0; j < trajectory.numJoints(); ++j) {
      const double scale = std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j]));
      const double excess = std::max({0.0, trajectory.tau(j, k) - data.tau_max[j], data.tau_min[j] - trajectory.tau(j, k)});
      out.relative = std::max(out.relative, excess / scale);
    }
  }
  out.duration = trajectory.duration();
  out.objective = solve.verification.objective;
  out.samples = trajectory.numSamples();
  // The trajectory's T is the verifier's: the same dt_i.
  EXPECT_NEAR(trajectory.duration(), solve.verification.duration, 1e-12 * solve.verification.duration);
  std::cout << "  " << toString(objective) << " N = " << num_points << ": objective " << out.objective
            << ", T = " << out.duration << " s, " << out.samples << " samples, max relative torque excess "
            << out.relative << "\n";
  return out;
}

TEST(ScenarioTrajectory, TimeOptimalTorqueExcessIsTheMidpointErrorOfOrderDs) {
  // The time-optimal motion rides the limits, so the dense check sees the
  // scheme's error; measured on the reference scenario (docs/cli.md):
  //   N = 50: 0.0546, N = 100: 0.0276, N = 200: 0.0139 of the limit,
  // first order in ds (about 2.8 / N), the grid points' diagnostic size.
  double previous = 0.0;
  for (const int num_points : {50, 100, 200}) {
    const TorqueExcess excess = solveAndMeasure(PathObjective::kTime, num_points);
    EXPECT_GT(excess.relative, 0.0) << "N = " << num_points;
    EXPECT_LT(excess.relative, 3.0 / num_points) << "N = " << num_points;
    if (previous > 0.0) {
      // Doubling N halves a first-order error.
      EXPECT_GT(excess.relative, 0.4 * previous) << "N = " << num_points;
      EXPECT_LT(excess.relative, 0.6 * previous) << "N = " << num_points;
    }
    previous = excess.relative;
  }
}

TEST(ScenarioTrajectory, EnergyOptimalTorqueStaysWithinTheLimits) {
  // With T_catch = 0.6 s the energy optimum (T = 0.31 s) keeps off the
  // limits, midpoints and everywhere between them: measured excess 0.
  const TorqueExcess excess = solveAndMeasure(PathObjective::kEnergy, 50);
  EXPECT_LE(excess.relative, 1e-6);
}

}  // namespace
}  // namespace catchopt::experiments
