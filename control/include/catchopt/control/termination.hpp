#pragma once
// The report's termination operation ("Termination Operation"): when the
// shrinking grid's intervals become shorter than a sample period, the arm is
// driven to the catch point "blindly" with the last solution's torques,
// averaged over the intervals that fall in each sample period, while the
// reference ramps linearly from the current state to (q_end, 0).
//
// The report's algorithm, as printed:
//   t_sum = 0, tau_sum = 0, n = 0
//   while i < N + 1:
//     while t_sum < Ts: tau_sum += tau_opt(i); t_sum += dt(i)
//     tau_avg = tau_sum / n; n = 0; tau_sum = 0; t_sum = 0
//     q_ref  = (q_end - q_current) / N * i + q_current
//     qd_ref = -qd_current / N * i + q_current
//     apply tau_avg, q_ref, qd_ref
//   apply tau_avg = 0, q_ref = q_end, qd_ref = 0
// Its evident slips, fixed here:
//  * the inner loop never increments i or n: it is "tau_sum += tau_opt(i);
//    t_sum += dt(i); n += 1; i += 1" and stops at the last interval
//    (i < N - 1 intervals, not N + 1, which would read past the solution);
//  * "+ q_current" in qd_ref is "+ qd_current" (a velocity ramp from
//    qd_current to 0);
//  * the ramps advance per applied sample (k of K samples), not per grid
//    index i, so that q_ref reaches q_end exactly at the last sample;
//  * the final "tau_avg = 0" would let the arm sag under gravity with only
//    the PD loop holding it; the hold torque is G(q_end) (+ nothing else:
//    the arm is at rest), i.e. zero *dynamic* torque.
// The averaging is by count, as the report's tau_sum / n; by duration
// (sum tau_i dt_i / sum dt_i, the torque giving the same impulse) is offered
// as an option.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "catchopt/core/enum_text.hpp"

namespace catchopt {

struct Model;
struct Data;

enum class TerminationAveraging { kCount, kDuration };
/// Names in configuration files (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<TerminationAveraging>, 2> enumNames(TerminationAveraging) {
  return {{{TerminationAveraging::kCount, "count"}, {TerminationAveraging::kDuration, "duration"}}};
}

struct TerminationStep {
  Eigen::VectorXd tau;     ///< dim nq [Nm]
  Eigen::VectorXd q_ref;   ///< [rad]
  Eigen::VectorXd qd_ref;  ///< [rad/s]
  int num_intervals = 0;   ///< intervals averaged in this sample (0: the final hold)
};

/// tau_opt: nq x K torques of the remaining intervals (K >= 1), dt: dim K
/// (> 0); q_current, qd_current, q_end: dim nq. Returns the samples to apply,
/// the last being the hold (G(q_end), q_end, 0). model/data: the controller's
/// model (for G). Throws InputError on wrong sizes or non-positive dt.
std::vector<TerminationStep> planTermination(const Model& model, Data& data, const Eigen::MatrixXd& tau_opt,
                                             const Eigen::VectorXd& dt, double sample_time,
                                             const Eigen::VectorXd& q_current, const Eigen::VectorXd& qd_current,
                                             const Eigen::VectorXd& q_end,
                                             TerminationAveraging averaging = TerminationAveraging::kCount);

}  // namespace catchopt
