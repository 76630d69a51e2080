// The cone algebra of the conic backend: Nesterov-Todd scaling identities,
// the Jordan product and its inverse, the step to the boundary.
#include <gtest/gtest.h>

#include <random>

#include "catchopt/solvers/conic_solver.hpp"
#include "conic_internal.hpp"

namespace catchopt::detail::conic {
namespace {

// R^2_+ x Q^3 x Q^5 with random interior points.
ConicProgram threeCones() {
  ConicProgram p;
  p.num_linear = 2;
  p.cone_dims = {3, 5};
  p.h.setZero(10);
  p.c.setZero(1);
  p.G.resize(10, 1);
  p.variable_stage = {0};
  return p;
}

Eigen::VectorXd interior(const ConeScaling& cones, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(cones.rows());
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
  for (int i = 0; i < cones.numLinear(); ++i) v[i] = std::abs(v[i]) + 0.1;
  for (int k = 0; k < cones.numCones(); ++k) {
    const int b = cones.coneBegin(k), q = cones.coneDim(k);
    v[b] = v.segment(b + 1, q - 1).norm() + 0.1 + std::abs(v[b]);
  }
  return v;
}

TEST(ConicCones, NesterovToddScalingMapsSAndZToOnePoint) {
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd s = interior(cones, rng), z = interior(cones, rng);
    Eigen::VectorXd lambda(10), winv_s(10), back(10), hinv_s(10);
    ASSERT_TRUE(cones.compute(s, z, lambda));
    cones.applyWinv(s, winv_s);
    EXPECT_LT((lambda - winv_s).norm(), 1e-12 * lambda.norm());  // W z = W^-T s
    cones.applyW(winv_s, back);
    EXPECT_LT((back - s).norm(), 1e-12 * s.norm());
    // H^-1 s = z, H = W^T W: W^-1 W^-1 s = W^-1 lambda = z.
    cones.applyWinv(winv_s, hinv_s);
    EXPECT_LT((hinv_s - z).norm(), 1e-10 * z.norm());
    // W^-1 on one cone's entries is the whole W^-1's block.
    for (int k = 0; k < cones.numCones(); ++k) {
      const int b = cones.coneBegin(k), q = cones.coneDim(k);
      Eigen::VectorXd block(q);
      cones.applyConeWinv(k, s.data() + b, block.data());
      EXPECT_LT((block - winv_s.segment(b, q)).norm(), 1e-14 * block.norm());
    }
  }
}

TEST(ConicCones, DivisionInvertsTheJordanProduct) {
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(5);
  const Eigen::VectorXd lambda = interior(cones, rng), r = interior(cones, rng);
  Eigen::VectorXd x(10), back(10);
  cones.divide(lambda, r, x);
  cones.product(lambda, x, back);
  EXPECT_LT((back - r).norm(), 1e-12 * r.norm());
}

TEST(ConicCones, StepToTheBoundaryLandsOnIt) {
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd u = interior(cones, rng);
    const Eigen::VectorXd du = -3.0 * interior(cones, rng) + Eigen::VectorXd::Random(10);
    const double alpha = cones.maxStep(u, du);
    ASSERT_TRUE(std::isfinite(alpha));
    EXPECT_TRUE(cones.contains(u + 0.999 * alpha * du, 0.0));
    EXPECT_FALSE(cones.contains(u + 1.001 * alpha * du, 0.0));
  }
}

}  // namespace
}  // namespace catchopt::detail::conic
namespace catchopt {
namespace {
ConicProgram handMade(int n, int l, std::vector<int> cones, std::vector<Eigen::Triplet<double>> g, Eigen::VectorXd h, Eigen::VectorXd c) {
  ConicProgram p;
  p.num_linear = l;
  p.cone_dims = std::move(cones);
  p.h = std::move(h);
  p.c = std::move(c);
  p.G.resize(p.h.size(), n);
  p.G.setFromTriplets(g.begin(), g.end());
  p.variable_stage.assign(static_cast<std::size_t>(n), 0);
  return p;
}
TEST(ConicTiny, KnownOptima) {
  {
    const ConicProgram p = handMade(1, 1, {}, {{0, 0, -1.0}}, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Ones(1));
    ConicInteriorPoint m;
    const ConicSolution& s = m.solve(p);
    EXPECT_EQ(s.status, ConicStatus::kOptimal);
    EXPECT_NEAR(s.x[0], 1.0, 1e-8);
  }
  {
    Eigen::VectorXd h(3);
    h << 0, 1, 1;
    const ConicProgram p = handMade(1, 0, {3}, {{0, 0, -1.0}}, h, Eigen::VectorXd::Ones(1));
    ConicInteriorPoint m;
    const ConicSolution& s = m.solve(p);
    EXPECT_EQ(s.status, ConicStatus::kOptimal) << s.iterations;
    EXPECT_NEAR(s.x[0], std::sqrt(2.0), 1e-8);
  }
  {
    // x = (t, u): u <= 2; (t + u, t - u, 2) in Q^3  <=>  t u >= 1.
    Eigen::VectorXd h(4), c(2);
    h << 2, 0, 0, 2;
    c << 1, 0;
    const ConicProgram p = handMade(2, 1, {3}, {{0, 1, 1.0}, {1, 0, -1.0}, {1, 1, -1.0}, {2, 0, -1.0}, {2, 1, 1.0}}, h, c);
    ConicInteriorPoint m;
    const ConicSolution& s = m.solve(p);
    EXPECT_EQ(s.status, ConicStatus::kOptimal) << s.iterations;
    EXPECT_NEAR(s.x[0], 0.5, 1e-8);
  }
}
}  // namespace
}  // namespace catchopt
