#pragma once
// Path dynamics: the robot's dynamics projected onto a geometric path q(s).
//
// With s' = ds/dt and s'' = d2s/dt2, qd = q' s' and qdd = q' s'' + q'' s'^2,
// so inverse dynamics along the path is affine in (s'', s'^2)
// (Verscheure et al., IEEE TAC 2009; the report's "decoupled approach"):
//
//   tau = m(s) s'' + c(s) s'^2 + g(s) + fv(s) s'
//   m(s)  = M(q) q'
//   c(s)  = M(q) q'' + C(q, q') q'
//   g(s)  = G(q) + Fs sgn(q')
//   fv(s) = Fv q'
//
// The viscous term fv s' is not affine in b = s'^2: the report leaves it out;
// the path-parameter problems carry it through a linear bound at a reference
// profile (problems/viscous_friction.hpp) with Friction::kCoulombViscous.

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

struct Model;
struct Data;

/// Path-dynamics coefficients at K points of s. Every matrix is
/// dim model.nq x K, column k belonging to s(k).
struct PathDynamicsCoefficients {
  Eigen::VectorXd s;    ///< the K path parameters, in [0, 1]
  Eigen::MatrixXd q;    ///< q(s)
  Eigen::MatrixXd dq;   ///< q'(s)
  Eigen::MatrixXd ddq;  ///< q''(s)
  Eigen::MatrixXd m;    ///< M(q) q'
  Eigen::MatrixXd c;    ///< M(q) q'' + C(q, q') q'
  Eigen::MatrixXd g;    ///< G(q) + Fs sgn(q')
  Eigen::MatrixXd fv;   ///< Fv q' (viscous friction per unit s')

  /// Sizes every member for nq joints and K points (no-op if already so).
  void resize(int nq, int num_points);
};

/// Fills out at the points s (dim K, each in [0, 1]) with one recursion over
/// the links per point: with qd = q' and qdd = q'', the forward pass gives
/// the body velocities v_i = sum_{j<=i} S_j q'_j, which are also the body
/// accelerations of the pass for m (qd = 0, qdd = q'), and the accelerations
/// of the pass for c; the backward pass sums the three body forces
/// I_i v_i (for m), I_i a_i + v_i x* I_i v_i (for c) and the gravity wrench
/// (for G) over each subtree and projects them on S_i (Featherstone 2008,
/// Table 5.1, the three passes of computePathDynamicsThreePass in one, the
/// spatial inertias applied without forming them). Armature and friction as
/// in the header comment. out is resized only if its size differs, so
/// repeated calls on one grid do not allocate; data's kinematic workspace
/// (placements, axes, velocities, accelerations) is left at the last point.
/// Throws std::invalid_argument if path.dof() != model.nq.
void computePathDynamics(const Model& model, Data& data, const GeometricPath& path,
                         const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out);

/// The same coefficients by three inverse dynamics calls per point on shared
/// kinematics (rnea with qdd = q', with (q', q''), and the gravity torque), as
/// TOPP-RA's joint-torque constraint does: the reference computePathDynamics
/// is tested against and the baseline of its benchmark. Same contract.
void computePathDynamicsThreePass(const Model& model, Data& data, const GeometricPath& path,
                                  const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out);

}  // namespace catchopt
