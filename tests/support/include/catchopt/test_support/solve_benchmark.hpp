#pragma once
// The timing loop the solver benchmarks share: one cold solve (skipped with
// an error if not optimal), then the timed re-solves, cold or warm-started
// from that optimum, with the iteration counts as counters. For benchmark
// programs only (it needs Google Benchmark).
#include <benchmark/benchmark.h>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::benchmarks {

inline void timeSolves(benchmark::State& state, Solver& solver, const NonlinearProgram& problem, bool warm) {
  const SolveResult cold = solver.solve(problem);
  if (!cold.isOptimal()) {
    state.SkipWithError(("not optimal: " + cold.message).c_str());
    return;
  }
  if (warm) solver.setWarmStart(cold);
  int iterations = 0;
  for (auto _ : state) {
    const SolveResult r = solver.solve(problem);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.objective_value);
  }
  state.counters["iterations"] = iterations;
  state.counters["cold_iterations"] = cold.iterations;
}

}  // namespace catchopt::benchmarks
