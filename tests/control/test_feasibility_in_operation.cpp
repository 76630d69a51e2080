// The quick variant of results/feasibility_in_operation: the first seeded
// throws of experiments/feasibility_in_operation.yaml through the
// time-optimal loop, every failed re-solve with the oracle's cause and the
// first loss located.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/catch_study.hpp"

namespace catchopt {
namespace {

TEST(FeasibilityInOperation, EveryFailedReSolveHasACauseAndTheFirstIsLocated) {
  CatchSimulationConfig config =
      loadCatchSimulationConfig(std::string(CATCHOPT_SOURCE_DIR) + "/experiments/feasibility_in_operation.yaml");
  ASSERT_EQ(config.loop.objective, PathObjective::kTime);
  config.loop.discretization = Discretization::kMidpoint;
  experiments::CatchStudySettings settings;
  settings.throws = 8;  // the study's seed: throw 7 loses a re-solve
  settings.seed = 21;
  const experiments::CatchStudyResult study = experiments::runCatchStudy(config, settings);
  int lost = 0;
  for (const auto& r : study.records) {
    if (!r.ran) continue;
    const ClosedLoopSummary& s = r.summary;
    int by_cause = 0;
    for (const auto& [cause, count] : s.failure_causes) by_cause += count;
    EXPECT_EQ(by_cause, s.failed_solves) << "throw " << r.index;
    // The loop's reduced backend solves every re-solve the oracle finds
    // feasible: throw 5's first re-solve (the speed bounds alone, T nearly
    // flat there) cycled to the iteration limit before the corrector's
    // second-order term was scaled (docs/backends.md, Reduced).
    EXPECT_EQ(s.failure_causes.count("solver"), 0u) << "throw " << r.index;
    if (s.failed_solves == 0) {
      EXPECT_TRUE(s.first_failure_cause.empty());
      EXPECT_TRUE(std::isnan(s.first_failure_t));
      continue;
    }
    ++lost;
    EXPECT_GT(s.failure_causes.count(s.first_failure_cause), 0u);
    EXPECT_GE(s.first_failure_s, 0.0);
    EXPECT_LT(s.first_failure_s, 1.0);
    EXPECT_GT(s.first_failure_t, 0.0);  // feasible at the start: the loss comes later
    EXPECT_LT(s.first_failure_t, s.t_catch);
    // A speed or torque loss: the measured start lies above the feasible set's largest.
    if (s.first_failure_cause == "torque" || s.first_failure_cause == "speed") {
      EXPECT_GT(s.first_failure_b_init_excess, 0.0);
    }
  }
  EXPECT_GE(lost, 1);
  ASSERT_EQ(study.records.size(), 8u);
  EXPECT_EQ(study.records[7].summary.first_failure_cause, "torque");
  int first_losses = 0;
  for (const auto& [cause, runs] : study.first_failure_causes) first_losses += runs;
  EXPECT_EQ(first_losses, lost);
}

}  // namespace
}  // namespace catchopt
