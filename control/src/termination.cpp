// The report's termination operation, with its slips fixed (termination.hpp).
#include "catchopt/control/termination.hpp"

#include <cmath>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

std::vector<TerminationStep> planTermination(const Model& model, Data& data, const Eigen::MatrixXd& tau_opt,
                                             const Eigen::VectorXd& dt, double sample_time,
                                             const Eigen::VectorXd& q_current, const Eigen::VectorXd& qd_current,
                                             const Eigen::VectorXd& q_end, TerminationAveraging averaging) {
  const int n = model.nq;
  const int K = static_cast<int>(dt.size());
  if (tau_opt.rows() != n || tau_opt.cols() != K || K < 1)
    throw InputError("termination: tau_opt must be nq x K with K = dt.size() >= 1");
  if (q_current.size() != n || qd_current.size() != n || q_end.size() != n)
    throw InputError("termination: q_current, qd_current and q_end must have dim " + std::to_string(n));
  if (!(sample_time > 0.0) || !(dt.array() > 0.0).all() || !dt.allFinite() || !tau_opt.allFinite())
    throw InputError("termination: sample time and interval durations must be > 0 and finite");

  // Group the intervals into sample periods (inner loop of the algorithm).
  std::vector<TerminationStep> steps;
  int i = 0;
  while (i < K) {
    TerminationStep step;
    Eigen::VectorXd tau_sum = Eigen::VectorXd::Zero(n);
    double t_sum = 0.0;
    while (t_sum < sample_time && i < K) {
      const double weight = averaging == TerminationAveraging::kDuration ? dt[i] : 1.0;
      tau_sum += weight * tau_opt.col(i);
      t_sum += dt[i];
      ++step.num_intervals;
      ++i;
    }
    const double normalizer = averaging == TerminationAveraging::kDuration ? t_sum : step.num_intervals;
    step.tau = tau_sum / normalizer;
    steps.push_back(std::move(step));
  }
  // Reference ramps to (q_end, 0) over the K_s samples.
  const int samples = static_cast<int>(steps.size());
  for (int k = 0; k < samples; ++k) {
    const double fraction = static_cast<double>(k + 1) / samples;
    steps[k].q_ref = q_current + (q_end - q_current) * fraction;
    steps[k].qd_ref = qd_current * (1.0 - fraction);
  }
  TerminationStep hold;
  computeGravity(model, data, q_end);
  hold.tau = data.g;
  hold.q_ref = q_end;
  hold.qd_ref = Eigen::VectorXd::Zero(n);
  steps.push_back(std::move(hold));
  return steps;
}

}  // namespace catchopt
