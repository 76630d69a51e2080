// reduced, conic, ipm and Ipopt on the same instances in one run: the energy-optimal
// (and time-optimal) reference problem, cold and warm-started on the
// shifted grid of the next sample (solveBenchmark), the solve alone (the path-dynamics
// coefficients are built outside the timed region; the figure the CLI
// reports as solve_ms), through each backend's session. Two problems: the
// default one (speed limits, safe scheme; viscous friction's first convex
// step) and the report's torque-only midpoint problem. The iteration counts
// are counters; the N sweep (5 .. 1000) shows the cost per N.
//   bench_conic --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/solvers/solver_session.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt {
namespace {

enum class Kind { kDefault, kTorqueOnlyMidpoint };

PathParameterSettings settingsOf(Kind kind, double s_begin, double b_init) {
  PathParameterSettings settings;
  if (kind == Kind::kTorqueOnlyMidpoint) {
    settings = testing::torqueOnlySettings();
    settings.discretization = Discretization::kMidpoint;
  }
  settings.s_begin = s_begin;
  settings.b_init = b_init;
  return settings;
}

// CPU time of this thread [s]: the machine is shared, so wall time of one
// solve says more about the load than about the solver.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Times session->solve() alone (manual time: thread CPU time) on the next
// sample's problem (the grid shifted by a tenth of an interval, b_init from
// the profile), cold, or warm as in the closed loop: the session has just
// solved the previous sample's problem (untimed, cold) and is given that
// optimum's profile, so that the warm start carries what one step leaves.
// A cold conic solve is the one-off solve's (Solver::solve, the CLI's
// solve_ms: a view without spare row slots) unless loop_session: the
// session as the closed loop prepares it (spare_rows at its default).
void solveBenchmark(benchmark::State& state, const char* backend, PathObjective objective, Kind kind, bool warm,
                    bool loop_session = false) {
  const int N = static_cast<int>(state.range(0));
  const PathParameterData first = testing::referenceData(objective, N, settingsOf(kind, 0.0, 0.0));
  auto problem = makePathParameterProblem(first, {objective});
  auto solver = makeSolver(backend);
  if (!warm && !loop_session && std::string(backend) == "conic") solver->setOption("spare_rows", "0");
  auto session = solver->prepare(*problem);
  const SolveResult start = session->solve();
  if (!start.isOptimal()) {
    state.SkipWithError(("not optimal: " + start.message).c_str());
    return;
  }
  Eigen::VectorXd a, b;
  problem->unpack(start.x, a, b);
  const double shift = 0.1 / (N - 1);
  const PathParameterData next =
      testing::referenceData(objective, N, settingsOf(kind, shift, 0.9 * b[0] + 0.1 * b[1]));
  int iterations = 0;
  for (auto _ : state) {
    if (warm) {
      problem->update(first);
      session->clearWarmStart();
      if (!session->solve().isOptimal()) state.SkipWithError("previous sample not optimal");
      problem->update(next);
      session->setWarmStart(start);
    } else {
      problem->update(next);
      session->clearWarmStart();
    }
    const double begin = threadCpuSeconds();
    const SolveResult& result = session->solve();
    state.SetIterationTime(threadCpuSeconds() - begin);
    iterations = result.iterations;
    if (!result.isOptimal()) state.SkipWithError(("not optimal: " + result.message).c_str());
  }
  state.counters["iterations"] = iterations;
}

#define CATCHOPT_BACKEND_BENCHMARKS(Name, backend)                                                                   \
  void BM_##Name##_EnergyCold(benchmark::State& s) { solveBenchmark(s, backend, PathObjective::kEnergy, Kind::kDefault, false); } \
  void BM_##Name##_EnergyWarm(benchmark::State& s) { solveBenchmark(s, backend, PathObjective::kEnergy, Kind::kDefault, true); }  \
  void BM_##Name##_EnergyTorqueOnlyMidpointCold(benchmark::State& s) {                                              \
    solveBenchmark(s, backend, PathObjective::kEnergy, Kind::kTorqueOnlyMidpoint, false);                           \
  }                                                                                                                  \
  void BM_##Name##_EnergyTorqueOnlyMidpointWarm(benchmark::State& s) {                                              \
    solveBenchmark(s, backend, PathObjective::kEnergy, Kind::kTorqueOnlyMidpoint, true);                            \
  }                                                                                                                  \
  void BM_##Name##_TimeCold(benchmark::State& s) { solveBenchmark(s, backend, PathObjective::kTime, Kind::kDefault, false); }

CATCHOPT_BACKEND_BENCHMARKS(Reduced, "reduced")
CATCHOPT_BACKEND_BENCHMARKS(Conic, "conic")
CATCHOPT_BACKEND_BENCHMARKS(Ipm, "ipm")
CATCHOPT_BACKEND_BENCHMARKS(Ipopt, "ipopt")

#define CATCHOPT_AT_50 ->Arg(50)->UseManualTime()->Unit(benchmark::kMillisecond)
#define CATCHOPT_REGISTER(Name)                                      \
  BENCHMARK(BM_##Name##_EnergyCold) CATCHOPT_AT_50;                  \
  BENCHMARK(BM_##Name##_EnergyWarm) CATCHOPT_AT_50;                  \
  BENCHMARK(BM_##Name##_EnergyTorqueOnlyMidpointCold) CATCHOPT_AT_50; \
  BENCHMARK(BM_##Name##_EnergyTorqueOnlyMidpointWarm) CATCHOPT_AT_50; \
  BENCHMARK(BM_##Name##_TimeCold) CATCHOPT_AT_50;
CATCHOPT_REGISTER(Reduced)
CATCHOPT_REGISTER(Conic)
// The closed loop's first solve: cold, in a session with spare row slots.
void BM_Conic_EnergyColdLoopSession(benchmark::State& s) {
  solveBenchmark(s, "conic", PathObjective::kEnergy, Kind::kDefault, false, true);
}
BENCHMARK(BM_Conic_EnergyColdLoopSession) CATCHOPT_AT_50;
CATCHOPT_REGISTER(Ipm)
CATCHOPT_REGISTER(Ipopt)

// Cost against N: the reduced and conic backends' cold energy solves, N = 5
// .. 1000 (N = 1000 against N = 50 is the linearity ratio), ipm beside them.
BENCHMARK(BM_Reduced_EnergyCold)->Arg(5)->Arg(15)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reduced_EnergyTorqueOnlyMidpointCold)
    ->Arg(5)->Arg(15)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Conic_EnergyCold)->Arg(5)->Arg(15)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Conic_EnergyTorqueOnlyMidpointCold)
    ->Arg(5)->Arg(15)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ipm_EnergyTorqueOnlyMidpointCold)->Arg(200)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catchopt
