// Exact derivatives of every path-parameter problem (objective x device x
// layout, with and without T_catch, velocity and acceleration limits) against
// central finite differences at random interior points.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <memory>
#include <span>
#include <tuple>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/test_support/finite_differences.hpp"
#include "catchopt/test_support/synthetic_data.hpp"

namespace catchopt {
namespace {

using Case = std::tuple<PathObjective, SqrtDevice, bool /*eliminate*/, bool /*t_catch*/, bool /*limits*/>;

using testing::centralDifferenceJacobian;
using testing::denseFromTriplets;

class DerivativeTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const auto [objective, device, eliminate, t_catch, limits] = GetParam();
    data_ = testing::randomData(3, 7, 11);
    data_.b_init = 0.8;
    data_.b_end = 0.0;
    if (t_catch) data_.t_catch = 1.5;
    if (limits) {
      testing::setVelocityLimits(data_, Eigen::Vector3d(3.0, 4.0, 5.0));
      data_.acceleration_limit = Eigen::Vector3d(10.0, 12.0, 14.0);
    }
    PathProblemOptions options;
    options.device = device;
    options.floor_epsilon = 1e-3;
    options.eliminate_acceleration = eliminate;
    problem_ = makePathParameterProblem(data_, {objective, 0.7}, options);
  }

  // A random point strictly inside the domain (b, e > 0), ignoring bounds.
  Eigen::VectorXd randomPoint(unsigned seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.4, 1.6);
    const int N = data_.num_points;
    Eigen::VectorXd a(N - 1), b(N);
    for (int i = 0; i < N; ++i) b[i] = u(rng);
    for (int i = 0; i < N - 1; ++i) a[i] = u(rng) - 1.0;
    Eigen::VectorXd x = problem_->pack(a, b);
    for (int k = 0; k < x.size(); ++k) x[k] *= u(rng);  // e off sqrt(b), a off the dynamics
    return x;
  }

  PathParameterData data_;
  std::unique_ptr<PathParameterProblem> problem_;
};

TEST_P(DerivativeTest, GradientJacobianHessianAndResidualsMatchFiniteDifferences) {
  const NonlinearProgram& p = *problem_;
  const int n = p.numVariables(), m = p.numConstraints();
  const double h = 1e-6;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Eigen::VectorXd x = randomPoint(seed);
    std::mt19937 rng(seed + 100);
    std::normal_distribution<double> normal;
    Eigen::VectorXd lambda(m);
    for (int k = 0; k < m; ++k) lambda[k] = normal(rng);
    const double sigma = 0.8;

    Eigen::VectorXd grad(n);
    p.objectiveGradient(x, grad);
    Eigen::VectorXd jac_values(p.jacobianStructure().size());
    p.jacobianValues(x, jac_values);
    const Eigen::MatrixXd jac = denseFromTriplets(p.jacobianStructure(), jac_values, m, n, false);
    Eigen::VectorXd hess_values(p.hessianStructure().size());
    p.hessianValues(x, sigma, lambda, hess_values);
    const Eigen::MatrixXd hess = denseFromTriplets(p.hessianStructure(), hess_values, n, n, true);
    for (int k = 0; k < p.hessianStructure().size(); ++k) {
      ASSERT_GE(p.hessianStructure().rows[static_cast<std::size_t>(k)], p.hessianStructure().cols[static_cast<std::size_t>(k)]);
    }

    // Lagrangian gradient, for the Hessian check.
    auto lagrangianGradient = [&](const Eigen::VectorXd& y) {
      Eigen::VectorXd g(n), values(p.jacobianStructure().size());
      p.objectiveGradient(y, g);
      p.jacobianValues(y, values);
      return Eigen::VectorXd(sigma * g + denseFromTriplets(p.jacobianStructure(), values, m, n, false).transpose() * lambda);
    };
    Eigen::MatrixXd fd_jac(m, n), fd_hess(n, n);
    Eigen::VectorXd fd_grad(n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      fd_grad[k] = (p.objective(xp) - p.objective(xm)) / (2 * h);
      Eigen::VectorXd gp(m), gm(m);
      p.constraints(xp, gp);
      p.constraints(xm, gm);
      fd_jac.col(k) = (gp - gm) / (2 * h);
      fd_hess.col(k) = (lagrangianGradient(xp) - lagrangianGradient(xm)) / (2 * h);
    }
    EXPECT_LE((grad - fd_grad).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + grad.lpNorm<Eigen::Infinity>())) << p.name();
    EXPECT_LE((jac - fd_jac).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + jac.lpNorm<Eigen::Infinity>())) << p.name();
    EXPECT_LE((hess - fd_hess).lpNorm<Eigen::Infinity>(), 1e-5 * (1.0 + hess.lpNorm<Eigen::Infinity>())) << p.name();

    // Residual form: f = scale * 1/2 sum r^2 and dr/dx.
    ASSERT_EQ(p.objectiveKind(), ObjectiveKind::kLeastSquares);
    const int nr = p.numResiduals();
    Eigen::VectorXd r(nr);
    p.residuals(x, r);
    EXPECT_NEAR(p.residualScale() * 0.5 * r.squaredNorm(), p.objective(x), 1e-12 * (1.0 + std::abs(p.objective(x))));
    Eigen::VectorXd rj_values(p.residualJacobianStructure().size());
    p.residualJacobianValues(x, rj_values);
    const Eigen::MatrixXd rj = denseFromTriplets(p.residualJacobianStructure(), rj_values, nr, n, false);
    const Eigen::MatrixXd fd_rj = centralDifferenceJacobian(
        [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) { p.residuals(at, out); }, x, nr, h);
    EXPECT_LE((rj - fd_rj).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + rj.lpNorm<Eigen::Infinity>())) << p.name();
  }
}

TEST_P(DerivativeTest, LinearRowsAreAffine) {
  // Rows declared linear must have a constant Jacobian.
  const NonlinearProgram& p = *problem_;
  const std::vector<bool> linear = p.linearConstraints();
  Eigen::VectorXd j1(p.jacobianStructure().size()), j2(p.jacobianStructure().size());
  p.jacobianValues(randomPoint(5), j1);
  p.jacobianValues(randomPoint(6), j2);
  for (int k = 0; k < p.jacobianStructure().size(); ++k) {
    if (linear[static_cast<std::size_t>(p.jacobianStructure().rows[static_cast<std::size_t>(k)])]) {
      EXPECT_EQ(j1[k], j2[k]);
    }
  }
}

// A linear kind of the test's own, two-sided, with every coefficient in use.
class SkewRowConstraint final : public PathConstraint {
 public:
  std::string_view name() const override { return "skew_row"; }
  int rowsPerInterval(const PathParameterData& /*data*/) const override { return 2; }
  void intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const override {
    for (int r = 0; r < 2; ++r) {
      IntervalRow& row = rows[static_cast<std::size_t>(r)];
      row.a = 0.3 + r + 0.1 * i;
      row.b0 = -0.7 + data.ds;
      row.b1 = 1.1 - 0.2 * r;
      row.offset = 0.05 * i;
      row.lower = -2.0 - r;
      row.upper = 3.0;
    }
  }
};

// The NLP's path rows are the constraint objects' canonical rows, kind by
// kind and interval by interval, in both layouts; their Jacobian is exact.
TEST(ConstraintObjects, NlpRowsAreTheCanonicalRowsOfEveryKind) {
  PathParameterData data = testing::randomData(3, 7, 12);
  data.b_init = 0.8;
  data.t_catch = 1.5;
  testing::setVelocityLimits(data, Eigen::Vector3d(3.0, 4.0, 5.0));
  data.acceleration_limit = Eigen::Vector3d(10.0, 12.0, 14.0);
  PathConstraintSet set = defaultPathConstraints();
  set.push_back(std::make_shared<SkewRowConstraint>());
  const int K = data.numIntervals();
  for (bool eliminate : {false, true}) {
    PathProblemOptions options;
    options.eliminate_acceleration = eliminate;
    const auto problem = makePathParameterProblem(data, {PathObjective::kEnergy}, set, options);
    const int n = problem->numVariables(), m = problem->numConstraints();
    Eigen::VectorXd a(K), b(K + 1);
    for (int i = 0; i <= K; ++i) b[i] = 0.5 + 0.1 * i;
    for (int i = 0; i < K; ++i) a[i] = eliminate ? (b[i + 1] - b[i]) / (2.0 * data.ds) : 0.3 - 0.05 * i;
    const Eigen::VectorXd x = problem->pack(a, b);
    Eigen::VectorXd g(m), lower(m), upper(m);
    problem->constraints(x, g);
    problem->constraintBounds(lower, upper);
    int row = eliminate ? 0 : K;  // the dynamics rows come first
    std::vector<IntervalRow> rows(8);
    for (const auto& constraint : set) {
      const int count = constraint->rowsPerInterval(data);
      for (int i = 0; i < K; ++i) {
        constraint->intervalRows(data, i, std::span<IntervalRow>(rows.data(), static_cast<std::size_t>(count)));
        for (int r = 0; r < count; ++r, ++row) {
          const IntervalRow& c = rows[static_cast<std::size_t>(r)];
          EXPECT_NEAR(g[row], c.a * a[i] + c.b0 * b[i] + c.b1 * b[i + 1] + c.offset, 1e-12) << constraint->name();
          EXPECT_EQ(lower[row], c.lower);
          EXPECT_EQ(upper[row], c.upper);
        }
      }
    }
    EXPECT_EQ(row + (K + 1 - 2) + 1, m);  // then the speed rows (free b_1..b_{N-2}) and the time row
    Eigen::VectorXd values(problem->jacobianStructure().size());
    problem->jacobianValues(x, values);
    const Eigen::MatrixXd jac = denseFromTriplets(problem->jacobianStructure(), values, m, n, false);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd xp = x, xm = x, gp(m), gm(m);
      xp[k] += 1e-6;
      xm[k] -= 1e-6;
      problem->constraints(xp, gp);
      problem->constraints(xm, gm);
      EXPECT_LE((jac.col(k) - (gp - gm) / 2e-6).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + jac.lpNorm<Eigen::Infinity>()));
    }
  }
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  const auto [objective, device, eliminate, t_catch, limits] = info.param;
  std::string name = std::string(toString(objective)) + "_" + std::string(toString(device)) +
                     (eliminate ? "_eliminated" : "") + (t_catch ? "_tcatch" : "") + (limits ? "_limits" : "");
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllProblems, DerivativeTest,
                         ::testing::Combine(::testing::Values(PathObjective::kTime, PathObjective::kEnergy,
                                                              PathObjective::kTimeEnergy),
                                            ::testing::Values(SqrtDevice::kSpeedVariables, SqrtDevice::kFloor),
                                            ::testing::Bool(), ::testing::Bool(), ::testing::Bool()),
                         caseName);

}  // namespace
}  // namespace catchopt
