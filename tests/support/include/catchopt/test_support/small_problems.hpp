#pragma once
// Small NonlinearPrograms with known optima, shared by the backend tests
// (tests/solvers/nlopt, tests/solvers/ceres, tests/solvers/ipm, tests/solvers). Each states its problem,
// start point and optimum; derivatives are exact (checked against finite
// differences in test_small_problems.cpp).

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt::testing {

/// Base for small problems: sparse structures given as explicit triplets.
/// Name and sizes are given to the constructor.
class SmallProblem : public NonlinearProgram {
 public:
  std::string name() const override { return name_; }
  int numVariables() const override { return num_variables_; }
  int numConstraints() const override { return num_constraints_; }
  const SparsityPattern& jacobianStructure() const override { return jacobian_; }
  const SparsityPattern& hessianStructure() const override { return hessian_; }
  const SparsityPattern& residualJacobianStructure() const override { return residual_jacobian_; }

 protected:
  SmallProblem(std::string name, int num_variables, int num_constraints)
      : name_(std::move(name)), num_variables_(num_variables), num_constraints_(num_constraints) {}

  SparsityPattern jacobian_, hessian_, residual_jacobian_;

 private:
  std::string name_;
  int num_variables_;
  int num_constraints_;
};

/// Hock & Schittkowski problem 71 (Ipopt's examples/hs071_cpp):
///   min x1 x4 (x1 + x2 + x3) + x3
///   s.t. x1 x2 x3 x4 >= 25,  x1^2 + x2^2 + x3^2 + x4^2 = 40,  1 <= x <= 5,
/// start (1, 5, 5, 1); optimum f* = 17.0140173 at (1, 4.7430, 3.8211, 1.3794).
/// General objective (no residual form). Dense Jacobian, full Hessian.
class Hs071 : public SmallProblem {
 public:
  static constexpr double kOptimum = 17.014017289;
  Hs071() : SmallProblem("test/hs071", 4, 2) {
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 4; ++c) {
        jacobian_.rows.push_back(r);
        jacobian_.cols.push_back(c);
      }
    }
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c <= r; ++c) {
        hessian_.rows.push_back(r);
        hessian_.cols.push_back(c);
      }
    }
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setConstant(1.0);
    upper.setConstant(5.0);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << 25.0, 40.0;
    upper << kInfinity, 40.0;
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << 1.0, 5.0, 5.0, 1.0; }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g << x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1.0, x[0] * (x[0] + x[1] + x[2]);
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x[0] * x[1] * x[2] * x[3], x.squaredNorm();
  }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2], 2 * x[0], 2 * x[1], 2 * x[2],
        2 * x[3];
  }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double s, const Eigen::Ref<const Eigen::VectorXd>& l,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    // Lower triangle, row-major: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) .. (3,3).
    v[0] = s * 2 * x[3] + 2 * l[1];
    v[1] = s * x[3] + l[0] * x[2] * x[3];
    v[2] = 2 * l[1];
    v[3] = s * x[3] + l[0] * x[1] * x[3];
    v[4] = l[0] * x[0] * x[3];
    v[5] = 2 * l[1];
    v[6] = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    v[7] = s * x[0] + l[0] * x[0] * x[2];
    v[8] = s * x[0] + l[0] * x[0] * x[1];
    v[9] = 2 * l[1];
  }
};

/// A least-squares problem with a nonlinear inequality, a two-sided row, a
/// fixed variable and a variable outside every constraint:
///   min 1/2 [(x0 - 2)^2 + (x1 - 1)^2 + (x2 - 1)^2 + (x3 - 3)^2]
///   s.t. x0^2 + x1^2 <= 1,   -1 <= x0 - x1 <= 1,   x2 = 0.5 (bounds),
///        x3 <= 2.5 (bound),
/// start (0, 0, 0.5, 0). Optimum x = ((2, 1)/sqrt 5, 0.5, 2.5), the disc's
/// point nearest (2, 1); f* = 1/2 (sqrt 5 - 1)^2 + 1/8 + 1/8.
class DiscLeastSquares : public SmallProblem {
 public:
  static double optimum() { return 0.5 * std::pow(std::sqrt(5.0) - 1.0, 2) + 0.25; }
  static Eigen::Vector4d solution() { return {2.0 / std::sqrt(5.0), 1.0 / std::sqrt(5.0), 0.5, 2.5}; }
  DiscLeastSquares() : SmallProblem("test/disc_least_squares", 4, 2) {
    jacobian_.rows = {0, 0, 1, 1};
    jacobian_.cols = {0, 1, 0, 1};
    hessian_.rows = {0, 1, 2, 3};
    hessian_.cols = {0, 1, 2, 3};
    residual_jacobian_.rows = {0, 1, 2, 3};
    residual_jacobian_.cols = {0, 1, 2, 3};
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << -kInfinity, -kInfinity, 0.5, -kInfinity;
    upper << kInfinity, kInfinity, 0.5, 2.5;
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << -kInfinity, -1.0;
    upper << 1.0, 1.0;
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << 0.0, 0.0, 0.5, 0.0; }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    Eigen::Vector4d r;
    residuals(x, r);
    return 0.5 * r.squaredNorm();
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    residuals(x, g);
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x[0] * x[0] + x[1] * x[1], x[0] - x[1];
  }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << 2 * x[0], 2 * x[1], 1.0, -1.0;
  }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>&, double s, const Eigen::Ref<const Eigen::VectorXd>& l,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    v << s + 2 * l[0], s + 2 * l[0], s, s;
  }
  std::vector<bool> linearConstraints() const override { return {false, true}; }
  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }
  int numResiduals() const override { return 4; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override {
    r << x[0] - 2.0, x[1] - 1.0, x[2] - 1.0, x[3] - 3.0;
  }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setOnes();
  }
};

/// Projection onto the probability simplex, an equality-constrained least
/// squares problem with active bounds:
///   min 3/2 * 1/2 ||x - p||^2,  p = (1, 0.5, -0.5),  x0 + x1 + x2 = 1,  x >= 0,
/// start (1/3, 1/3, 1/3). Optimum x = (0.75, 0.25, 0) (shift tau = 0.25),
/// f* = 3/2 * 0.1875 (residualScale() = 1.5 exercises the scaling).
class SimplexProjection : public SmallProblem {
 public:
  static constexpr double kOptimum = 1.5 * 0.1875;
  SimplexProjection() : SmallProblem("test/simplex_projection", 3, 1) {
    jacobian_.rows = {0, 0, 0};
    jacobian_.cols = {0, 1, 2};
    hessian_.rows = {0, 1, 2};
    hessian_.cols = {0, 1, 2};
    residual_jacobian_.rows = {0, 1, 2};
    residual_jacobian_.cols = {0, 1, 2};
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setZero();
    upper.setConstant(kInfinity);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << 1.0;
    upper << 1.0;
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0.setConstant(1.0 / 3.0); }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return 1.5 * 0.5 * (x - target()).squaredNorm();
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = 1.5 * (x - target());
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x.sum();
  }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setOnes();
  }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>&, double s, const Eigen::Ref<const Eigen::VectorXd>&,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setConstant(1.5 * s);
  }
  std::vector<bool> linearConstraints() const override { return {true}; }
  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }
  double residualScale() const override { return 1.5; }
  int numResiduals() const override { return 3; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override {
    r = x - target();
  }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setOnes();
  }

 private:
  static Eigen::Vector3d target() { return {1.0, 0.5, -0.5}; }
};

/// An infeasible least-squares problem: the unit disc and the half plane
/// x0 + x1 >= 2 do not meet (max of x0 + x1 on the disc is sqrt 2):
///   min 1/2 (x0^2 + x1^2)  s.t.  x0^2 + x1^2 <= 1,  x0 + x1 >= 2.
class InfeasibleDisc : public SmallProblem {
 public:
  InfeasibleDisc() : SmallProblem("test/infeasible_disc", 2, 2) {
    jacobian_.rows = {0, 0, 1, 1};
    jacobian_.cols = {0, 1, 0, 1};
    hessian_.rows = {0, 1};
    hessian_.cols = {0, 1};
    residual_jacobian_.rows = {0, 1};
    residual_jacobian_.cols = {0, 1};
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setConstant(-kInfinity);
    upper.setConstant(kInfinity);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower << -kInfinity, 2.0;
    upper << 1.0, kInfinity;
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << 0.1, 0.2; }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override { return 0.5 * x.squaredNorm(); }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = x;
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << x.squaredNorm(), x.sum();
  }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    v << 2 * x[0], 2 * x[1], 1.0, 1.0;
  }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>&, double s, const Eigen::Ref<const Eigen::VectorXd>& l,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    v << s + 2 * l[0], s + 2 * l[0];
  }
  std::vector<bool> linearConstraints() const override { return {false, true}; }
  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }
  int numResiduals() const override { return 2; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override { r = x; }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setOnes();
  }
};

/// An objective that is NaN away from the start: a backend must stop with a
/// failure status, not crash or claim an optimum.
class NanObjective : public InfeasibleDisc {
 public:
  std::string name() const override { return "test/nan_objective"; }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return x[0] > 0.1 + 1e-12 || x[0] < 0.1 - 1e-12 ? std::numeric_limits<double>::quiet_NaN() : 0.5 * x.squaredNorm();
  }
};

}  // namespace catchopt::testing
