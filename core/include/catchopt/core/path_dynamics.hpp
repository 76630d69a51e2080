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

/// Fills out at the points s (dim K, each in [0, 1]) with three inverse
/// dynamics calls per point (rnea with qdd = q', with (q', q''), and the
/// gravity torque), as TOPP-RA's joint-torque constraint does. out is resized
/// only if its size differs, so repeated calls on one grid do not allocate.
/// Throws std::invalid_argument if path.dof() != model.nq.
void computePathDynamics(const Model& model, Data& data, const GeometricPath& path,
                         const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out);

}  // namespace catchopt
