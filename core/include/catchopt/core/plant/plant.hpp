#pragma once
// The simulated robot ("plant") of the closed loop: the rigid-body model
// integrated in time under the torque a joint drive applies,
//
//   tau_applied = sat( tau_ff + Kp (q_ref - q) + Kd (qd_ref - qd) )
//   M(q) qdd = tau_applied - C(q, qd) qd - G(q) - Fv qd - Fs sgn(qd)
//
// The drive's PD loop runs at the integration rate (an analogue-like inner
// loop much faster than the controller's sample time), while tau_ff, q_ref
// and qd_ref are held constant over each controller sample (zero-order
// hold). Integration is classical fourth-order Runge-Kutta with a fixed step
// for the smooth part (saturated drives, viscous friction); Coulomb friction
// follows each step as an implicit impulse that can stop a joint but never
// reverse it (time-stepping friction, Stewart, SIAM Review 42, 2000). A bare
// Fs sgn(qd) inside RK4 makes the IRB 120's wrist (M_66 ~ 3e-5 kg m^2, no
// armature in the model) flip its velocity by Fs h / M_66 ~ 4 rad/s every
// step: a numerical artefact, not friction.
//
// Model-plant mismatch is built with scaledModel(): a second Model whose link
// masses, inertias and friction differ from the controller's.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "catchopt/core/model.hpp"

namespace catchopt {

/// Scales for a mismatched copy of a model.
struct ModelScaling {
  /// Factor on every moving link's mass (> 0). The centre of mass is kept.
  double mass_scale = 1.0;
  /// Factor on every moving link's rotational inertia about its centre of mass (> 0).
  double inertia_scale = 1.0;
  /// Factor on the viscous friction coefficients Fv (>= 0).
  double viscous_friction_scale = 1.0;
  /// Factor on the Coulomb friction coefficients Fs (>= 0).
  double coulomb_friction_scale = 1.0;
  /// Per moving link j = 1..nq (dim nq, each > 0; empty: all 1): a factor on
  /// that link's mass and on its rotational inertia about its centre of mass
  /// together, a denser link of the same shape (centre of mass kept). On top
  /// of mass_scale and inertia_scale. One link at a time is how a
  /// sensitivity study perturbs the arm (results/sensitivity).
  Eigen::VectorXd link_mass_scale;

  bool IsValid(std::string* error) const;
};

/// A copy of model with scaled inertial and friction parameters (bodies
/// 1..nq; the base never moves). Throws InputError on invalid scaling.
Model scaledModel(const Model& model, const ModelScaling& scaling);

struct PlantOptions {
  /// RK4 step [s], > 0; well below the controller's sample time (4 ms).
  double integration_step = 2.5e-4;
  /// Proportional gains of the drives' PD loop [Nm/rad], dim nq, >= 0.
  /// Empty: 10 * effort_limit per rad (full torque at 0.1 rad error: the
  /// feed-forward torque does the work, the PD loop corrects).
  Eigen::VectorXd kp;
  /// Derivative gains [Nm s/rad], dim nq, >= 0. Empty: damping ratio
  /// damping_ratio per joint, kd_j = 2 zeta sqrt(kp_j M_jj(q)) at the reset
  /// configuration. A gain fixed in units of the torque limit would not do:
  /// the IRB 120's wrist link inertia (M_66 ~ 3e-5 kg m^2, no armature in
  /// the model) makes kd / M_66 so large that explicit RK4 goes unstable.
  Eigen::VectorXd kd;
  /// zeta of the default kd, > 0.
  double damping_ratio = 0.7;
  /// Clip the applied torque to +-effort_limit (the drives' peak torque).
  bool saturate = true;
  /// Per joint (dim nq, each > 0; empty: all 1): the drives' true peak
  /// torque against the model's effort limit, so a saturating drive clips at
  /// torque_limit_scale_j * effort_limit_j. The controller and the energy's
  /// normalisation keep the model's effort limits: the drive is weaker or
  /// stronger than the controller believes.
  Eigen::VectorXd torque_limit_scale;
  /// Standard deviation of the noise added to measured q [rad] and qd
  /// [rad/s] (>= 0; 0 is noiseless). The plant's true state is never noisy.
  double position_noise_std = 0.0;
  double velocity_noise_std = 0.0;
  /// Seed of the measurement-noise engine (std::mt19937_64).
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

/// What the controller sends for one sample period.
struct PlantCommand {
  Eigen::VectorXd tau_ff;  ///< feed-forward torque [Nm], dim nq
  Eigen::VectorXd q_ref;   ///< reference position [rad], dim nq
  Eigen::VectorXd qd_ref;  ///< reference velocity [rad/s], dim nq
};

/// The plant: its own Model (possibly mismatched), state and noise engine.
class PlantSimulator {
 public:
  /// model is copied. Throws InputError on invalid options or gains of the
  /// wrong size.
  PlantSimulator(const Model& model, const PlantOptions& options);
  ~PlantSimulator();
  PlantSimulator(PlantSimulator&&) noexcept;
  PlantSimulator& operator=(PlantSimulator&&) noexcept;

  /// Sets the true state (dim nq each, finite) and the time.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t = 0.0);

  /// Integrates over duration (> 0) under command, in RK4 steps of at most
  /// integration_step. Throws InputError on a command of the wrong size.
  void advance(const PlantCommand& command, double duration);

  /// Noisy measurement of the current state (noise per PlantOptions).
  void measure(Eigen::VectorXd& q, Eigen::VectorXd& qd);

  const Eigen::VectorXd& q() const;
  const Eigen::VectorXd& qd() const;
  double time() const;
  /// Torque applied at the last integration stage evaluated [Nm], dim nq.
  const Eigen::VectorXd& lastAppliedTorque() const;
  /// Integral over the simulated time of sum_j (tau_applied_j / effort_limit_j)^2 [s]:
  /// the report's normalised thermal energy, with the applied torque.
  double normalizedEnergy() const;
  /// Kinetic plus potential energy of the plant's true state [J].
  double mechanicalEnergy();
  const Model& model() const;
  const PlantOptions& options() const;
  /// The gains in force (the options' or their defaults), dim nq.
  const Eigen::VectorXd& kp() const;
  const Eigen::VectorXd& kd() const;
  /// The drives' clipping bound: effort_limit times torque_limit_scale, dim nq.
  const Eigen::VectorXd& torqueLimit() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The applied torque for a state and a command: the PD law above, saturated
/// if options.saturate. kp, kd: dim nq. Result in tau (dim nq).
void drivesTorque(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, bool saturate,
                  const PlantCommand& command, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau);
/// The same law clipped at +-limit (dim nq) when saturate: the plant's drives
/// with their torqueLimit().
void drivesTorque(const Eigen::VectorXd& limit, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd, bool saturate,
                  const PlantCommand& command, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace catchopt
