#pragma once
// GeometricPath: the base class of every joint path q(s), s in [0, 1].
//
// Implementations live in core/include/catchopt/core/path/ (cubic, quartic,
// spline through a smoothed point path, ...). The path dynamics
// (path_dynamics.hpp) and the path-parameter problems read a path only
// through this interface.

#include <Eigen/Core>

namespace catchopt {

class GeometricPath {
 public:
  virtual ~GeometricPath() = default;

  /// Number of joints (dimension of q).
  virtual int dof() const = 0;

  /// q(s), q'(s) = dq/ds and q''(s) = d2q/ds2.
  /// s: in [0, 1] (a small tolerance is clamped); q, dq, ddq: dim dof(),
  /// already sized by the caller (no allocation). Throws std::invalid_argument
  /// on a wrong size or an s outside [0, 1].
  void evaluate(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                Eigen::Ref<Eigen::VectorXd> ddq) const;

 protected:
  /// Implementations compute here; sizes and s are already checked.
  virtual void evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                            Eigen::Ref<Eigen::VectorXd> ddq) const = 0;
};

}  // namespace catchopt
