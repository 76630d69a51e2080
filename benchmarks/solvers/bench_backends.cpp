// Every backend side by side on the reference problems (IRB 120, straight
// joint-space line from q = 0 to (0.5, 0.6, -0.3, 0.3, -0.5, 0.2), rest to
// rest), time- and energy-optimal, N = 15 ... 200. One solve per iteration;
// counters: iterations (the backend's own count: Ipopt iterations, NLopt
// objective evaluations, Ceres LM steps summed over the outer loop),
// optimal (1 if the verified status is optimal), objective.
//
//   bench_backends --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// NLopt SLSQP works on dense m x n matrices (O(n^3) per iteration): a single
// solve exceeds 10 s from N = 50 on, so it runs at N = 15 and 30 only; MMA
// (on the eliminated, inequality-only layout) needs thousands of evaluations
// and runs at N = 15 only.

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "catchopt/test_support/reference_problems.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {
namespace {

const PathParameterData& cachedData(PathObjective objective, int num_points) {
  static std::map<std::pair<int, int>, PathParameterData> cache;
  const auto key = std::make_pair(static_cast<int>(objective), num_points);
  auto found = cache.find(key);
  if (found == cache.end()) found = cache.emplace(key, testing::referenceData(objective, num_points)).first;
  return found->second;
}

void solveReference(benchmark::State& state, const std::string& solver_name,
                    const std::vector<std::pair<std::string, std::string>>& options, bool eliminate,
                    PathObjective objective) {
  const int num_points = static_cast<int>(state.range(0));
  const PathParameterData& data = cachedData(objective, num_points);
  PathProblemOptions layout;
  layout.eliminate_acceleration = eliminate;
  const auto problem = makePathParameterProblem(data, {objective}, layout);
  std::unique_ptr<Solver> solver = makeSolver(solver_name);
  for (const auto& [key, value] : options) solver->setOption(key, value);
  SolveResult result;
  for (auto _ : state) {
    result = solver->solve(*problem);
    benchmark::DoNotOptimize(result.x.data());
  }
  verifyAndDowngrade(*problem, result);
  state.counters["iterations"] = result.iterations;
  state.counters["optimal"] = result.isOptimal() ? 1.0 : 0.0;
  state.counters["objective"] = result.objective_value;
}

void ipoptTime(benchmark::State& s) { solveReference(s, "ipopt", {}, false, PathObjective::kTime); }
void ipoptEnergy(benchmark::State& s) { solveReference(s, "ipopt", {}, false, PathObjective::kEnergy); }
void ceresTime(benchmark::State& s) { solveReference(s, "ceres", {}, false, PathObjective::kTime); }
void ceresEnergy(benchmark::State& s) { solveReference(s, "ceres", {}, false, PathObjective::kEnergy); }
void slsqpTime(benchmark::State& s) { solveReference(s, "nlopt", {{"algorithm", "slsqp"}}, false, PathObjective::kTime); }
void slsqpEnergy(benchmark::State& s) {
  solveReference(s, "nlopt", {{"algorithm", "slsqp"}}, false, PathObjective::kEnergy);
}
void mmaTime(benchmark::State& s) { solveReference(s, "nlopt", {{"algorithm", "mma"}}, true, PathObjective::kTime); }
void mmaEnergy(benchmark::State& s) { solveReference(s, "nlopt", {{"algorithm", "mma"}}, true, PathObjective::kEnergy); }

#define CATCHOPT_ALL_N(name) BENCHMARK(name)->Arg(15)->Arg(30)->Arg(50)->Arg(100)->Arg(200)->Iterations(1)->Unit(benchmark::kMillisecond)
#define CATCHOPT_SMALL_N(name) BENCHMARK(name)->Arg(15)->Arg(30)->Iterations(1)->Unit(benchmark::kMillisecond)

CATCHOPT_ALL_N(ipoptTime);
CATCHOPT_ALL_N(ipoptEnergy);
CATCHOPT_ALL_N(ceresTime);
CATCHOPT_ALL_N(ceresEnergy);
CATCHOPT_SMALL_N(slsqpTime);
CATCHOPT_SMALL_N(slsqpEnergy);
BENCHMARK(mmaTime)->Arg(15)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(mmaEnergy)->Arg(15)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catchopt
