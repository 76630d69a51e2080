// One controller step of the closed loop on the report's catch (IRB 120,
// ball from (2, 0, 0) m at (-3.15, 0, 2.86) m/s): estimate s_now, build the
// shrinking-horizon problem on [s_now, 1], solve it warm-started from the
// previous step's solution shifted onto the new grid, interpolate the torque.
// The state lies on the previous solution's profile one sample (4 ms) later.
// BM_ClosedLoopRun runs the whole shipped closed loop
// (experiments/closed_loop.yaml) and reports the median, 99th percentile
// and largest CPU time of its solves: the figures to hold against Ts = 4 ms.
//
//   bench_control --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/test_support/irb120_robot.hpp"
#include "catchopt/control/path_estimator.hpp"
#include "catchopt/control/torque_interpolation.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {
namespace {

struct Scene {
  Model model = loadUrdf(defaultRobotPath());
  Data data{model};
  Eigen::VectorXd q_init = (Eigen::VectorXd(6) << 0.0, 0.0, 0.0, 0.0, 0.5, 0.0).finished();
  std::unique_ptr<CubicPath> path;
  double t_catch = 0.0;

  Scene() {
    const auto ik = makeInverseKinematics(model);
    BallState ball;
    ball.position = Eigen::Vector3d(2.0, 0.0, 0.0);
    ball.velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);
    const CatchPlan plan = planCatch(model, data, *ik, BallTrajectory(ball, BallParameters{}), 0.0, q_init,
                                     testing::irb120CatchPointOptions());
    const Eigen::VectorXd chord = plan.q_catch - q_init;
    path = std::make_unique<CubicPath>(q_init, plan.q_catch, chord, chord);
    t_catch = plan.point.t_catch;
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

const char* kBackends[] = {"ipopt", "nlopt", "ceres", "reachability", "ipm"};

PathParameterSettings settingsAt(int N, double s_now, double b_init, double remaining, PathObjective objective) {
  PathParameterSettings settings;
  settings.num_points = N;
  settings.s_begin = s_now;
  settings.b_init = b_init;
  settings.objective = objective;
  settings.discretization = Discretization::kMidpoint;  // the report's midpoint collocation
  settings.velocity_limits = false;  // the report's torque-only problem
  settings.friction = Friction::kCoulomb;  // the report's model
  if (objective != PathObjective::kTime) settings.t_catch = remaining;
  return settings;
}

// args: backend index, N.
void BM_ControllerStep(benchmark::State& state) {
  Scene& sc = scene();
  const std::string backend = kBackends[state.range(0)];
  const int N = static_cast<int>(state.range(1));
  const PathObjective objective = backend == "reachability" ? PathObjective::kTime : PathObjective::kEnergy;
  auto solver = makeSolver(backend);
  PathProblemOptions problem_options;

  // The previous step: the solution at s0 = 0.3 with the b of a cold solve at 0.
  const double s0 = 0.3, ts = 4e-3;
  auto data0 = buildPathParameterData(sc.model, sc.data, *sc.path, settingsAt(N, 0.0, 0.0, sc.t_catch, objective));
  auto problem0 = makePathParameterProblem(data0, {objective}, problem_options);
  SolveResult r0 = solver->solve(*problem0);
  if (!r0.isOptimal()) {
    state.SkipWithError(("initial solve: " + std::string(toString(r0.status)) + " " + r0.message).c_str());
    return;
  }
  Eigen::VectorXd a0, b0;
  problem0->unpack(r0.x, a0, b0);
  auto bAt = [&](double s) {
    const double x = s / data0.ds;
    const int i = std::min(static_cast<int>(x), N - 2);
    return b0[i] + (x - i) * (b0[i + 1] - b0[i]);
  };
  const double s_now = s0 + ts * std::sqrt(bAt(s0));
  Eigen::VectorXd q(6), dq(6), ddq(6);
  sc.path->evaluate(s_now, q, dq, ddq);
  const Eigen::VectorXd qd = dq * std::sqrt(bAt(s_now));
  const double elapsed = 0.15;

  int failures = 0;
  InterpolatedCommand command;
  for (auto _ : state) {
    const PathEstimate estimate = estimatePathParameter(*sc.path, q, dq, s0);
    const double speed = dq.dot(qd) / dq.squaredNorm();
    auto data = buildPathParameterData(sc.model, sc.data, *sc.path,
                                       settingsAt(N, estimate.s, speed * speed, sc.t_catch - elapsed, objective));
    auto problem = makePathParameterProblem(data, {objective}, problem_options);
    Eigen::VectorXd b(N), a(N - 1);
    for (int i = 0; i < N; ++i) b[i] = std::max(0.0, bAt(data.gridPoint(i)));
    b[0] = data.b_init;
    b[N - 1] = 0.0;
    for (int i = 0; i + 1 < N; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
    // As the loop does: the previous multipliers with the shifted profile
    // (used by the backends with a dual warm start).
    SolveResult warm = r0;
    warm.x = problem->pack(a, b);
    solver->setWarmStart(warm);
    SolveResult result = solver->solve(*problem, warm.x);
    verifyAndDowngrade(*problem, result);
    if (!result.isOptimal()) {
      ++failures;
      continue;
    }
    problem->unpack(result.x, a, b);
    interpolateTorque(sc.model, sc.data, *sc.path, {data.gridPoint(0), data.gridPoint(1), a[0], b[0], b[1]},
                      estimate.s, q, qd, ts, command);
    benchmark::DoNotOptimize(command.tau.data());
  }
  state.counters["failures"] = failures;
  state.SetLabel(backend + (objective == PathObjective::kTime ? "/time" : "/energy"));
}
BENCHMARK(BM_ControllerStep)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {15, 30, 50}})
    ->ArgNames({"backend", "N"})
    ->Unit(benchmark::kMillisecond);

// The estimator alone: the dedicated 1-D method against backends on the
// same least-squares NonlinearProgram.
void BM_EstimatorDedicated(benchmark::State& state) {
  Scene& sc = scene();
  Eigen::VectorXd q(6), dq(6), ddq(6);
  sc.path->evaluate(0.4213, q, dq, ddq);
  q.array() += 2e-3;
  for (auto _ : state) benchmark::DoNotOptimize(estimatePathParameter(*sc.path, q, dq, 0.41).s);
}
BENCHMARK(BM_EstimatorDedicated)->Unit(benchmark::kMicrosecond);

void BM_EstimatorBackend(benchmark::State& state) {
  Scene& sc = scene();
  const std::string backend = state.range(0) == 0 ? "ceres" : "nlopt";
  auto solver = makeSolver(backend);
  Eigen::VectorXd q(6), dq(6), ddq(6);
  sc.path->evaluate(0.4213, q, dq, ddq);
  q.array() += 2e-3;
  for (auto _ : state) {
    const PathEstimationProblem problem(*sc.path, q, dq, 0.41);
    benchmark::DoNotOptimize(solver->solve(problem).x.data());
  }
  state.SetLabel(backend);
}
BENCHMARK(BM_EstimatorBackend)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The whole shipped closed loop (energy-optimal, T <= T_catch, mismatched
// plant) per backend and N; counters: CPU time per solve over the run.
void BM_ClosedLoopRun(benchmark::State& state) {
  const char* backends[] = {"ipopt", "ceres", "ipm"};
  const std::string backend = backends[state.range(0)];
  CatchSimulationConfig config = loadCatchSimulationConfig(std::string(CATCHOPT_SOURCE_DIR) + "/experiments/closed_loop.yaml");
  config.loop.num_points = static_cast<int>(state.range(1));
  config.solver = backend;
  config.solver_options.clear();
  ClosedLoopSummary summary;
  for (auto _ : state) summary = simulateCatch(config).summary;
  state.counters["median_solve_cpu_ms"] = summary.median_solve_cpu_ms;
  state.counters["p99_solve_cpu_ms"] = summary.p99_solve_cpu_ms;
  state.counters["max_solve_cpu_ms"] = summary.max_solve_cpu_ms;
  state.counters["solves"] = summary.solves;
  state.counters["failed"] = summary.failed_solves;
  state.SetLabel(backend + (summary.caught ? "/caught" : "/missed"));
}
BENCHMARK(BM_ClosedLoopRun)
    ->ArgsProduct({{0, 1, 2}, {15, 30, 50}})
    ->ArgNames({"backend", "N"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace catchopt
