#pragma once
// Inverse kinematics of the flange (last link frame) pose.
//
// One base class, two implementations beside it:
//  - Irb120InverseKinematics (irb120_inverse_kinematics.hpp): closed form for
//    the IRB 120's geometry (vertical shoulder axis, two parallel pitch axes,
//    spherical wrist), every solution enumerated;
//  - NumericalInverseKinematics (numerical_inverse_kinematics.hpp): damped
//    least squares with joint limits, multi-start, for any serial chain.
// makeInverseKinematics() picks the closed form when the model has that
// geometry. A pose that cannot be reached within the joint limits is a result
// with a reason, never an exception; non-finite input is an InputError.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace catchopt {

struct Model;

struct IkResult {
  bool success = false;
  std::string reason;  ///< why no solution ("" on success)
  /// Every solution found that lies within the joint limits (dim nq each).
  std::vector<Eigen::VectorXd> solutions;
  /// Index into solutions of the one nearest q_current (-1 if none).
  int best = -1;
  /// solutions[best] (empty if none).
  Eigen::VectorXd q;
  /// Largest position [m] and rotation-angle [rad] error over the solutions,
  /// by forward kinematics.
  double max_position_error = 0.0;
  double max_orientation_error = 0.0;
};

class InverseKinematics {
 public:
  virtual ~InverseKinematics() = default;

  /// Joint configurations placing the flange at target (base frame).
  /// q_current: dim nq, the configuration the nearest solution is chosen for
  /// (Euclidean distance in joint space). Throws InputError on non-finite
  /// input or a wrong size.
  IkResult solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current) const;

  virtual std::string name() const = 0;
  const Model& model() const { return *model_; }

 protected:
  explicit InverseKinematics(const Model& model) : model_(&model) {}
  /// Fills solutions (all within limits); the wrapper picks best and
  /// measures errors.
  virtual void solveImpl(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current,
                         IkResult& result) const = 0;

 private:
  const Model* model_;  // not owned; must outlive the solver
};

/// The closed form if the model has the IRB 120's geometry, else the numerical solver.
std::unique_ptr<InverseKinematics> makeInverseKinematics(const Model& model);

/// Angle of the rotation R_a^T R_b [rad].
double rotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace catchopt
