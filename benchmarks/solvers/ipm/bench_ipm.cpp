// The ipm backend beside Ipopt on the reference scenario
// (experiments/reference.yaml): cold time- and energy-optimal solves and the
// warm-started re-solve of the 250 Hz loop (4 ms a step), N = 15 .. 200.
// Google Benchmark reports wall ("Time") and CPU time of each.
//   bench_ipm --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "catchopt/test_support/reference_scenario.hpp"
#include "catchopt/test_support/solve_benchmark.hpp"

#include <memory>

#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {
namespace {

using benchmarks::reference;
using Reference = benchmarks::ReferenceScenario;

template <typename SolverType>
void solveBenchmark(benchmark::State& state, PathObjective objective, bool warm) {
  const PathParameterData d = reference().problemData(static_cast<int>(state.range(0)), objective);
  const auto problem = makePathParameterProblem(d, {objective});
  SolverType solver;
  benchmarks::timeSolves(state, solver, *problem, warm);
}

void BM_IpmTimeCold(benchmark::State& s) { solveBenchmark<InteriorPointSolver>(s, PathObjective::kTime, false); }
void BM_IpmTimeWarm(benchmark::State& s) { solveBenchmark<InteriorPointSolver>(s, PathObjective::kTime, true); }
void BM_IpmEnergyCold(benchmark::State& s) { solveBenchmark<InteriorPointSolver>(s, PathObjective::kEnergy, false); }
void BM_IpmEnergyWarm(benchmark::State& s) { solveBenchmark<InteriorPointSolver>(s, PathObjective::kEnergy, true); }
void BM_IpoptTimeCold(benchmark::State& s) { solveBenchmark<IpoptSolver>(s, PathObjective::kTime, false); }
void BM_IpoptTimeWarm(benchmark::State& s) { solveBenchmark<IpoptSolver>(s, PathObjective::kTime, true); }
void BM_IpoptEnergyCold(benchmark::State& s) { solveBenchmark<IpoptSolver>(s, PathObjective::kEnergy, false); }
void BM_IpoptEnergyWarm(benchmark::State& s) { solveBenchmark<IpoptSolver>(s, PathObjective::kEnergy, true); }

#define CATCHOPT_SIZES ->Arg(15)->Arg(30)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_IpmTimeCold) CATCHOPT_SIZES;
BENCHMARK(BM_IpoptTimeCold) CATCHOPT_SIZES;
BENCHMARK(BM_IpmTimeWarm) CATCHOPT_SIZES;
BENCHMARK(BM_IpoptTimeWarm) CATCHOPT_SIZES;
BENCHMARK(BM_IpmEnergyCold) CATCHOPT_SIZES;
BENCHMARK(BM_IpoptEnergyCold) CATCHOPT_SIZES;
BENCHMARK(BM_IpmEnergyWarm) CATCHOPT_SIZES;
BENCHMARK(BM_IpoptEnergyWarm) CATCHOPT_SIZES;

}  // namespace
}  // namespace catchopt
