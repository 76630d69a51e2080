#include "catchopt/core/dynamics.hpp"

#include <stdexcept>
#include <string>

#include "dynamics_internal.hpp"
#include "spatial.hpp"

namespace catchopt {

namespace detail {

void checkSize(const char* function, const char* argument, Eigen::Index size, Eigen::Index expected) {
  if (size != expected) {
    throw std::invalid_argument(std::string(function) + ": " + argument + " has dim " + std::to_string(size) +
                                ", expected " + std::to_string(expected));
  }
}

void updateKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  data.placements[0].setIdentity();
  for (int i = 1; i <= model.nq; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Eigen::Vector3d& axis = model.joint_axes[k - 1];
    data.placements[k] = data.placements[k - 1] * model.joint_placements[k - 1] * Eigen::AngleAxisd(q[i - 1], axis);
    const Eigen::Matrix3d& R = data.placements[k].linear();
    const Eigen::Vector3d p = data.placements[k].translation();
    const Eigen::Vector3d z = R * axis;
    // Motion subspace of a revolute joint about the axis z through p, as seen
    // at the base origin: [z; p x z].
    data.axes[k].head<3>() = z;
    data.axes[k].tail<3>() = p.cross(z);
    const BodyInertia& body = model.inertias[k];
    const Eigen::Vector3d com = data.placements[k] * body.com;
    const Eigen::Matrix3d inertia = R * body.inertia * R.transpose();
    data.inertias[k] = detail::spatialInertia(body.mass, com, inertia);
  }
  data.tool = data.placements[static_cast<std::size_t>(model.tool_body)] * model.tool_placement;
}

void rneaAfterKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& qd,
                         const Eigen::Ref<const Eigen::VectorXd>& qdd, bool with_gravity,
                         Eigen::Ref<Eigen::VectorXd> out) {
  // Gravity enters as a fictitious upward acceleration of the base
  // (Featherstone 2008, sec. 5.3).
  data.velocities[0].setZero();
  data.accelerations[0].setZero();
  if (with_gravity) data.accelerations[0].tail<3>() = -model.gravity;
  for (int i = 1; i <= model.nq; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vector6d& S = data.axes[k];
    data.velocities[k] = data.velocities[k - 1] + S * qd[i - 1];
    data.axes_rate[k] = detail::crossMotion(data.velocities[k], S);
    data.accelerations[k] = data.accelerations[k - 1] + S * qdd[i - 1] + data.axes_rate[k] * qd[i - 1];
    const Vector6d momentum = data.inertias[k] * data.velocities[k];
    data.forces[k] = data.inertias[k] * data.accelerations[k] + detail::crossForce(data.velocities[k], momentum);
  }
  for (int i = model.nq; i >= 1; --i) {
    const std::size_t k = static_cast<std::size_t>(i);
    out[i - 1] = data.axes[k].dot(data.forces[k]) + model.armature[i - 1] * qdd[i - 1];
    if (i > 1) data.forces[k - 1] += data.forces[k];
  }
}

}  // namespace detail

using detail::checkSize;

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkSize("forwardKinematics", "q", q.size(), model.nq);
  detail::updateKinematics(model, data, q);
}

const Eigen::Isometry3d& toolPlacement(const Model&, const Data& data) { return data.tool; }

const Eigen::Isometry3d& flangePlacement(const Model& model, const Data& data) { return toolPlacement(model, data); }

const Eigen::Isometry3d& linkPlacement(const Data& data, int link) {
  if (link < 0 || static_cast<std::size_t>(link) >= data.placements.size()) {
    throw std::invalid_argument("linkPlacement: link " + std::to_string(link) + " is not in 0.." +
                                std::to_string(data.placements.size() - 1));
  }
  return data.placements[static_cast<std::size_t>(link)];
}

namespace {
// Columns 1..last_joint of the geometric Jacobian of a point fixed to body
// last_joint at origin (base frame), after updateKinematics.
void pointJacobian(const Data& data, int last_joint, const Eigen::Vector3d& origin, Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  for (int j = 1; j <= last_joint; ++j) {
    const std::size_t k = static_cast<std::size_t>(j);
    const Eigen::Vector3d z = data.axes[k].head<3>();
    const Eigen::Vector3d p = data.placements[k].translation();
    J.col(j - 1).head<3>() = z.cross(origin - p);
    J.col(j - 1).tail<3>() = z;
  }
}
}  // namespace

void computeToolJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::Ref<Eigen::MatrixXd> J) {
  checkSize("computeToolJacobian", "q", q.size(), model.nq);
  checkSize("computeToolJacobian", "J rows", J.rows(), 6);
  checkSize("computeToolJacobian", "J cols", J.cols(), model.nq);
  detail::updateKinematics(model, data, q);
  pointJacobian(data, model.tool_body, data.tool.translation(), J);
}

void computeJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                     Eigen::Ref<Eigen::MatrixXd> J) {
  checkSize("computeJacobian", "q", q.size(), model.nq);
  checkSize("computeJacobian", "J rows", J.rows(), 6);
  checkSize("computeJacobian", "J cols", J.cols(), model.nq);
  if (link < 0 || link > model.nq) {
    throw std::invalid_argument("computeJacobian: link " + std::to_string(link) + " is not in 0.." +
                                std::to_string(model.nq));
  }
  detail::updateKinematics(model, data, q);
  pointJacobian(data, link, data.placements[static_cast<std::size_t>(link)].translation(), J);
}

namespace {
void checkedRnea(const char* function, const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                 bool with_gravity) {
  checkSize(function, "q", q.size(), model.nq);
  checkSize(function, "qd", qd.size(), model.nq);
  checkSize(function, "qdd", qdd.size(), model.nq);
  detail::updateKinematics(model, data, q);
  detail::rneaAfterKinematics(model, data, qd, qdd, with_gravity, data.tau);
}
}  // namespace

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkedRnea("rnea", model, data, q, qd, qdd, true);
}

void rneaNoGravity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkedRnea("rneaNoGravity", model, data, q, qd, qdd, false);
}

void crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkSize("crba", "q", q.size(), model.nq);
  detail::updateKinematics(model, data, q);
  // In base-frame coordinates the composite inertia of the subtree at i is a
  // plain sum, and M_ij = S_i^T Ic_max(i,j) S_j.
  for (int i = model.nq; i >= 1; --i) {
    const std::size_t k = static_cast<std::size_t>(i);
    data.composite[k] = data.inertias[k];
    if (i < model.nq) data.composite[k] += data.composite[k + 1];
    const Vector6d force = data.composite[k] * data.axes[k];
    for (int j = 1; j <= i; ++j) {
      const double value = data.axes[static_cast<std::size_t>(j)].dot(force);
      data.M(i - 1, j - 1) = value;
      data.M(j - 1, i - 1) = value;
    }
    data.M(i - 1, i - 1) += model.armature[i - 1];
  }
}

void computeGravity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkSize("computeGravity", "q", q.size(), model.nq);
  detail::updateKinematics(model, data, q);
  detail::rneaAfterKinematics(model, data, data.zero, data.zero, true, data.g);
}

void computeCoriolisMatrix(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkSize("computeCoriolisMatrix", "q", q.size(), model.nq);
  checkSize("computeCoriolisMatrix", "qd", qd.size(), model.nq);
  detail::updateKinematics(model, data, q);
  data.velocities[0].setZero();
  for (int i = 1; i <= model.nq; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    data.velocities[k] = data.velocities[k - 1] + data.axes[k] * qd[i - 1];
    data.axes_rate[k] = detail::crossMotion(data.velocities[k], data.axes[k]);
  }
  // C_ij = sum_{k >= max(i,j)} S_i^T (I_k dS_j/dt + (v_k x*) I_k S_j)
  //      = S_i^T (Ic_m dS_j/dt + Bc_m S_j),  m = max(i, j),
  // with Ic_m, Bc_m the subtree sums of I_k and (v_k x*) I_k. Since
  // d(I_k)/dt = (v_k x*) I_k - I_k (v_k x) in base coordinates, this C
  // satisfies dM/dt = C + C^T (Garofalo et al. 2013).
  for (int m = model.nq; m >= 1; --m) {
    const std::size_t k = static_cast<std::size_t>(m);
    data.composite[k] = data.inertias[k];
    data.composite_gyro[k].noalias() = detail::crossForceMatrix(data.velocities[k]) * data.inertias[k];
    if (m < model.nq) {
      data.composite[k] += data.composite[k + 1];
      data.composite_gyro[k] += data.composite_gyro[k + 1];
    }
  }
  for (int i = 1; i <= model.nq; ++i) {
    for (int j = 1; j <= model.nq; ++j) {
      const std::size_t m = static_cast<std::size_t>(i > j ? i : j);
      const std::size_t kj = static_cast<std::size_t>(j);
      const Vector6d column = data.composite[m] * data.axes_rate[kj] + data.composite_gyro[m] * data.axes[kj];
      data.C(i - 1, j - 1) = data.axes[static_cast<std::size_t>(i)].dot(column);
    }
  }
}

void computeFriction(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkSize("computeFriction", "qd", qd.size(), model.nq);
  for (int i = 0; i < model.nq; ++i) {
    // sgn(0) = 0: at rest the Coulomb term is undetermined (stiction); taking
    // 0 keeps the torque continuous from neither side and matches the path
    // dynamics' convention.
    const double sign = qd[i] > 0.0 ? 1.0 : (qd[i] < 0.0 ? -1.0 : 0.0);
    data.friction[i] = model.viscous_friction[i] * qd[i] + model.coulomb_friction[i] * sign;
  }
}

void forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& tau) {
  checkSize("forwardDynamics", "q", q.size(), model.nq);
  checkSize("forwardDynamics", "qd", qd.size(), model.nq);
  checkSize("forwardDynamics", "tau", tau.size(), model.nq);
  crba(model, data, q);
  detail::rneaAfterKinematics(model, data, qd, data.zero, true, data.tau);
  data.qdd = tau - data.tau;
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success) {
    throw std::runtime_error("forwardDynamics: the mass matrix is not positive definite");
  }
  data.llt.solveInPlace(data.qdd);
}

double kineticEnergy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd) {
  checkSize("kineticEnergy", "q", q.size(), model.nq);
  checkSize("kineticEnergy", "qd", qd.size(), model.nq);
  crba(model, data, q);
  data.work.noalias() = data.M * qd;
  return 0.5 * qd.dot(data.work);
}

double potentialEnergy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkSize("potentialEnergy", "q", q.size(), model.nq);
  detail::updateKinematics(model, data, q);
  double energy = 0.0;
  for (int i = 1; i <= model.nq; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Eigen::Vector3d com = data.placements[k] * model.inertias[k].com;
    energy -= model.inertias[k].mass * model.gravity.dot(com);
  }
  return energy;
}

}  // namespace catchopt
