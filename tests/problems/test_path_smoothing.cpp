// The path-smoothing problem: derivatives against finite differences, the
// cost's split, and solves with the built backends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_smoothing.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {
namespace {

/// Central differences of a vector function f(x, out) of dim rows: column j
/// is (f(x + h e_j) - f(x - h e_j)) / (2 h).
template <typename Function>
Eigen::MatrixXd centralDifferences(const Function& f, const Eigen::VectorXd& x, Eigen::Index rows, double h) {
  Eigen::MatrixXd numeric(rows, x.size());
  Eigen::VectorXd plus(rows), minus(rows);
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd a = x, b = x;
    a(j) += h;
    b(j) -= h;
    f(a, plus);
    f(b, minus);
    numeric.col(j) = (plus - minus) / (2 * h);
  }
  return numeric;
}

class PathSmoothingTest : public ::testing::Test {
 protected:
  PathSmoothingTest() : model(loadUrdf(defaultRobotPath())), data(model), q_init(6), q_catch(6) {
    q_init << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    q_catch << 0.5, 0.8, -0.6, 0.3, 0.9, -0.4;
  }
  Eigen::VectorXd perturbedStart(const PathSmoothingProblem& problem, std::uint64_t seed) {
    Eigen::VectorXd x(problem.numVariables());
    problem.startingPoint(x);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> unit(-0.2, 0.2);
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) += unit(random);
    return x;
  }
  Model model;
  Data data;
  Eigen::VectorXd q_init, q_catch;
};

TEST_F(PathSmoothingTest, GravityJacobianMatchesFiniteDifferencesAndIsSymmetric) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.5, 1.5);
  Eigen::MatrixXd jacobian(6, 6);
  auto gravity = [&](const Eigen::VectorXd& q, Eigen::VectorXd& g) {
    computeGravity(model, data, q);
    g = data.g;
  };
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q(j) = unit(random);
    computeGravityJacobian(model, data, q, jacobian);
    const Eigen::MatrixXd numeric = centralDifferences(gravity, q, 6, 1e-6);
    EXPECT_LT((jacobian - numeric).norm(), 1e-7 * std::max(1.0, numeric.norm()));
    // dG/dq is the Hessian of the potential energy.
    EXPECT_LT((jacobian - jacobian.transpose()).norm(), 1e-12 * std::max(1.0, jacobian.norm()));
  }
}

TEST_F(PathSmoothingTest, DerivativesMatchFiniteDifferences) {
  PathSmoothingSettings settings;
  settings.num_points = 6;
  settings.weight_gravity = 0.3;
  settings.weight_velocity = 2.0;
  settings.weight_acceleration = 0.05;
  const PathSmoothingProblem problem(model, q_init, q_catch, settings);
  const int n = problem.numVariables();
  const Eigen::VectorXd x = perturbedStart(problem, 3);
  const double h = 1e-6;

  // Residual Jacobian.
  const auto& structure = problem.residualJacobianStructure();
  Eigen::VectorXd values(structure.size());
  problem.residualJacobianValues(x, values);
  Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(problem.numResiduals(), n);
  for (int e = 0; e < structure.size(); ++e) analytic(structure.rows[e], structure.cols[e]) += values(e);
  const Eigen::MatrixXd numeric = centralDifferences(
      [&](const Eigen::VectorXd& at, Eigen::VectorXd& r) { problem.residuals(at, r); }, x, problem.numResiduals(), h);
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, numeric.cwiseAbs().maxCoeff()));

  // Gradient.
  Eigen::VectorXd gradient(n);
  problem.objectiveGradient(x, gradient);
  const Eigen::VectorXd numeric_gradient =
      centralDifferences([&](const Eigen::VectorXd& at, Eigen::VectorXd& f) { f(0) = problem.objective(at); }, x, 1, h)
          .transpose();
  EXPECT_LT((gradient - numeric_gradient).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, gradient.cwiseAbs().maxCoeff()));

  // Hessian of the Lagrangian (no constraints) by differences of the gradient.
  const auto& hessian_structure = problem.hessianStructure();
  Eigen::VectorXd hessian_values(hessian_structure.size());
  const double factor = 0.7;
  problem.hessianValues(x, factor, Eigen::VectorXd(), hessian_values);
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < hessian_structure.size(); ++e) {
    ASSERT_GE(hessian_structure.rows[e], hessian_structure.cols[e]);
    hessian(hessian_structure.rows[e], hessian_structure.cols[e]) += hessian_values(e);
  }
  hessian = hessian.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd numeric_hessian =
      factor * centralDifferences([&](const Eigen::VectorXd& at, Eigen::VectorXd& g) { problem.objectiveGradient(at, g); },
                                  x, n, h);
  EXPECT_LT((hessian - numeric_hessian).cwiseAbs().maxCoeff(),
            1e-5 * std::max(1.0, numeric_hessian.cwiseAbs().maxCoeff()));

  // Objective is the documented weighted sum of the terms, and 1/2 |r|^2.
  const PathSmoothingCost cost = problem.cost(x);
  EXPECT_NEAR(problem.objective(x), cost.total, 1e-12 * cost.total);
}

TEST_F(PathSmoothingTest, BadInput) {
  PathSmoothingSettings settings;
  settings.num_points = 2;
  EXPECT_THROW(PathSmoothingProblem(model, q_init, q_catch, settings), InputError);
  settings.num_points = 10;
  settings.weight_gravity = std::nan("");
  EXPECT_THROW(PathSmoothingProblem(model, q_init, q_catch, settings), InputError);
  Eigen::VectorXd outside = q_catch;
  outside(2) = 3.0;  // joint 3 upper limit is 1.22 rad
  EXPECT_THROW(PathSmoothingProblem(model, q_init, outside, {}), InputError);
  EXPECT_THROW(PathSmoothingProblem(model, q_init, Eigen::VectorXd::Zero(5), {}), InputError);
}

bool hasSolver(const std::string& name) {
  const auto names = availableSolvers();
  return std::find(names.begin(), names.end(), name) != names.end();
}

struct Solved {
  SolveResult result;
  PathSmoothingCost cost;
};

Solved solveWith(const std::string& solver_name, const PathSmoothingProblem& problem) {
  auto solver = makeSolver(solver_name);
  if (solver_name == "ipopt") solver->setOption("print_level", "0");
  Solved solved{solver->solve(problem), {}};
  if (solved.result.hasSolution()) solved.cost = problem.cost(solved.result.x);
  return solved;
}

TEST_F(PathSmoothingTest, CeresLowersTheCostBelowTheCubicPath) {
  if (!hasSolver("ceres")) GTEST_SKIP() << "the Ceres backend is not built";
  PathSmoothingSettings settings;
  settings.num_points = 30;
  const PathSmoothingProblem problem(model, q_init, q_catch, settings);
  const Solved solved = solveWith("ceres", problem);
  ASSERT_TRUE(solved.result.isOptimal()) << solved.result.message;
  // Rest-to-rest cubic and straight line through the same end points.
  const CubicPath rest(q_init, q_catch, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  const CubicPath line(q_init, q_catch, q_catch - q_init, q_catch - q_init);
  EXPECT_LT(solved.cost.total, pathSmoothingCost(model, rest, settings).total);
  EXPECT_LT(solved.cost.total, pathSmoothingCost(model, line, settings).total);
  // Stationary: the projected gradient vanishes.
  Eigen::VectorXd gradient(problem.numVariables()), lower(problem.numVariables()), upper(problem.numVariables());
  problem.objectiveGradient(solved.result.x, gradient);
  problem.variableBounds(lower, upper);
  for (Eigen::Index i = 0; i < gradient.size(); ++i) {
    const double x = solved.result.x(i);
    if (x > lower(i) + 1e-8 && x < upper(i) - 1e-8) {
      EXPECT_LT(std::abs(gradient(i)), 1e-5);
    }
  }
  // The returned spline runs through the points with q(0), q(1) the ends.
  const SplinePath path = problem.toPath(solved.result.x);
  Eigen::VectorXd q(6), dq(6), ddq(6);
  path.evaluate(1.0, q, dq, ddq);
  EXPECT_LT((q - q_catch).norm(), 1e-12);
}

TEST_F(PathSmoothingTest, WeightsShapeThePathAsTheReportDescribes) {
  if (!hasSolver("ceres")) GTEST_SKIP() << "the Ceres backend is not built";
  PathSmoothingSettings smooth;
  smooth.num_points = 25;
  smooth.weight_gravity = 1e-3;
  smooth.weight_velocity = 10.0;
  smooth.weight_acceleration = 1e-2;
  PathSmoothingSettings gravity = smooth;
  gravity.weight_gravity = 1.0;
  gravity.weight_velocity = 1e-2;
  const PathSmoothingProblem smooth_problem(model, q_init, q_catch, smooth);
  const PathSmoothingProblem gravity_problem(model, q_init, q_catch, gravity);
  const Solved a = solveWith("ceres", smooth_problem);
  const Solved b = solveWith("ceres", gravity_problem);
  ASSERT_TRUE(a.result.isOptimal()) << a.result.message;
  ASSERT_TRUE(b.result.isOptimal()) << b.result.message;
  // Large w_g: lower gravity torques; large w_d: a shorter (smoother) path.
  EXPECT_LT(b.cost.gravity, a.cost.gravity);
  EXPECT_LT(a.cost.velocity, b.cost.velocity);
  // With large w_g the shoulder (joint 2, the one gravity acts on most)
  // deviates from its straight line towards upright (q2 = 0) more than the
  // wrist joints do: the wrist stays smooth.
  const Eigen::MatrixXd pa = smooth_problem.points(a.result.x);
  const Eigen::MatrixXd pb = gravity_problem.points(b.result.x);
  double shoulder_shift = 0.0, wrist_shift = 0.0;
  for (int k = 0; k < pa.rows(); ++k) {
    shoulder_shift = std::max(shoulder_shift, std::abs(pb(k, 1) - pa(k, 1)));
    wrist_shift = std::max(wrist_shift, std::abs(pb(k, 5) - pa(k, 5)));
  }
  EXPECT_GT(shoulder_shift, wrist_shift);
}

TEST_F(PathSmoothingTest, IpoptAndCeresAgree) {
  if (!hasSolver("ceres") || !hasSolver("ipopt")) GTEST_SKIP() << "needs the Ceres and Ipopt backends";
  PathSmoothingSettings settings;
  settings.num_points = 20;
  const PathSmoothingProblem problem(model, q_init, q_catch, settings);
  const Solved ceres = solveWith("ceres", problem);
  const Solved ipopt = solveWith("ipopt", problem);
  ASSERT_TRUE(ceres.result.isOptimal()) << ceres.result.message;
  ASSERT_TRUE(ipopt.result.isOptimal()) << ipopt.result.message;
  EXPECT_NEAR(ceres.cost.total, ipopt.cost.total, 1e-6 * ceres.cost.total);
}

}  // namespace
}  // namespace catchopt
