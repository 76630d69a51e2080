// The cone algebra of the conic backend: Nesterov-Todd scaling identities,
// the Jordan product and its inverse, the step to the boundary.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "catchopt/solvers/conic_solver.hpp"
#include "conic_internal.hpp"

namespace catchopt::detail::conic {
namespace {

// R^2_+ x Q^3 x Q^5 x Q^12 with random interior points: cones of the
// fixed-size kernels (3, 5) and one of the run-time kernel (12).
constexpr int kRows = 22;
ConicProgram threeCones() {
  ConicProgram p;
  p.num_linear = 2;
  p.cone_dims = {3, 5, 12};
  p.h.setZero(kRows);
  p.c.setZero(1);
  p.G.resize(kRows, 1);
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
    Eigen::VectorXd lambda(kRows), winv_s(kRows), back(kRows), hinv_s(kRows), hinv_direct(kRows);
    ASSERT_TRUE(cones.compute(s, z, lambda));
    cones.applyWinv(s, winv_s);
    EXPECT_LT((lambda - winv_s).norm(), 1e-12 * lambda.norm());  // W z = W^-T s
    cones.applyW(winv_s, back);
    EXPECT_LT((back - s).norm(), 1e-12 * s.norm());
    // H^-1 s = z, H = W^T W: W^-1 W^-1 s = W^-1 lambda = z.
    cones.applyWinv(winv_s, hinv_s);
    EXPECT_LT((hinv_s - z).norm(), 1e-10 * z.norm());
    cones.applyHinv(s, hinv_direct);
    EXPECT_EQ(hinv_direct, hinv_s);  // one pass, the same operations
    // W^-1 on one cone's entries by the run-time kernel is the whole W^-1's
    // block (fixed-size kernels for q = 3, 5) to the last bit.
    for (int k = 0; k < cones.numCones(); ++k) {
      const int b = cones.coneBegin(k), q = cones.coneDim(k);
      Eigen::VectorXd block(q);
      coneWinv<0>(cones.coneWbar(k), cones.coneEtaInv(k), q, s.data() + b, block.data());
      EXPECT_EQ(block, winv_s.segment(b, q)) << "cone " << k;
    }
  }
}

TEST(ConicCones, DivisionInvertsTheJordanProduct) {
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(5);
  const Eigen::VectorXd lambda = interior(cones, rng), r = interior(cones, rng);
  Eigen::VectorXd x(kRows), back(kRows);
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
    const Eigen::VectorXd du = -3.0 * interior(cones, rng) + Eigen::VectorXd::Random(kRows);
    const double alpha = cones.maxStep(u, du);
    ASSERT_TRUE(std::isfinite(alpha));
    EXPECT_TRUE(cones.contains(u + 0.999 * alpha * du, 0.0));
    EXPECT_FALSE(cones.contains(u + 1.001 * alpha * du, 0.0));
  }
}

TEST(ConicCones, StepOfTwoDirectionsIsTheLesserStepToTheBit) {
  // The iteration's step length reads both scaled directions in one pass;
  // it must be exactly the lesser of the two one-direction steps (min is
  // exact), whichever direction blocks and wherever.
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::VectorXd u = interior(cones, rng);
    const Eigen::VectorXd du = -3.0 * interior(cones, rng) + Eigen::VectorXd::Random(kRows);
    const Eigen::VectorXd dv = (trial % 2 == 0 ? -0.5 : -5.0) * interior(cones, rng) + Eigen::VectorXd::Random(kRows);
    const double one = cones.maxStep(u, du), other = cones.maxStep(u, dv);
    EXPECT_EQ(cones.maxStep(u, du, dv), std::min(one, other));
    EXPECT_EQ(cones.maxStep(u, dv, du), std::min(one, other));
  }
  const Eigen::VectorXd u = interior(cones, rng);
  EXPECT_EQ(cones.maxStep(u, u, u), std::numeric_limits<double>::infinity());  // never leaves the cone
}

TEST(ConicCones, FusedPassesAreTheirOneOperationPassesToTheBit) {
  // Each fused pass of the iteration replaces a sequence of one-operation
  // passes; it must give their numbers to the last bit (the orthant rows,
  // the fixed-size kernels of Q^3 and Q^5 and the run-time one of Q^12).
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd s = interior(cones, rng), z = interior(cones, rng);
    Eigen::VectorXd lambda(kRows);
    ASSERT_TRUE(cones.compute(s, z, lambda));
    const Eigen::VectorXd rc = Eigen::VectorXd::Random(kRows), r3 = Eigen::VectorXd::Random(kRows);
    const Eigen::VectorXd a = Eigen::VectorXd::Random(kRows), b = Eigen::VectorXd::Random(kRows);
    const double factor = 0.25 + 0.03 * trial, t = 1e-3 * (trial + 1);
    // newtonRhs: divide, applyW, factor r3 - (.), applyHinv.
    Eigen::VectorXd wds(kRows), rz(kRows), hinv(kRows), rz_passes(kRows), hinv_passes(kRows), wds_passes(kRows);
    cones.newtonRhs(lambda, rc, r3, factor, wds, rz, hinv);
    cones.divide(lambda, rc, wds_passes);
    cones.applyW(wds_passes, rz_passes);
    rz_passes = factor * r3 - rz_passes;
    cones.applyHinv(rz_passes, hinv_passes);
    EXPECT_EQ(wds, wds_passes);
    EXPECT_EQ(rz, rz_passes);
    EXPECT_EQ(hinv, hinv_passes);
    // applyWinvOfDifference: a - b, applyWinv (and in place on a).
    Eigen::VectorXd out(kRows), difference = a - b, out_passes(kRows);
    cones.applyWinvOfDifference(a, b, out);
    cones.applyWinv(difference, out_passes);
    EXPECT_EQ(out, out_passes);
    Eigen::VectorXd in_place = a;
    cones.applyWinvOfDifference(in_place, b, in_place);
    EXPECT_EQ(in_place, out_passes);
    // correctorTarget: -lambda o lambda - a o b + t e.
    Eigen::VectorXd squared(kRows), target(kRows), product(kRows), target_passes(kRows);
    cones.product(lambda, lambda, squared);
    cones.correctorTarget(squared, a, b, t, target);
    cones.product(a, b, product);
    target_passes = -squared - product;
    cones.addIdentity(t, target_passes);
    EXPECT_EQ(target, target_passes);
    // combineAndMaxStep: wdz = a + dtau b, wds -= wdz, maxStep(lambda, wds, wdz).
    const double dtau = trial % 2 == 0 ? 0.7 : -1.3;
    Eigen::VectorXd fused_s = -3.0 * interior(cones, rng), fused_z(kRows);
    Eigen::VectorXd passes_s = fused_s, passes_z = a + dtau * b;
    passes_s -= passes_z;
    const double step = cones.combineAndMaxStep(lambda, a, b, dtau, fused_s, fused_z);
    EXPECT_EQ(fused_s, passes_s);
    EXPECT_EQ(fused_z, passes_z);
    EXPECT_EQ(step, cones.maxStep(lambda, passes_s, passes_z));
  }
}

// ||u||_J = sqrt(u0^2 - ||u1||^2) of a cone, u_i of an orthant row.
double jNorm(const Eigen::VectorXd& u, int b, int q) {
  return q == 1 ? u[b] : std::sqrt(u[b] * u[b] - u.segment(b + 1, q - 1).squaredNorm());
}

TEST(ConicCones, LiftingMovesOnlyThePairsBelowThetaMuOntoIt) {
  ConeScaling cones;
  cones.setup(threeCones());
  std::mt19937 rng(5);
  // Blocks as (first row, rows): the two orthant rows, then the cones.
  std::vector<std::pair<int, int>> blocks = {{0, 1}, {1, 1}};
  for (int k = 0; k < cones.numCones(); ++k) blocks.emplace_back(cones.coneBegin(k), cones.coneDim(k));
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd s = interior(cones, rng), z = interior(cones, rng);
    // One orthant row and one cone pushed close to their boundary.
    s[trial % 2] *= 1e-6;
    const int near = cones.coneBegin(trial % 3);
    z[near] = z.segment(near + 1, cones.coneDim(trial % 3) - 1).norm() * (1.0 + 1e-9);
    const double theta = 0.05, mu = 0.5 * s.dot(z) / cones.degree();
    const Eigen::VectorXd s_before = s, z_before = z;
    int below = 0;
    for (const auto& [b, q] : blocks) below += jNorm(s, b, q) * jNorm(z, b, q) < theta * mu;
    ASSERT_GE(below, 2);
    EXPECT_EQ(cones.liftPairs(theta, mu, s, z), below);
    for (const auto& [b, q] : blocks) {
      const double before = jNorm(s_before, b, q) * jNorm(z_before, b, q);
      if (before >= theta * mu) {
        EXPECT_EQ(s.segment(b, q), s_before.segment(b, q));  // untouched, to the bit
        EXPECT_EQ(z.segment(b, q), z_before.segment(b, q));
      } else {
        EXPECT_NEAR(jNorm(s, b, q) * jNorm(z, b, q), theta * mu, 1e-6 * theta * mu);
        // One common factor: the same directions, larger.
        const double factor = s[b] / s_before[b];
        EXPECT_GT(factor, 1.0);
        EXPECT_TRUE(s.segment(b, q).isApprox(factor * s_before.segment(b, q), 1e-14));
        EXPECT_TRUE(z.segment(b, q).isApprox(factor * z_before.segment(b, q), 1e-14));
      }
    }
    EXPECT_TRUE(cones.contains(s, 0.0));
    EXPECT_TRUE(cones.contains(z, 0.0));
  }
  // theta 0 moves nothing.
  Eigen::VectorXd s = interior(cones, rng), z = interior(cones, rng);
  const Eigen::VectorXd s_before = s;
  EXPECT_EQ(cones.liftPairs(0.0, 1.0, s, z), 0);
  EXPECT_EQ(s, s_before);
}

// A program of n variables whose rows span `bandwidth` + 1 neighbours: one
// linear row per variable (x_i), one per window x_i .. x_i+p (longer than
// the padded rows of ConstraintMatrix for p >= 3), a Q^3 cone per pair.
ConicProgram bandedProgram(int n, int bandwidth, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> g;
  int row = 0;
  for (int i = 0; i < n; ++i) g.emplace_back(row++, i, 1.0 + 0.5 * u(rng));
  for (int i = 0; i + bandwidth < n; ++i, ++row) {
    for (int j = i; j <= i + bandwidth; ++j) g.emplace_back(row, j, u(rng));
  }
  ConicProgram p;
  p.num_linear = row;
  for (int i = 0; i + 1 < n; ++i) {
    g.emplace_back(row++, i, u(rng));
    g.emplace_back(row++, i, u(rng));
    g.emplace_back(row++, i + 1, u(rng));
    p.cone_dims.push_back(3);
  }
  p.h = Eigen::VectorXd::Zero(row);
  p.c = Eigen::VectorXd::Zero(n);
  p.G.resize(row, n);
  p.G.setFromTriplets(g.begin(), g.end());
  p.variable_stage.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p.variable_stage[static_cast<std::size_t>(i)] = i;
  return p;
}

TEST(ConicKkt, BandedSolveIsTheDenseSolveAtEveryBandwidth) {
  // Bandwidths with kernels of their own (1, 3, 8) and one read at run
  // time (11); n = 12 puts every column of the last two at a band's end.
  std::mt19937 rng(5);
  for (const int n : {12, 40}) {
    for (const int bandwidth : {1, 3, 8, 11}) {
      if (bandwidth >= n) continue;
      const ConicProgram p = bandedProgram(n, bandwidth, rng);
      ConeScaling cones;
      cones.setup(p);
      const Eigen::VectorXd s = interior(cones, rng), z = interior(cones, rng);
      Eigen::VectorXd lambda(p.numRows());
      ASSERT_TRUE(cones.compute(s, z, lambda));
      ConstraintMatrix g;
      g.setup(p);
      const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
      Eigen::VectorXd gx(p.numRows()), gtz(n);
      g.multiply(x, gx);
      EXPECT_LT((gx - p.G * x).norm(), 1e-14 * gx.norm()) << n << " " << bandwidth;
      g.multiplyTransposed(z, gtz);
      EXPECT_LT((gtz - p.G.transpose() * z).norm(), 1e-14 * gtz.norm());
      Eigen::VectorXd gtz_plus(n), gtz_passes = gtz;
      g.multiplyTransposedAdd(z, 0.5, x, gtz_plus);
      gtz_passes += 0.5 * x;
      EXPECT_EQ(gtz_plus, gtz_passes);  // the sum, then the term: the two passes to the bit
      BandedKkt kkt;
      kkt.setup(p, cones);
      EXPECT_EQ(kkt.bandwidth(), bandwidth);
      ASSERT_TRUE(kkt.factorize(p, cones, 1e-12));
      // M = G^T H^-1 G, column by column through H^-1 = W^-1 W^-1.
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd unit(n), column(p.numRows()), scaled(p.numRows());
      for (int j = 0; j < n; ++j) {
        unit = Eigen::VectorXd::Unit(n, j);
        g.multiply(unit, column);
        cones.applyHinv(column, scaled);
        M.col(j) = p.G.transpose() * scaled;
      }
      const Eigen::VectorXd r = Eigen::VectorXd::Random(n);
      Eigen::VectorXd dx(n);
      kkt.solve(g, cones, r, 2, dx);
      const Eigen::VectorXd dense = M.ldlt().solve(r);
      EXPECT_LT((dx - dense).norm(), 1e-9 * dense.norm()) << n << " " << bandwidth;
    }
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
