// Ipopt on the reference scenario (experiments/reference.yaml): problem
// construction apart from solving, cold time- and energy-optimal solves, and
// the warm-started re-solve of the 250 Hz loop (4 ms a step), at N = 15 .. 200.
//   bench_path_parameter --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "catchopt/test_support/reference_scenario.hpp"
#include "catchopt/test_support/solve_benchmark.hpp"

#include <memory>

#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

using benchmarks::reference;
using Reference = benchmarks::ReferenceScenario;

void BM_BuildPathCoefficients(benchmark::State& state) {
  Reference& ref = reference();
  const PathParameterSettings s = ref.settings(static_cast<int>(state.range(0)), PathObjective::kEnergy);
  for (auto _ : state) benchmark::DoNotOptimize(buildPathParameterData(ref.model, ref.data, *ref.path, s));
}

void BM_BuildProblem(benchmark::State& state) {
  Reference& ref = reference();
  const PathParameterData d =
      buildPathParameterData(ref.model, ref.data, *ref.path, ref.settings(static_cast<int>(state.range(0)), PathObjective::kEnergy));
  for (auto _ : state) benchmark::DoNotOptimize(makePathParameterProblem(d, {PathObjective::kEnergy}));
}

void solveBenchmark(benchmark::State& state, PathObjective objective, bool warm) {
  Reference& ref = reference();
  const PathParameterData d =
      buildPathParameterData(ref.model, ref.data, *ref.path, ref.settings(static_cast<int>(state.range(0)), objective));
  const auto problem = makePathParameterProblem(d, {objective});
  IpoptSolver solver;
  benchmarks::timeSolves(state, solver, *problem, warm);
}

void BM_SolveTime(benchmark::State& state) { solveBenchmark(state, PathObjective::kTime, false); }
void BM_SolveEnergy(benchmark::State& state) { solveBenchmark(state, PathObjective::kEnergy, false); }
void BM_ResolveEnergyWarm(benchmark::State& state) { solveBenchmark(state, PathObjective::kEnergy, true); }
void BM_ResolveTimeWarm(benchmark::State& state) { solveBenchmark(state, PathObjective::kTime, true); }

#define CATCHOPT_SIZES ->Arg(15)->Arg(30)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_BuildPathCoefficients) CATCHOPT_SIZES;
BENCHMARK(BM_BuildProblem) CATCHOPT_SIZES;
BENCHMARK(BM_SolveTime) CATCHOPT_SIZES;
BENCHMARK(BM_SolveEnergy) CATCHOPT_SIZES;
BENCHMARK(BM_ResolveTimeWarm) CATCHOPT_SIZES;
BENCHMARK(BM_ResolveEnergyWarm) CATCHOPT_SIZES;

}  // namespace
}  // namespace catchopt
