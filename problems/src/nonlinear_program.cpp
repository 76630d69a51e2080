#include "catchopt/problems/nonlinear_program.hpp"

#include <stdexcept>

namespace catchopt {

namespace {
[[noreturn]] void noResidualForm(const NonlinearProgram& problem) {
  throw std::logic_error("problem '" + problem.name() + "' has no residual (least-squares) form");
}
}  // namespace

const std::string& NonlinearProgram::knownInfeasibility() const {
  static const std::string kNone;
  return kNone;
}

void NonlinearProgram::residuals(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const {
  noResidualForm(*this);
}

const SparsityPattern& NonlinearProgram::residualJacobianStructure() const { noResidualForm(*this); }

void NonlinearProgram::residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>&,
                                              Eigen::Ref<Eigen::VectorXd>) const {
  noResidualForm(*this);
}

}  // namespace catchopt
