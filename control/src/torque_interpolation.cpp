// The report's linear-interpolation torque recovery (torque_interpolation.hpp).
#include "catchopt/control/torque_interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

void interpolateTorque(const Model& model, Data& data, const GeometricPath& path, const SolutionInterval& interval,
                       double s_now, const Eigen::VectorXd& q_now, const Eigen::VectorXd& qd_now, double sample_time,
                       InterpolatedCommand& out, const InterpolationOptions& options) {
  const int n = model.nq;
  if (path.dof() != n || q_now.size() != n || qd_now.size() != n)
    throw InputError("interpolation: path, q and qd must have dim " + std::to_string(n));
  if (!(interval.s_end > interval.s_begin) || !std::isfinite(interval.a) || !std::isfinite(interval.b_begin) ||
      !std::isfinite(interval.b_end))
    throw InputError("interpolation: degenerate solution interval");
  if (!(sample_time > 0.0) || !std::isfinite(s_now) || !q_now.allFinite() || !qd_now.allFinite())
    throw InputError("interpolation: non-finite state or sample time <= 0");

  const double alpha = (interval.b_end - interval.b_begin) / (interval.s_end - interval.s_begin);
  const double s = std::clamp(s_now, 0.0, 1.0);
  out.b_inter = std::max(0.0, alpha * (s - interval.s_begin) + interval.b_begin);

  InterpolatedCommand::Scratch& w = out.scratch;
  for (Eigen::VectorXd* v : {&w.q_path, &w.dq_path, &w.ddq_path, &w.dq_ds, &w.path_acceleration, &w.inertial,
                             &w.coriolis}) {
    v->resize(n);
  }
  Eigen::VectorXd &q_path = w.q_path, &dq_path = w.dq_path, &ddq_path = w.ddq_path, &dq_ds = w.dq_ds;
  path.evaluate(s, q_path, dq_path, ddq_path);
  dq_ds = dq_path;
  if (options.measured_slope && out.b_inter > options.slope_floor_b) dq_ds = qd_now / std::sqrt(out.b_inter);

  // m a + c b + g at the current state: M (q' a + q'' b) + C(q, q') q' b + G + Fs sgn(q').
  // Each product lands in the scratch (noalias): the same arithmetic as the
  // one expression, without its temporaries.
  crba(model, data, q_now);
  w.mass = data.M;
  computeCoriolisMatrix(model, data, q_now, dq_ds);
  computeGravity(model, data, q_now);
  w.path_acceleration = dq_ds * interval.a + ddq_path * out.b_inter;
  w.inertial.noalias() = w.mass * w.path_acceleration;
  w.coriolis.noalias() = data.C * dq_ds;
  w.coriolis *= out.b_inter;
  out.tau = w.inertial + w.coriolis + data.g;
  for (int j = 0; j < n; ++j)
    if (dq_ds[j] != 0.0) out.tau[j] += model.coulomb_friction[j] * (dq_ds[j] > 0.0 ? 1.0 : -1.0);
  if (options.viscous_friction) out.tau += model.viscous_friction.cwiseProduct(dq_ds) * std::sqrt(out.b_inter);

  out.delta_s = sample_time * std::sqrt(out.b_inter) + alpha * sample_time * sample_time / 4.0;
  out.s_ref = std::clamp(s + out.delta_s, 0.0, 1.0);
  path.evaluate(out.s_ref, q_path, dq_path, ddq_path);
  out.q_ref = q_path;
  const double b_ref = std::max(0.0, alpha * (out.s_ref - interval.s_begin) + interval.b_begin);
  out.qd_ref = dq_path * std::sqrt(b_ref);
}

}  // namespace catchopt
