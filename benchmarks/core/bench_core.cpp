// Rigid-body and path dynamics of the IRB 120 (6 joints). The path
// coefficients' cost per point is quoted in RNEA calls: time per point of
// PathCoefficientsN50 (and of its three-pass baseline) over Rnea's, one run.
//   bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {
namespace {

// Loads the model once and draws a fixed random state in the joint limits.
class Irb120 : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    model = loadUrdf(defaultRobotPath());
    data = std::make_unique<Data>(model);
    std::mt19937 rng(42);
    q.resize(model.nq);
    qd.resize(model.nq);
    qdd.resize(model.nq);
    for (int i = 0; i < model.nq; ++i) {
      q[i] = std::uniform_real_distribution<double>(model.position_lower[i], model.position_upper[i])(rng);
      qd[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
      qdd[i] = std::uniform_real_distribution<double>(-10.0, 10.0)(rng);
    }
  }
  Model model;
  std::unique_ptr<Data> data;
  Eigen::VectorXd q, qd, qdd;
};

BENCHMARK_F(Irb120, Rnea)(benchmark::State& state) {
  for (auto _ : state) {
    rnea(model, *data, q, qd, qdd);
    benchmark::DoNotOptimize(data->tau.data());
  }
}

BENCHMARK_F(Irb120, MassMatrixCrba)(benchmark::State& state) {
  for (auto _ : state) {
    crba(model, *data, q);
    benchmark::DoNotOptimize(data->M.data());
  }
}

BENCHMARK_F(Irb120, CoriolisMatrix)(benchmark::State& state) {
  for (auto _ : state) {
    computeCoriolisMatrix(model, *data, q, qd);
    benchmark::DoNotOptimize(data->C.data());
  }
}

BENCHMARK_F(Irb120, ForwardDynamics)(benchmark::State& state) {
  for (auto _ : state) {
    forwardDynamics(model, *data, q, qd, qdd);
    benchmark::DoNotOptimize(data->qdd.data());
  }
}

// The path-dynamics coefficients at the 49 interval midpoints and the 50
// grid points of N = 50 on a CubicPath (99 points, items_per_second counts
// points): the fused recursion (computePathDynamics) against the three
// inverse-dynamics passes per point it replaces (computePathDynamicsThreePass).
// Time per point / Rnea is the cost in RNEA calls per point.
using PathDynamicsFunction = void (*)(const Model&, Data&, const GeometricPath&,
                                      const Eigen::Ref<const Eigen::VectorXd>&, PathDynamicsCoefficients&);

void timePathCoefficients(benchmark::State& state, const Model& model, Data& data, const Eigen::VectorXd& q,
                          PathDynamicsFunction coefficients) {
  const int N = 50;
  Eigen::VectorXd q_end = q;
  q_end.head(3) *= -0.5;
  const CubicPath path(q, q_end, Eigen::VectorXd::Zero(model.nq), Eigen::VectorXd::Zero(model.nq));
  const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(N, 0.0, 1.0);
  const Eigen::VectorXd midpoints = 0.5 * (grid.head(N - 1) + grid.tail(N - 1));
  PathDynamicsCoefficients at_grid, at_midpoints;
  for (auto _ : state) {
    coefficients(model, data, path, midpoints, at_midpoints);
    coefficients(model, data, path, grid, at_grid);
    benchmark::DoNotOptimize(at_grid.m.data());
    benchmark::DoNotOptimize(at_midpoints.m.data());
  }
  state.SetItemsProcessed(state.iterations() * (2 * N - 1));
}

BENCHMARK_F(Irb120, PathCoefficientsN50)(benchmark::State& state) {
  timePathCoefficients(state, model, *data, q, computePathDynamics);
}

BENCHMARK_F(Irb120, PathCoefficientsN50ThreePass)(benchmark::State& state) {
  timePathCoefficients(state, model, *data, q, computePathDynamicsThreePass);
}

}  // namespace
}  // namespace catchopt
