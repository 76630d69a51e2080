// The closed loop end to end: a perfect model reaches the catch point, a
// forced solver failure is survived, bad configurations are refused.
#include <gtest/gtest.h>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt {
namespace {

// The report's ball, a perfect plant (no mismatch, no friction difference,
// no noise), a coarse grid to keep the test short.
const char* kPerfectConfig = R"(
q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]
ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}
plant: {viscous_friction_scale: 0.0}
controller: {num_points: 10, objective: energy, time_after_catch: 0.05}
solver: {name: ipopt}
)";

// The controller's model has no viscous friction either: the plant's is
// removed so that the plant is the controller's model exactly.
CatchSimulationConfig perfect() {
  CatchSimulationConfig config = parseCatchSimulationConfig(kPerfectConfig, "perfect");
  return config;
}

TEST(ClosedLoop, PerfectModelReachesTheCatchPoint) {
  const ClosedLoopResult result = simulateCatch(perfect());
  const auto& summary = result.summary;
  EXPECT_EQ(summary.failed_solves, 0);
  EXPECT_TRUE(summary.terminated);
  EXPECT_LT(summary.catch_position_error_m, 5e-3);
  EXPECT_LT(summary.catch_velocity_error, 0.05);
  EXPECT_TRUE(summary.caught);
  EXPECT_LE(summary.duration_s, summary.t_catch + 1e-9);
  EXPECT_GT(summary.energy, 0.0);
}

// Fails the calls in [first, last] (counting from 0) with a solver error,
// delegating the others to a real backend.
class FailingSolver : public Solver {
 public:
  FailingSolver(int first, int last) : inner_(makeSolver("ipopt")), first_(first), last_(last) {}
  std::string name() const override { return "failing"; }
  SolverCapabilities capabilities() const override { return inner_->capabilities(); }
  void setOption(const std::string& key, const std::string& value) override { inner_->setOption(key, value); }
  std::map<std::string, std::string> options() const override { return inner_->options(); }
  int calls() const { return calls_; }

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override {
    const int call = calls_++;
    if (call >= first_ && call <= last_) {
      SolveResult failed;
      failed.status = SolveStatus::kSolverError;
      failed.message = "injected failure";
      return failed;
    }
    return inner_->solve(problem, x0);
  }

 private:
  std::unique_ptr<Solver> inner_;
  int first_, last_;
  int calls_ = 0;
};

TEST(ClosedLoop, SurvivesForcedSolverFailures) {
  FailingSolver solver(10, 19);
  const ClosedLoopResult result = simulateCatch(perfect(), &solver);
  EXPECT_EQ(result.summary.failed_solves, 10);
  EXPECT_EQ(result.summary.solves, solver.calls());
  int fallbacks = 0;
  for (const auto& sample : result.samples) fallbacks += sample.status.rfind("fallback:", 0) == 0;
  EXPECT_EQ(fallbacks, 10);
  // The last good solution carried the arm through: it still gets there.
  EXPECT_LT(result.summary.catch_position_error_m, 2e-2);
}

TEST(ClosedLoop, AllFailingStillEndsWithAResult) {
  FailingSolver solver(0, 1 << 30);
  const ClosedLoopResult result = simulateCatch(perfect(), &solver);
  EXPECT_EQ(result.summary.failed_solves, result.summary.solves);
  EXPECT_FALSE(result.summary.caught);
}

void expectRefused(const std::string& yaml, const std::string& fragment) {
  try {
    const CatchSimulationConfig config = parseCatchSimulationConfig(yaml, "bad.yaml");
    simulateCatch(config);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(ClosedLoop, RefusesBadConfigs) {
  const std::string base = "q_init: [0, 0, 0, 0, 0.5, 0]\nball: {position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}\n";
  expectRefused(base + "controller: {num_pints: 15}\n", "num_pints");
  expectRefused(base + "controller: {num_points: 2}\n", "num_points");
  expectRefused(base + "controller: {sample_time: -0.004}\n", "sample_time");
  expectRefused(base + "controller: {objective: fastest}\n", "objective");
  expectRefused(base + "plant: {mass_scale: 0}\n", "mass_scale");
  expectRefused(base + "solver: {name: simplex}\n", "simplex");
  expectRefused("q_init: [0, 0, 0]\nball: {position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}\n", "q_init");
  expectRefused("q_init: [0, 0, 0, 0, 0.5, 0]\nball: {position: [2, 0], velocity: [-3.15, 0, 2.86]}\n", "position");
  // A ball thrown away from the robot is never within reach.
  expectRefused("q_init: [0, 0, 0, 0, 0.5, 0]\nball: {position: [2, 0, 0], velocity: [3.15, 0, 2.86]}\n", "caught");
}

}  // namespace
}  // namespace catchopt
