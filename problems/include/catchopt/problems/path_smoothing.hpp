#pragma once
// The report's path-smoothing heuristic ("Path Generation") as a
// NonlinearProgram, so every capable backend can solve it:
//
//   min_xi  1/2 w_g sum_k h ||G(q_k)||^2
//         + 1/2 w_d sum_k h ||(q_{k+1} - q_k) / h||^2
//         + 1/2 w_a sum_k h ||(q_{k+1} - 2 q_k + q_{k-1}) / h^2||^2
//   s.t.    q_min <= q_k <= q_max,   q_0 = q_init, q_{N-1} = q_catch fixed,
//
// over N points q_k = q(s_k), s_k = k h, h = 1 / (N - 1), G the gravity
// torque. The report's K_d, K_a are the first and second difference
// matrices; they are scaled here by 1/h and 1/h^2 and every term by the
// quadrature weight h, so each term approximates an integral over s
// (int ||G||^2, int ||q'||^2, int ||q''||^2) and a weight keeps its meaning
// when N changes.
//
// Variables: the N - 2 interior points, point-major: x = [q_1; q_2; ...;
// q_{N-2}], dim (N - 2) nq. No general constraints; joint limits are bounds.
// Objective kind kLeastSquares with residuals, in this order,
//   [sqrt(w_g h) G(q_k), k = 0..N-1;  sqrt(w_d h) (q_{k+1} - q_k)/h, k = 0..N-2;
//    sqrt(w_a h) (q_{k+1} - 2 q_k + q_{k-1})/h^2, k = 1..N-2]
// (the fixed end points' gravity rows are constant: they count in the cost
// but have no Jacobian entries).
//
// Derivatives:
//  - dG/dq analytically: G_i = -g . (z_i x r_i) with r_i = sum_{k>=i} m_k
//    (c_k - o_i) (z_i, o_i joint i's world axis and origin, c_k body k's
//    centre of mass), whose derivative for a serial chain is
//      j >= i:  dG_i/dq_j = -g . (z_i x (z_j x r_j)),
//      j <  i:  dG_i/dq_j = -g . ((z_j x z_i) x r_i + z_i x (z_j x r_i)),
//    since joint j turns every point distal to it about z_j through o_j
//    (the potential-energy Hessian; checked against finite differences of
//    computeGravity in the tests);
//  - the Hessian of the Lagrangian (= of f, no constraints) is J^T J plus
//    the second-order gravity term w_g h sum_i G_i(q_k) d2G_i/dq2 per point,
//    which is the Jacobian of (dG/dq)^T G (G held fixed) and is taken by
//    central finite differences of the analytic dG/dq (step
//    Settings::hessian_step, truncation error O(step^2)), then symmetrised.
//    The difference terms are quadratic, so their Hessian is exact.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "catchopt/problems/least_squares_program.hpp"

namespace catchopt {

struct Model;
struct Data;
class GeometricPath;
class SplinePath;

struct PathSmoothingSettings {
  /// Number of path points N, end points included (>= 3).
  int num_points = 50;
  /// w_g: weight of the gravity torques [1 / (N m)^2]. The IRB 120's
  /// holding torques are ~20 N m (joint 2), so 0.01 weighs them like a few
  /// rad^2 of path length; large w_g (~1) lets gravity dominate.
  double weight_gravity = 0.01;
  /// w_d: weight of the first differences (joint "velocity" along s).
  double weight_velocity = 1.0;
  /// w_a: weight of the second differences (joint "acceleration" along s).
  double weight_acceleration = 1e-3;
  /// Finite-difference step of the second-order gravity term of the Hessian [rad].
  double hessian_step = 1e-5;

  bool IsValid(std::string* error) const;
};

/// The three unweighted terms of the cost, 1/2 sum h ||.||^2 each.
struct PathSmoothingCost {
  double gravity = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
  double total = 0.0;  ///< w_g gravity + w_d velocity + w_a acceleration
};

class PathSmoothingProblem : public LeastSquaresProgram {
 public:
  /// q_init, q_catch: dim model.nq, within the joint limits. The model must
  /// outlive the problem. Throws InputError on invalid settings or input.
  PathSmoothingProblem(const Model& model, const Eigen::VectorXd& q_init, const Eigen::VectorXd& q_catch,
                       const PathSmoothingSettings& settings = {});
  ~PathSmoothingProblem() override;

  std::string name() const override { return "path_smoothing"; }
  int numVariables() const override;
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  /// The straight joint-space line from q_init to q_catch.
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override;

  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> gradient) const override;
  const SparsityPattern& hessianStructure() const override { return hessian_structure_; }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                     const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                     Eigen::Ref<Eigen::VectorXd> values) const override;

  int numResiduals() const override;
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override;
  const SparsityPattern& residualJacobianStructure() const override { return residual_structure_; }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> values) const override;

  /// N x nq points (end points included) from the variables.
  Eigen::MatrixXd points(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The variables of an N x nq point matrix (its end rows are ignored).
  Eigen::VectorXd variables(const Eigen::MatrixXd& points) const;
  /// The variables sampling any path at s_k (its ends should be q_init, q_catch).
  Eigen::VectorXd variablesFromPath(const GeometricPath& path) const;
  /// The cost split into its terms at x.
  PathSmoothingCost cost(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The C2 spline (natural end conditions) through the points of x.
  SplinePath toPath(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  const PathSmoothingSettings& settings() const { return settings_; }

 private:
  struct Workspace;
  void gravityJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> jacobian) const;

  const Model* model_;
  Eigen::VectorXd q_init_, q_catch_;
  PathSmoothingSettings settings_;
  double step_;                          // h = 1 / (N - 1)
  SparsityPattern residual_structure_;
  SparsityPattern hessian_structure_;
  Eigen::MatrixXd difference_hessian_;   // (N-2) x 3: per joint, the band (a, a), (a, a-1), (a, a-2)
  std::unique_ptr<Workspace> workspace_; // mutable Data (the problem is used from one thread)
};

/// Gravity Jacobian dG/dq (nq x nq) of the model at q, analytically (see the
/// header comment). Exposed for tests and for other problems.
void computeGravityJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            Eigen::Ref<Eigen::MatrixXd> jacobian);

/// The smoothing cost of any path sampled at the N points of settings.
PathSmoothingCost pathSmoothingCost(const Model& model, const GeometricPath& path,
                                    const PathSmoothingSettings& settings);

}  // namespace catchopt
