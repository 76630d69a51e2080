// The closed loop end to end: a perfect model reaches the catch point, a
// forced solver failure is survived, backends and warm starts do not change
// the run, bad configurations are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt {
namespace {

// The report's ball, a perfect plant (no mismatch, no friction difference,
// no noise), a coarse grid to keep the test short.
const char* kPerfectConfig = R"(
path: {q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0], tangent_factors: [1, 1]}
problem: {N: 10, objective: energy, friction: coulomb}
ball: {position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}
loop: {time_after_catch: 0.05, plant: {viscous_friction_scale: 0.0}}
solver: ipopt
)";

// The controller's model has no viscous friction (friction: coulomb), and the
// plant's is removed, so that the plant is the controller's model exactly.
CatchSimulationConfig perfect() {
  CatchSimulationConfig config = parseCatchSimulationConfig(kPerfectConfig, "perfect");
  return config;
}

TEST(ClosedLoop, PerfectModelReachesTheCatchPoint) {
  const ClosedLoopResult result = simulateCatch(perfect());
  const auto& summary = result.summary;
  EXPECT_EQ(summary.failed_solves, 0);
  EXPECT_TRUE(summary.terminated);
  // Within half the catch radius: the blind termination phase's PD drives
  // (kp = 10 effort per rad) settle the rotors' reflected inertia to 5.1 mm
  // at T_catch (3.0 mm with armature: none).
  EXPECT_LT(summary.catch_position_error_m, 1e-2);
  EXPECT_LT(summary.catch_velocity_error, 0.05);
  EXPECT_TRUE(summary.caught);
  EXPECT_LE(summary.duration_s, summary.t_catch + 1e-9);
  EXPECT_GT(summary.energy, 0.0);
}

// Largest joint-position difference between two runs, sample by sample.
double largestPositionGap(const ClosedLoopResult& a, const ClosedLoopResult& b) {
  if (a.samples.size() != b.samples.size()) return std::numeric_limits<double>::infinity();
  double gap = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    gap = std::max(gap, (a.samples[k].q - b.samples[k].q).lpNorm<Eigen::Infinity>());
  return gap;
}

// The loop's outcome is the problem's, not the backend's: the interior-point
// backend and Ipopt (both to 1e-10) drive the arm along the same trajectory.
TEST(ClosedLoop, IpmAndIpoptDriveTheSameRun) {
  CatchSimulationConfig ipopt_config = perfect();
  ipopt_config.solver_options = {{"tol", "1e-10"}};
  CatchSimulationConfig ipm_config = perfect();
  ipm_config.solver = "ipm";
  ipm_config.solver_options = {{"tol", "1e-10"}};
  const ClosedLoopResult with_ipopt = simulateCatch(ipopt_config);
  const ClosedLoopResult with_ipm = simulateCatch(ipm_config);
  EXPECT_EQ(with_ipm.summary.failed_solves, 0);
  EXPECT_EQ(with_ipm.summary.solves, with_ipopt.summary.solves);
  EXPECT_TRUE(with_ipm.summary.caught);
  EXPECT_LT(largestPositionGap(with_ipm, with_ipopt), 1e-6);
  EXPECT_NEAR(with_ipm.summary.energy, with_ipopt.summary.energy, 1e-6 * with_ipopt.summary.energy);
}

// The primal-dual warm start (previous multipliers, shifted profile) only
// changes where each solve starts, never where it ends.
TEST(ClosedLoop, WarmStartDoesNotChangeTheRun) {
  CatchSimulationConfig warm = perfect();
  warm.solver = "ipm";
  warm.solver_options = {{"tol", "1e-10"}};
  CatchSimulationConfig cold = warm;
  cold.loop.warm_start = false;
  const ClosedLoopResult warm_run = simulateCatch(warm);
  const ClosedLoopResult cold_run = simulateCatch(cold);
  EXPECT_EQ(warm_run.summary.failed_solves, 0);
  EXPECT_EQ(cold_run.summary.failed_solves, 0);
  EXPECT_LT(largestPositionGap(warm_run, cold_run), 1e-6);
  // ... and it ends there sooner: the recorded iterations of the run.
  const auto iterations = [](const ClosedLoopResult& run) {
    int total = 0;
    for (const ClosedLoopSample& sample : run.samples) total += sample.solver_iterations;
    return total;
  };
  EXPECT_LT(iterations(warm_run), iterations(cold_run));
}

// Every solve's iterations are kept: in the sample, in the summary's
// median / p99 / maximum, and as the CSV's last column.
TEST(ClosedLoop, EverySolveRecordsItsIterations) {
  CatchSimulationConfig config = perfect();
  config.solver = "conic";
  const ClosedLoopResult run = simulateCatch(config);
  ASSERT_GT(run.summary.solves, 0);
  int largest = 0, solved = 0;
  for (const ClosedLoopSample& sample : run.samples) {
    if (sample.grid_points > 0) {
      EXPECT_GE(sample.solver_iterations, 1) << "t = " << sample.t;
      ++solved;
    } else {
      EXPECT_EQ(sample.solver_iterations, 0) << "t = " << sample.t;
    }
    largest = std::max(largest, sample.solver_iterations);
  }
  ASSERT_GT(solved, 0);
  EXPECT_EQ(run.summary.max_solver_iterations, largest);
  EXPECT_GE(run.summary.median_solver_iterations, 1.0);
  EXPECT_LE(run.summary.median_solver_iterations, run.summary.p99_solver_iterations);
  EXPECT_LE(run.summary.p99_solver_iterations, run.summary.max_solver_iterations);
  std::ostringstream csv;
  writeClosedLoopCsv(run, csv);
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "solver_iterations");
  for (const ClosedLoopSample& sample : run.samples) {
    ASSERT_TRUE(std::getline(lines, row));
    EXPECT_EQ(row.substr(row.rfind(',') + 1), std::to_string(sample.solver_iterations));
  }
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
  // Call 0 is the stand-in solve before the run (prepareSession), which
  // the loop does not count: calls 11-20 are the loop's 11th to 20th solves.
  FailingSolver solver(11, 20);
  const ClosedLoopResult result = simulateCatch(perfect(), &solver);
  EXPECT_EQ(result.summary.failed_solves, 10);
  EXPECT_EQ(result.summary.solves + 1, solver.calls());
  int fallbacks = 0;
  for (const auto& sample : result.samples) fallbacks += sample.status.rfind("fallback:", 0) == 0;
  EXPECT_EQ(fallbacks, 10);
  // The problems were feasible (the inner backend solves their neighbours):
  // the oracle puts every failure down to the backend, the first at the
  // 11th solve.
  EXPECT_EQ(result.summary.failure_causes, (std::map<std::string, int>{{"solver", 10}}));
  EXPECT_EQ(result.summary.first_failure_cause, "solver");
  const auto first = std::find_if(result.samples.begin(), result.samples.end(),
                                  [](const ClosedLoopSample& s) { return !s.failure_cause.empty(); });
  ASSERT_NE(first, result.samples.end());
  EXPECT_EQ(first->failure_cause, "solver");
  // Posed for the instant its command acts: the sample's time plus the delay.
  const ClosedLoopOptions& loop = perfect().loop;
  EXPECT_NEAR(result.summary.first_failure_t, first->t + loop.actuation_delay_samples * loop.sample_time, 1e-12);
  // The last good solution carried the arm through: it still gets there.
  EXPECT_LT(result.summary.catch_position_error_m, 2e-2);
}

TEST(ClosedLoop, AllFailingStillEndsWithAResult) {
  // Without the least-time fallback nothing ever moves the arm.
  CatchSimulationConfig config = perfect();
  config.loop.least_time_fallback = false;
  FailingSolver solver(0, 1 << 30);
  const ClosedLoopResult result = simulateCatch(config, &solver);
  EXPECT_EQ(result.summary.failed_solves, result.summary.solves);
  EXPECT_EQ(result.summary.least_time_fallbacks, 0);
  EXPECT_FALSE(result.summary.caught);
}

TEST(ClosedLoop, TheLeastTimeFallbackReplacesEveryFailedSolve) {
  // Every solve fails while T_catch is imposed: each is replaced by the
  // verified least-time motion, which takes the arm to the catch pose.
  FailingSolver solver(0, 1 << 30);
  const ClosedLoopResult result = simulateCatch(perfect(), &solver);
  EXPECT_GT(result.summary.solves, 0);
  EXPECT_EQ(result.summary.failed_solves, result.summary.solves);
  EXPECT_EQ(result.summary.least_time_fallbacks, result.summary.failed_solves);
  EXPECT_LT(result.summary.final_joint_error, 0.05);
}

TEST(ClosedLoop, ALateProblemIsSettledByTheOracleWithoutTheBackend) {
  // A deadline of half the time left (arrival_margin above it is capped
  // there), which the arm mostly cannot meet: after a solve failed by time,
  // a step whose least time (the exact oracle) exceeds T_catch is settled by
  // the least-time motion without a call of the backend; the steps on time
  // again are solved. Call 0 is the stand-in solve before the run.
  CatchSimulationConfig config = perfect();
  config.loop.arrival_margin = 10.0;
  FailingSolver counting(-1, -1);
  const ClosedLoopResult result = simulateCatch(config, &counting);
  int settled_by_oracle = 0;
  for (const auto& sample : result.samples) {
    if (sample.status != "fallback:exceeds_t_catch+least_time") continue;
    ++settled_by_oracle;
    EXPECT_EQ(sample.failure_cause, "time");
  }
  EXPECT_GT(settled_by_oracle, result.summary.solves / 2);
  EXPECT_EQ(counting.calls(), 1 + result.summary.solves - settled_by_oracle);
  EXPECT_EQ(result.summary.failure_causes, (std::map<std::string, int>{{"time", result.summary.failed_solves}}));
  EXPECT_EQ(result.summary.least_time_fallbacks, result.summary.failed_solves);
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
  const std::string path = "path: {q_init: [0, 0, 0, 0, 0.5, 0], tangent_factors: [1, 1]}\n";
  const std::string ball = "ball: {position: [2, 0, 0], velocity: [-3.15, 0, 2.86]}\n";
  const std::string base = path + ball;
  const std::string loop = "loop: {}\n";
  expectRefused(base + loop + "problem: {Nn: 15}\n", "problem.Nn: unknown key");
  expectRefused(base + loop + "problem: {N: 2}\n", "num_points");
  expectRefused(base + "problem: {}\nloop: {sample_time: -0.004}\n", "sample_time");
  expectRefused(base + loop + "problem: {objective: fastest}\n", "objective");
  expectRefused(base + loop + "problem: {friction: dry}\n", "problem.friction");
  expectRefused(base + "problem: {}\nloop: {plant: {mass_scale: 0}}\n", "mass_scale");
  expectRefused(base + loop + "problem: {}\nsolver: simplex\n", "simplex");
  expectRefused(base + loop + "problem: {torque_limits: holding}\n", "problem.torque_limits: simulate");
  expectRefused(base + loop + "problem: {t_catch: 0.5}\n", "problem.t_catch: simulate");
  expectRefused(base + "problem: {}\n", "loop: missing section (needed by simulate");
  expectRefused("path: {q_init: [0, 0, 0], tangent_factors: [1, 1]}\n" + ball + loop + "problem: {}\n", "q_init");
  expectRefused(path + "ball: {position: [2, 0], velocity: [-3.15, 0, 2.86]}\n" + loop + "problem: {}\n", "position");
}

TEST(ClosedLoop, AThrowOutOfReachIsAResultNotAnError) {
  // A ball thrown away from the robot is never within reach: well-formed
  // input whose answer is "not caught", with the reason (docs/cli.md, exit 0).
  const CatchSimulationConfig config = parseCatchSimulationConfig(
      "path: {q_init: [0, 0, 0, 0, 0.5, 0], tangent_factors: [1, 1]}\n"
      "ball: {position: [2, 0, 0], velocity: [3.15, 0, 2.86]}\nloop: {}\nproblem: {}\n",
      "far.yaml");
  const ClosedLoopResult result = simulateCatch(config);
  EXPECT_FALSE(result.summary.caught);
  EXPECT_EQ(result.summary.solves, 0);
  EXPECT_NE(result.summary.message.find("the ball cannot be caught"), std::string::npos) << result.summary.message;
}

}  // namespace
}  // namespace catchopt
