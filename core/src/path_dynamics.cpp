#include "catchopt/core/path_dynamics.hpp"

#include <stdexcept>
#include <string>

#include "catchopt/core/dynamics.hpp"
#include "dynamics_internal.hpp"

namespace catchopt {

void PathDynamicsCoefficients::resize(int nq, int num_points) {
  if (s.size() != num_points) s.resize(num_points);
  for (Eigen::MatrixXd* matrix : {&q, &dq, &ddq, &m, &c, &g, &fv}) {
    if (matrix->rows() != nq || matrix->cols() != num_points) matrix->resize(nq, num_points);
  }
}

void computePathDynamics(const Model& model, Data& data, const GeometricPath& path,
                         const Eigen::Ref<const Eigen::VectorXd>& s, PathDynamicsCoefficients& out) {
  if (path.dof() != model.nq) {
    throw std::invalid_argument("computePathDynamics: the path has " + std::to_string(path.dof()) +
                                " joints, the model " + std::to_string(model.nq));
  }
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
}

}  // namespace catchopt
