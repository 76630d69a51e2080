// The closed loop's simulated robot: mismatched model, drives' PD loop with
// saturation, RK4 integration and seeded measurement noise (plant/plant.hpp).
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <utility>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/core/plant/plant.hpp"

namespace catchopt {

bool ModelScaling::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!isFinitePositive(mass_scale)) return fail("mass_scale must be > 0");
  if (!isFinitePositive(inertia_scale)) return fail("inertia_scale must be > 0");
  if (!isFiniteNonNegative(viscous_friction_scale)) return fail("viscous_friction_scale must be >= 0");
  if (!isFiniteNonNegative(coulomb_friction_scale)) return fail("coulomb_friction_scale must be >= 0");
  if (link_mass_scale.size() > 0 && !(link_mass_scale.allFinite() && (link_mass_scale.array() > 0.0).all())) {
    return fail("link_mass_scale must be finite and > 0");
  }
  return true;
}

Model scaledModel(const Model& model, const ModelScaling& scaling) {
  std::string error;
  if (!scaling.IsValid(&error)) throw InputError("model scaling: " + error);
  if (scaling.link_mass_scale.size() != 0 && scaling.link_mass_scale.size() != model.nq) {
    throw InputError("model scaling: link_mass_scale has " + std::to_string(scaling.link_mass_scale.size()) +
                     " entries, the robot " + std::to_string(model.nq) + " moving links");
  }
  Model scaled = model;
  for (std::size_t body = 1; body < scaled.inertias.size(); ++body) {
    // Mass and rotational inertia scale together: the same shape, denser.
    const double link = scaling.link_mass_scale.size() ? scaling.link_mass_scale[static_cast<Eigen::Index>(body - 1)] : 1.0;
    scaled.inertias[body].mass *= scaling.mass_scale * link;
    scaled.inertias[body].inertia *= scaling.inertia_scale * link;
  }
  scaled.viscous_friction *= scaling.viscous_friction_scale;
  scaled.coulomb_friction *= scaling.coulomb_friction_scale;
  scaled.name = model.name + " (scaled)";
  return scaled;
}

bool PlantOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(integration_step >= caps::kMinIntegrationStep && integration_step <= caps::kMaxIntegrationStep)) {
    return fail("integration_step must be in [1e-6, 0.1] s (the caps on the plant's step)");
  }
  if (kp.size() > 0 && !(kp.allFinite() && (kp.array() >= 0.0).all())) return fail("kp must be finite and >= 0");
  if (kd.size() > 0 && !(kd.allFinite() && (kd.array() >= 0.0).all())) return fail("kd must be finite and >= 0");
  if (!isFinitePositive(damping_ratio)) return fail("damping_ratio must be > 0");
  if (!isFiniteNonNegative(position_noise_std)) return fail("position_noise_std must be >= 0");
  if (!isFiniteNonNegative(velocity_noise_std)) return fail("velocity_noise_std must be >= 0");
  if (torque_limit_scale.size() > 0 && !(torque_limit_scale.allFinite() && (torque_limit_scale.array() > 0.0).all())) {
    return fail("torque_limit_scale must be finite and > 0");
  }
  return true;
}

void drivesTorque(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, bool saturate,
                  const PlantCommand& command, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau) {
  drivesTorque(model.effort_limit, kp, kd, saturate, command, q, qd, tau);
}

void drivesTorque(const Eigen::VectorXd& limit, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, bool saturate,
                  const PlantCommand& command, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau) {
  tau = command.tau_ff + kp.cwiseProduct(command.q_ref - q) + kd.cwiseProduct(command.qd_ref - qd);
  if (saturate) tau = tau.cwiseMax(-limit).cwiseMin(limit);
}

struct PlantSimulator::Impl {
  Model model;
  Data data;
  PlantOptions options;
  Eigen::VectorXd kp, kd;
  Eigen::VectorXd q, qd;
  double t = 0.0;
  double energy = 0.0;
  Eigen::VectorXd tau, tau_normalizer;
  Eigen::VectorXd torque_limit;  // the drives' clipping bound
  // RK4 stages: k_q = qd, k_qd = qdd.
  Eigen::VectorXd k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v, q_stage, qd_stage, rhs;
  std::mt19937_64 engine;
  std::normal_distribution<double> normal{0.0, 1.0};

  Impl(const Model& m, const PlantOptions& o) : model(m), data(model), options(o), engine(o.seed) {
    const int n = model.nq;
    kp = options.kp.size() ? options.kp : Eigen::VectorXd(10.0 * model.effort_limit);
    q = Eigen::VectorXd::Zero(n);
    qd = Eigen::VectorXd::Zero(n);
    tau = Eigen::VectorXd::Zero(n);
    tau_normalizer = model.effort_limit.cwiseMax(1e-12).cwiseInverse();
    torque_limit = options.torque_limit_scale.size() ? Eigen::VectorXd(model.effort_limit.cwiseProduct(options.torque_limit_scale))
                                                     : model.effort_limit;
    for (Eigen::VectorXd* v : {&k1q, &k1v, &k2q, &k2v, &k3q, &k3v, &k4q, &k4v, &q_stage, &qd_stage, &rhs})
      v->setZero(n);
    setDefaultDamping();
  }

  void setDefaultDamping() {
    if (options.kd.size()) {
      kd = options.kd;
      return;
    }
    crba(model, data, q);
    kd = (2.0 * options.damping_ratio * (kp.array() * data.M.diagonal().array()).sqrt()).matrix();
  }

  // qdd at (q, qd) under the command; also the applied torque in tau and
  // its normalised square (for the energy integral) as the return value.
  double acceleration(const PlantCommand& command, const Eigen::VectorXd& qs, const Eigen::VectorXd& qds,
                      Eigen::VectorXd& qdd) {
    drivesTorque(torque_limit, kp, kd, options.saturate, command, qs, qds, tau);
    rhs = tau - model.viscous_friction.cwiseProduct(qds);  // Coulomb: after the step (see coulombStep)
    forwardDynamics(model, data, qs, qds, rhs);
    qdd = data.qdd;
    return tau.cwiseProduct(tau_normalizer).squaredNorm();
  }

  // Coulomb friction as an implicit (time-stepping) impulse after the smooth
  // RK4 step (operator splitting, first order in h): each joint's velocity
  // is reduced by at most h Fs_j (M^-1)_jj and never reversed, so a joint
  // whose net torque stays below Fs sticks. The joints are decoupled through
  // the diagonal of M^-1 (an approximation of the coupled friction impulse).
  void coulombStep(double h) {
    if (!(model.coulomb_friction.array() > 0.0).any()) return;
    crba(model, data, q);
    data.work_matrix = data.M.inverse();
    for (int j = 0; j < model.nq; ++j) {
      const double dv = h * model.coulomb_friction[j] * data.work_matrix(j, j);
      if (std::abs(qd[j]) <= dv) {
        qd[j] = 0.0;
      } else {
        qd[j] -= qd[j] > 0.0 ? dv : -dv;
      }
    }
  }

  void step(const PlantCommand& command, double h) {
    // Classical RK4 on x = (q, qd); the energy integrand sum (tau/tau_max)^2
    // is integrated by the same Simpson-like weights.
    k1q = qd;
    const double e1 = acceleration(command, q, qd, k1v);
    q_stage = q + 0.5 * h * k1q;
    qd_stage = qd + 0.5 * h * k1v;
    k2q = qd_stage;
    const double e2 = acceleration(command, q_stage, qd_stage, k2v);
    q_stage = q + 0.5 * h * k2q;
    qd_stage = qd + 0.5 * h * k2v;
    k3q = qd_stage;
    const double e3 = acceleration(command, q_stage, qd_stage, k3v);
    q_stage = q + h * k3q;
    qd_stage = qd + h * k3v;
    k4q = qd_stage;
    const double e4 = acceleration(command, q_stage, qd_stage, k4v);
    q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    qd += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    coulombStep(h);
    energy += h / 6.0 * (e1 + 2.0 * e2 + 2.0 * e3 + e4);
    t += h;
  }
};

PlantSimulator::PlantSimulator(const Model& model, const PlantOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("plant: " + error);
  if (options.kp.size() != 0 && options.kp.size() != model.nq)
    throw InputError("plant: kp has " + std::to_string(options.kp.size()) + " entries, the robot " +
                     std::to_string(model.nq) + " joints");
  if (options.kd.size() != 0 && options.kd.size() != model.nq)
    throw InputError("plant: kd has " + std::to_string(options.kd.size()) + " entries, the robot " +
                     std::to_string(model.nq) + " joints");
  if (options.torque_limit_scale.size() != 0 && options.torque_limit_scale.size() != model.nq)
    throw InputError("plant: torque_limit_scale has " + std::to_string(options.torque_limit_scale.size()) +
                     " entries, the robot " + std::to_string(model.nq) + " joints");
  impl_ = std::make_unique<Impl>(model, options);
}

PlantSimulator::~PlantSimulator() = default;
PlantSimulator::PlantSimulator(PlantSimulator&&) noexcept = default;
PlantSimulator& PlantSimulator::operator=(PlantSimulator&&) noexcept = default;

void PlantSimulator::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
  const int n = impl_->model.nq;
  if (q.size() != n || qd.size() != n || !q.allFinite() || !qd.allFinite() || !std::isfinite(t))
    throw InputError("plant: reset state must be finite, dim " + std::to_string(n));
  impl_->q = q;
  impl_->qd = qd;
  impl_->t = t;
  impl_->setDefaultDamping();
  impl_->energy = 0.0;
}

void PlantSimulator::advance(const PlantCommand& command, double duration) {
  const int n = impl_->model.nq;
  if (command.tau_ff.size() != n || command.q_ref.size() != n || command.qd_ref.size() != n)
    throw InputError("plant: command must have dim " + std::to_string(n));
  if (!(std::isfinite(duration) && duration > 0.0)) throw InputError("plant: duration must be > 0");
  if (!command.tau_ff.allFinite() || !command.q_ref.allFinite() || !command.qd_ref.allFinite())
    throw InputError("plant: command is not finite");
  const int steps = static_cast<int>(std::ceil(duration / impl_->options.integration_step - 1e-9));
  const double h = duration / std::max(1, steps);
  for (int k = 0; k < std::max(1, steps); ++k) impl_->step(command, h);
}

void PlantSimulator::measure(Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  q = impl_->q;
  qd = impl_->qd;
  const double sq = impl_->options.position_noise_std, sv = impl_->options.velocity_noise_std;
  if (sq > 0.0)
    for (int j = 0; j < q.size(); ++j) q[j] += sq * impl_->normal(impl_->engine);
  if (sv > 0.0)
    for (int j = 0; j < qd.size(); ++j) qd[j] += sv * impl_->normal(impl_->engine);
}

const Eigen::VectorXd& PlantSimulator::q() const { return impl_->q; }
const Eigen::VectorXd& PlantSimulator::qd() const { return impl_->qd; }
double PlantSimulator::time() const { return impl_->t; }
const Eigen::VectorXd& PlantSimulator::lastAppliedTorque() const { return impl_->tau; }
double PlantSimulator::normalizedEnergy() const { return impl_->energy; }
double PlantSimulator::mechanicalEnergy() {
  return kineticEnergy(impl_->model, impl_->data, impl_->q, impl_->qd) +
         potentialEnergy(impl_->model, impl_->data, impl_->q);
}
const Model& PlantSimulator::model() const { return impl_->model; }
const PlantOptions& PlantSimulator::options() const { return impl_->options; }
const Eigen::VectorXd& PlantSimulator::kp() const { return impl_->kp; }
const Eigen::VectorXd& PlantSimulator::kd() const { return impl_->kd; }
const Eigen::VectorXd& PlantSimulator::torqueLimit() const { return impl_->torque_limit; }

}  // namespace catchopt
