#pragma once
// Numerical inverse kinematics for any serial chain: damped least squares
// (Levenberg-Marquardt on the pose error; Wampler 1986, Buss 2004 sec. 6) on
// e = [p_target - p; log(R_target R^T)] with the geometric Jacobian,
// each step clamped to the joint limits, restarted from q_current and from
// seeded random configurations. Chosen over a Ceres solve because a 6-DOF
// DLS step is a 6 x 6 solve and the restart loop is simple to bound.

#include <cstdint>
#include <string>

#include "catchopt/core/kinematics/inverse_kinematics.hpp"

namespace catchopt {

struct NumericalIkOptions {
  /// Number of starts: q_current first, then uniform random configurations.
  int num_starts = 16;
  /// Iterations per start.
  int max_iterations = 200;
  /// Damping lambda of (J J^T + lambda^2 I) at a pose error >= 1; scaled
  /// down with the error below that [m or rad].
  double damping = 1e-3;
  /// Converged when |position error| and the rotation angle are below this.
  double tolerance = 1e-10;
  /// Two solutions closer than this in joint space are one [rad].
  double distinct_distance = 1e-6;
  /// Seed of the std::mt19937_64 drawing the random starts.
  std::uint64_t seed = 7;

  bool IsValid(std::string* error) const;
};

class NumericalInverseKinematics : public InverseKinematics {
 public:
  using Options = NumericalIkOptions;


  /// Throws InputError on invalid options.
  explicit NumericalInverseKinematics(const Model& model, const Options& options = {});

  std::string name() const override { return "numerical-dls"; }

 protected:
  void solveImpl(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current, IkResult& result) const override;

 private:
  Options options_;
};

}  // namespace catchopt
