#include "catchopt/core/path_dynamics.hpp"

#include <stdexcept>
#include <string>

#include "catchopt/core/dynamics.hpp"
#include "dynamics_internal.hpp"
#include "spatial.hpp"

namespace catchopt {

void PathDynamicsCoefficients::resize(int nq, int num_points) {
  if (s.size() != num_points) s.resize(num_points);
  for (Eigen::MatrixXd* matrix : {&q, &dq, &ddq, &m, &c, &g, &fv}) {
    if (matrix->rows() != nq || matrix->cols() != num_points) matrix->resize(nq, num_points);
  }
}

namespace {

void checkDimensions(const char* function, const Model& model, const GeometricPath& path) {
  if (path.dof() != model.nq) {
    throw std::invalid_argument(std::string(function) + ": the path has " + std::to_string(path.dof()) +
                                " joints, the model " + std::to_string(model.nq));
  }
}

// Adds the Coulomb step Fs sgn(q') to g and fills fv = Fv q' at point k.
void addFriction(const Model& model, int k, PathDynamicsCoefficients& out) {
  for (int j = 0; j < model.nq; ++j) {
    const double slope = out.dq(j, k);
    // sgn(q') with sgn(0) = 0: where a joint is stationary along the path
    // (q'_j = 0, e.g. a joint that does not move) it carries no Coulomb
    // torque from the path motion; using +1 there would charge a joint
    // that never moves with friction. Since s' >= 0, sgn(qd) = sgn(q').
    const double sign = slope > 0.0 ? 1.0 : (slope < 0.0 ? -1.0 : 0.0);
    out.g(j, k) += model.coulomb_friction[j] * sign;
    out.fv(j, k) = model.viscous_friction[j] * slope;
  }
}

// The forward pass of the fused recursion at q with qd = q' (dq) and
// qdd = q'' (ddq): body poses, motion subspaces S_i, velocities
// v_i = v_{i-1} + S_i q'_i and accelerations
// a_i = a_{i-1} + S_i q''_i + (v_i x S_i) q'_i (no gravity) into data.
// The same products in the same order as detail::updateKinematics and
// detail::rneaAfterKinematics, without the 6 x 6 inertias.
void forwardPass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& dq, const Eigen::Ref<const Eigen::VectorXd>& ddq) {
  Vector6d velocity = Vector6d::Zero(), acceleration = Vector6d::Zero();
  for (int i = 1; i <= model.nq; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Eigen::Vector3d& axis = model.joint_axes[k - 1];
    data.placements[k] = data.placements[k - 1] * model.joint_placements[k - 1] * Eigen::AngleAxisd(q[i - 1], axis);
    const Eigen::Vector3d z = data.placements[k].linear() * axis;
    Vector6d& S = data.axes[k];
    S.head<3>() = z;
    S.tail<3>() = data.placements[k].translation().cross(z);
    velocity += S * dq[i - 1];
    acceleration += S * ddq[i - 1] + detail::crossMotion(velocity, S) * dq[i - 1];
    data.velocities[k] = velocity;
    data.accelerations[k] = acceleration;
  }
}

// One point of computePathDynamics after the forward pass: the backward pass
// sums the body forces of the three inverse-dynamics passes over each subtree
// (base-frame coordinates, so the sum is plain) and projects them on S_i.
// A body of mass mu with centre of mass x and rotational inertia
// Ic = R Ib R^T about it applies (Featherstone 2008, eq. 2.63)
//   I [w; u] = [Ic w + x X f; f],  f = mu (u + w X x),
// so neither the 6 x 6 inertia nor Ic itself is formed.
//   m pass (qd = 0, qdd = q'):   a = v, force I v (the momentum h)
//   c pass (qd = q', qdd = q''): force I a + v x* h
//   G pass (a = -gravity, linear, on every body): force [x X mu a_g; mu a_g],
//   whose subtree sum needs only the subtree's mass and first moment.
void backwardPass(const Model& model, const Data& data, int k, PathDynamicsCoefficients& out) {
  const Eigen::Vector3d up = -model.gravity;
  Vector6d force_m = Vector6d::Zero(), force_c = Vector6d::Zero();
  double subtree_mass = 0.0;
  Eigen::Vector3d subtree_moment = Eigen::Vector3d::Zero();  // sum mu x
  for (int i = model.nq; i >= 1; --i) {
    const std::size_t b = static_cast<std::size_t>(i);
    const BodyInertia& body = model.inertias[b];
    const Eigen::Isometry3d& pose = data.placements[b];
    const Vector6d& v = data.velocities[b];
    const Vector6d& a = data.accelerations[b];
    const Eigen::Vector3d x = pose * body.com;
    Eigen::Matrix<double, 3, 2> angular;
    angular << v.head<3>(), a.head<3>();
    const Eigen::Matrix<double, 3, 2> rotational =
        pose.linear() * (body.inertia * (pose.linear().transpose() * angular));
    Vector6d momentum, inertial;
    momentum.tail<3>() = body.mass * (v.tail<3>() + v.head<3>().cross(x));
    momentum.head<3>() = rotational.col(0) + x.cross(momentum.tail<3>());
    inertial.tail<3>() = body.mass * (a.tail<3>() + a.head<3>().cross(x));
    inertial.head<3>() = rotational.col(1) + x.cross(inertial.tail<3>());
    force_m += momentum;
    force_c += inertial + detail::crossForce(v, momentum);
    subtree_mass += body.mass;
    subtree_moment += body.mass * x;
    const Vector6d& S = data.axes[b];
    const int j = i - 1;
    out.m(j, k) = S.dot(force_m) + model.armature[j] * out.dq(j, k);
    out.c(j, k) = S.dot(force_c) + model.armature[j] * out.ddq(j, k);
    out.g(j, k) = S.head<3>().dot(subtree_moment.cross(up)) + S.tail<3>().dot(subtree_mass * up);
  }
}

}  // namespace

void computePathDynamics(const Model& model, Data& data, const GeometricPath& path,
                         const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out) {
  checkDimensions("computePathDynamics", model, path);
  const int num_points = static_cast<int>(s.size());
  out.resize(model.nq, num_points);
  out.s = s;
  data.placements[0].setIdentity();
  for (int k = 0; k < num_points; ++k) {
    path.evaluate(s[k], out.q.col(k), out.dq.col(k), out.ddq.col(k));
    forwardPass(model, data, out.q.col(k), out.dq.col(k), out.ddq.col(k));
    backwardPass(model, data, k, out);
    addFriction(model, k, out);
  }
}

void computePathDynamicsThreePass(const Model& model, Data& data, const GeometricPath& path,
                                  const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out) {
  checkDimensions("computePathDynamicsThreePass", model, path);
  const int num_points = static_cast<int>(s.size());
  out.resize(model.nq, num_points);
  out.s = s;
  for (int k = 0; k < num_points; ++k) {
    path.evaluate(s[k], out.q.col(k), out.dq.col(k), out.ddq.col(k));
    detail::updateKinematics(model, data, out.q.col(k));
    // With qd = q' s' and qdd = q' s'' + q'' s'^2, inverse dynamics is
    // affine in (s'', s'^2); each coefficient is one RNEA pass on the same
    // kinematics (TOPP-RA's joint_torque.cpp does the same):
    //   m = ID(q, 0, q'),  c = ID(q, q', q'')  (both without gravity),
    //   G = ID(q, 0, 0) with gravity.
    detail::rneaAfterKinematics(model, data, data.zero, out.dq.col(k), false, out.m.col(k));
    detail::rneaAfterKinematics(model, data, out.dq.col(k), out.ddq.col(k), false, out.c.col(k));
    detail::rneaAfterKinematics(model, data, data.zero, data.zero, true, out.g.col(k));
    addFriction(model, k, out);
  }
}

}  // namespace catchopt
