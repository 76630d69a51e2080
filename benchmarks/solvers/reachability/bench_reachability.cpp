// Reachability analysis against Ipopt's time-optimal solve on the IRB 120
// reference problem (catchopt/test_support/irb120_reference.hpp), N = 15..200.
//
//   BM_Feasibility         sets K, R and the verdict, coefficients given
//   BM_TimeOptimal         + the greedy pass and certificate, coefficients given
//   BM_TimeOptimalWithCoefficients  + buildPathParameterData, i.e. from
//                          robot and path to answer, midpoint scheme: the
//                          fused recursion once at each of the 10 (N - 1) + 1
//                          dense samples, which hold the grid points and
//                          midpoints
//   ...ThreePass           the same with the former evaluation (3 inverse
//                          dynamics passes per point, on the midpoints, grid
//                          points and dense samples each): the baseline
//   ...Safe, ...SafeThreePass  the same in the safe scheme
//   BM_IpoptTimeOptimal    makePathParameterProblem + IpoptSolver::solve,
//                          coefficients given
//
// Run: bench_reachability --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace {

using catchopt::testing::Irb120Reference;

Irb120Reference& robot() {
  static Irb120Reference reference;
  return reference;
}

constexpr double kBInit = 1.0;

void gridSizes(benchmark::internal::Benchmark* bench) {
  for (const int n : {15, 25, 50, 100, 200}) bench->Arg(n);
  bench->Unit(benchmark::kMicrosecond);
}

// Times answer(data) on the reference data of state.range(0) points, the
// coefficients built once outside the loop.
template <typename Answer>
void timeOnReferenceData(benchmark::State& state, Answer answer) {
  const catchopt::PathParameterData data = robot().build(static_cast<int>(state.range(0)), kBInit);
  for (auto _ : state) benchmark::DoNotOptimize(answer(data));
}

void BM_Feasibility(benchmark::State& state) {
  timeOnReferenceData(state, [](const catchopt::PathParameterData& data) {
    return catchopt::analyzeReachability(data).feasible;
  });
}
BENCHMARK(BM_Feasibility)->Apply(gridSizes);

void BM_TimeOptimal(benchmark::State& state) {
  timeOnReferenceData(state, [](const catchopt::PathParameterData& data) {
    return catchopt::computeTimeOptimalProfile(data).duration;
  });
}
BENCHMARK(BM_TimeOptimal)->Apply(gridSizes);

// From robot and path to answer: the steps of buildPathParameterData (a
// fresh builder, its data copied out) and the time-optimal profile, on the
// report's torque-only problem (Coulomb friction) in either discretization,
// the coefficients evaluated by the fused recursion on the distinct points
// (buildPathParameterData's default) or by the former three passes on every
// point set (the baseline).
void timeOptimalWithCoefficients(benchmark::State& state, catchopt::Discretization discretization,
                                 catchopt::PathDynamicsEvaluation evaluation) {
  Irb120Reference& reference = robot();
  const catchopt::CubicPath path = reference.path();
  catchopt::PathParameterSettings settings;
  settings.num_points = static_cast<int>(state.range(0));
  settings.b_init = kBInit;
  settings.discretization = discretization;
  settings.velocity_limits = false;  // the report's torque-only problem
  settings.friction = catchopt::Friction::kCoulomb;  // the report's model
  for (auto _ : state) {
    catchopt::PathParameterBuilder builder(evaluation);
    const catchopt::PathParameterData data = builder.build(reference.model, reference.data, path, settings);
    catchopt::TimeOptimalProfile profile = catchopt::computeTimeOptimalProfile(data);
    benchmark::DoNotOptimize(profile.duration);
  }
}

void BM_TimeOptimalWithCoefficients(benchmark::State& state) {
  timeOptimalWithCoefficients(state, catchopt::Discretization::kMidpoint, catchopt::PathDynamicsEvaluation::kFused);
}
BENCHMARK(BM_TimeOptimalWithCoefficients)->Apply(gridSizes);

void BM_TimeOptimalWithCoefficientsThreePass(benchmark::State& state) {
  timeOptimalWithCoefficients(state, catchopt::Discretization::kMidpoint,
                              catchopt::PathDynamicsEvaluation::kThreePassEverySet);
}
BENCHMARK(BM_TimeOptimalWithCoefficientsThreePass)->Apply(gridSizes);

void BM_TimeOptimalWithCoefficientsSafe(benchmark::State& state) {
  timeOptimalWithCoefficients(state, catchopt::Discretization::kSafe, catchopt::PathDynamicsEvaluation::kFused);
}
BENCHMARK(BM_TimeOptimalWithCoefficientsSafe)->Apply(gridSizes);

void BM_TimeOptimalWithCoefficientsSafeThreePass(benchmark::State& state) {
  timeOptimalWithCoefficients(state, catchopt::Discretization::kSafe,
                              catchopt::PathDynamicsEvaluation::kThreePassEverySet);
}
BENCHMARK(BM_TimeOptimalWithCoefficientsSafeThreePass)->Apply(gridSizes);

void BM_IpoptTimeOptimal(benchmark::State& state) {
  timeOnReferenceData(state, [](const catchopt::PathParameterData& data) {
    const auto problem = catchopt::makePathParameterProblem(data, {catchopt::PathObjective::kTime});
    catchopt::IpoptSolver ipopt;
    const catchopt::SolveResult result = ipopt.solve(*problem);
    if (!result.isOptimal()) throw std::runtime_error("Ipopt failed on the reference problem: " + result.message);
    return result.objective_value;
  });
}
BENCHMARK(BM_IpoptTimeOptimal)->Apply(gridSizes);

}  // namespace
