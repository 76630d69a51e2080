#pragma once
// LeastSquaresProgram: the base of a NonlinearProgram that is a bound-
// constrained sum of squares (no general constraints), such as the path
// smoothing and the path-parameter estimation problems. It answers the
// constraint part of the interface (none) and declares the residual form;
// an implementation supplies the variables, bounds, objective, Hessian and
// residuals.

#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt {

class LeastSquaresProgram : public NonlinearProgram {
 public:
  int numConstraints() const override { return 0; }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {}
  void constraints(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  const SparsityPattern& jacobianStructure() const override { return no_jacobian_; }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  std::vector<bool> linearConstraints() const override { return {}; }
  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }

 private:
  SparsityPattern no_jacobian_;
};

}  // namespace catchopt
