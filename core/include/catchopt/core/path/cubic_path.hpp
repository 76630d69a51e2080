#pragma once
// CubicPath: a cubic Hermite polynomial per joint, the report's simplest path
// (its 4 conditions q(0), q(1), q'(0), q'(1)).

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

class CubicPath : public GeometricPath {
 public:
  /// q(0) = q_start, q(1) = q_end, q'(0) = dq_start, q'(1) = dq_end; all of
  /// one dim n >= 1 and finite, else throws InputError.
  CubicPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end, const Eigen::VectorXd& dq_start,
            const Eigen::VectorXd& dq_end);

  int dof() const override { return static_cast<int>(c0_.size()); }

 protected:
  void evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                    Eigen::Ref<Eigen::VectorXd> ddq) const override;

 private:
  // q(s) = c0 + c1 s + c2 s^2 + c3 s^3 (monomial form of the Hermite basis).
  Eigen::VectorXd c0_, c1_, c2_, c3_;
};

}  // namespace catchopt
