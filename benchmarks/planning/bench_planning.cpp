// Run on a Release build:
//   bench_planning --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>

#include "catchopt/control/ball_estimator.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/ball/catch_point.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_smoothing.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/test_support/irb120_robot.hpp"

namespace catchopt {
namespace {

BallTrajectory reportThrow() {
  BallState start;
  start.position = Eigen::Vector3d(2.0, 0.0, 0.0);
  start.velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);
  return BallTrajectory(start, BallParameters{});
}

const Model& robot() {
  static const Model model = loadUrdf(defaultRobotPath());
  return model;
}

// One camera frame folded in plus a fresh estimate (the 100 Hz update).
void BM_EstimatorUpdate(benchmark::State& state) {
  BallObservationGenerator camera(reportThrow());
  const auto observations = camera.until(0.3);
  BallTrajectoryEstimator estimator;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == observations.size()) {
      estimator.reset();
      k = 0;
    }
    estimator.addObservation(observations[k++]);
    benchmark::DoNotOptimize(estimator.estimate());
  }
}
BENCHMARK(BM_EstimatorUpdate);

void BM_CatchPoint(benchmark::State& state) {
  const BallTrajectory flight = reportThrow();
  Data data(robot());
  forwardKinematics(robot(), data, Eigen::VectorXd::Zero(6));
  const Eigen::Isometry3d flange = flangePlacement(robot(), data);
  const CatchPointOptions options = testing::irb120CatchPointOptions();
  for (auto _ : state) benchmark::DoNotOptimize(computeCatchPoint(flight, 0.0, flange, options));
}
BENCHMARK(BM_CatchPoint);

void BM_ClosedFormIk(benchmark::State& state) {
  const Irb120InverseKinematics ik(robot());
  Data data(robot());
  Eigen::VectorXd q(6);
  q << 0.3, 0.6, -0.4, 0.5, 0.7, 0.1;
  forwardKinematics(robot(), data, q);
  const Eigen::Isometry3d target = flangePlacement(robot(), data);
  for (auto _ : state) benchmark::DoNotOptimize(ik.solve(target, q));
}
BENCHMARK(BM_ClosedFormIk);

void BM_QuarticRegeneration(benchmark::State& state) {
  Eigen::VectorXd q_init = Eigen::VectorXd::Zero(6), q_catch(6), q_new(6);
  q_catch << 0.0, 1.0486, -0.1952, 0.0, -1.3381, 0.0;
  q_new << 0.05, 1.0, -0.15, 0.0, -1.3, 0.05;
  const CubicPath old_path(q_init, q_catch, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  const int samples = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(QuarticPath::regenerate(old_path, 0.3, q_new, samples));
}
BENCHMARK(BM_QuarticRegeneration)->Arg(50);

// The smoothing NLP from the straight line; counters record the solver's
// own time and status (1 = optimal) so a failure cannot hide in a median.
void BM_PathSmoothing(benchmark::State& state, const std::string& solver_name) {
  const auto names = availableSolvers();
  if (std::find(names.begin(), names.end(), solver_name) == names.end()) {
    state.SkipWithError("backend not built");
    return;
  }
  Eigen::VectorXd q_init = Eigen::VectorXd::Zero(6), q_catch(6);
  q_catch << 0.0, 1.0486, -0.1952, 0.0, -1.3381, 0.0;
  PathSmoothingSettings settings;
  settings.num_points = static_cast<int>(state.range(0));
  const PathSmoothingProblem problem(robot(), q_init, q_catch, settings);
  auto solver = makeSolver(solver_name);
  if (solver_name == "ipopt") solver->setOption("print_level", "0");
  double optimal = 0.0, iterations = 0.0, objective = 0.0;
  for (auto _ : state) {
    const SolveResult result = solver->solve(problem);
    optimal = result.isOptimal() ? 1.0 : 0.0;
    iterations = result.iterations;
    objective = result.objective_value;
  }
  state.counters["optimal"] = optimal;
  state.counters["iterations"] = iterations;
  state.counters["objective"] = objective;
  state.counters["variables"] = problem.numVariables();
}
BENCHMARK_CAPTURE(BM_PathSmoothing, ceres, std::string("ceres"))
    ->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PathSmoothing, ipopt, std::string("ipopt"))
    ->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catchopt
