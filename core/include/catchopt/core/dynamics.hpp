#pragma once
// Rigid-body kinematics and dynamics of a serial chain of revolute joints.
//
// Free functions algo(model, data, args) in the style of Pinocchio: results
// land in data (named per function), sizes are checked on entry
// (std::invalid_argument), and nothing allocates once Data exists.
//
// Equation of motion (the report's, friction separate):
//   tau = M(q) qdd + C(q, qd) qd + G(q) + Fv qd + Fs sgn(qd)
// rnea() returns M qdd + C qd + G (with the armature on diag(M)); friction is
// computeFriction(). Everything is computed in the base frame with spatial
// (Plücker) vectors [angular; linear] about the base origin (Featherstone,
// "Rigid Body Dynamics Algorithms", 2008, ch. 2 and 5), which makes the
// Coriolis factorisation below a sum of composite terms.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "catchopt/core/model.hpp"

namespace catchopt {

/// Body poses in the base frame. q: dim nq. Result: data.placements
/// (and the world-frame joint axes used by the other algorithms).
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of the tool frame (Model::tool_link: by default the URDF's last link,
/// fixed joints after the last moving joint included) after forwardKinematics.
const Eigen::Isometry3d& toolPlacement(const Model& model, const Data& data);
/// The same pose under its older name (the flange is the tool frame).
const Eigen::Isometry3d& flangePlacement(const Model& model, const Data& data);

/// Pose of body `link` (0 = base .. nq) after forwardKinematics.
const Eigen::Isometry3d& linkPlacement(const Data& data, int link);

/// Geometric Jacobian of body `link` (0..nq) at its frame origin, base-frame
/// axes: J (6 x nq) maps qd to [linear velocity; angular velocity].
/// Runs forwardKinematics(q) first.
void computeJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                     Eigen::Ref<Eigen::MatrixXd> J);

/// Geometric Jacobian of the tool frame at its origin, base-frame axes
/// (same layout as computeJacobian). Runs forwardKinematics(q) first.
void computeToolJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::Ref<Eigen::MatrixXd> J);

/// Recursive Newton-Euler inverse dynamics (Luh, Walker and Paul 1980;
/// Featherstone 2008, Table 5.1) with gravity, without friction:
/// data.tau = M(q) qdd + C(q, qd) qd + G(q). q, qd, qdd: dim nq.
void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// Same as rnea but without gravity: data.tau = M(q) qdd + C(q, qd) qd.
void rneaNoGravity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd);

/// Joint-space mass matrix by the composite rigid body algorithm
/// (Featherstone 2008, Table 6.2), armature added on the diagonal.
/// q: dim nq. Result: data.M (nq x nq, both triangles).
void crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Gravity torques G(q) = dV/dq. q: dim nq. Result: data.g.
void computeGravity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Coriolis matrix with dM/dt = C + C^T and C(q, qd) qd = rnea(q, qd, 0) - G.
/// The Jacobian-based factorisation of Garofalo, Ott and Albu-Schaeffer
/// (ICRA 2013, eq. 22), C = sum_k J_k^T (I_k dJ_k/dt + (v_k x*) I_k J_k) with
/// base-frame spatial inertias, evaluated in O(nq^2) with composite sums
/// (the same structure as Pinocchio's computeCoriolisMatrix).
/// q, qd: dim nq. Result: data.C (nq x nq).
void computeCoriolisMatrix(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Friction torques Fv qd + Fs sgn(qd), with sgn(0) = 0. qd: dim nq.
/// Result: data.friction.
void computeFriction(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Forward dynamics without friction: solves M(q) qdd = tau - C(q, qd) qd - G(q)
/// by an in-place Cholesky factor of M (Eigen::LLT on preallocated storage).
/// To include friction, pass tau - data.friction. q, qd, tau: dim nq.
/// Result: data.qdd (data.M and data.tau are overwritten).
void forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& tau);

/// Kinetic energy 1/2 qd^T M(q) qd (armature included). q, qd: dim nq. [J]
double kineticEnergy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Potential energy -sum_i m_i gravity . c_i of the moving bodies, zero at
/// the base origin. q: dim nq. [J]
double potentialEnergy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace catchopt
