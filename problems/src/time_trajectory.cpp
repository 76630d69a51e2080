// The time law of a path-parameter profile and the trajectory sampled from
// it; formulas in time_trajectory.hpp.
#include "catchopt/problems/time_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

namespace {
// The verifier's tolerance for b below zero (VerificationTolerances::negative_b).
constexpr double kNegativeB = 1e-8;
}  // namespace

bool TrajectorySamplingOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(std::isfinite(sample_rate) && sample_rate > 0.0)) return fail("sample rate must be a finite number > 0 Hz");
  if (sample_rate > caps::kMaxSampleRateHz) return fail("sample rate must be <= 1e6 Hz (the cap on the sample rate)");
  if (max_samples < 2) return fail("max_samples must be >= 2");
  return true;
}

PathTimeLaw::PathTimeLaw(const PathParameterData& data, const Eigen::Ref<const Eigen::VectorXd>& b)
    : s_begin_(data.s_begin), ds_(data.ds) {
  const int N = data.num_points;
  if (N < 2 || b.size() != N) {
    throw InputError("trajectory: b has " + std::to_string(b.size()) + " entries, the grid " + std::to_string(N) +
                     " points (N >= 2)");
  }
  if (!(std::isfinite(ds_) && ds_ > 0.0)) throw InputError("trajectory: the grid spacing ds must be > 0");
  b_.resize(N);
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(b[i]) || b[i] < -kNegativeB) {
      throw InputError("trajectory: b_" + std::to_string(i) + " = " + std::to_string(b[i]) +
                       " is not a finite number >= 0");
    }
    b_[i] = std::max(b[i], 0.0);
  }
  a_.resize(N - 1);
  start_times_.resize(N);
  start_times_[0] = 0.0;
  for (int i = 0; i + 1 < N; ++i) {
    a_[i] = (b_[i + 1] - b_[i]) / (2.0 * ds_);
    const double speeds = std::sqrt(b_[i]) + std::sqrt(b_[i + 1]);
    if (speeds <= 0.0) {
      throw InputError("trajectory: b = 0 at both ends of interval " + std::to_string(i) +
                       " (the motion never reaches s_" + std::to_string(i + 1) + ")");
    }
    start_times_[i + 1] = start_times_[i] + 2.0 * ds_ / speeds;
  }
}

int PathTimeLaw::intervalAt(double t) const {
  const int last = static_cast<int>(a_.size()) - 1;
  // The first grid time after t, minus one: t_i <= t < t_{i+1}.
  const double* begin = start_times_.data();
  const double* found = std::upper_bound(begin, begin + start_times_.size(), t);
  const int interval = static_cast<int>(found - begin) - 1;
  return std::clamp(interval, 0, last);
}

void PathTimeLaw::evaluate(double t, int interval, double& s, double& sdot, double& sddot) const {
  const int i = interval;
  const double s_i = s_begin_ + i * ds_;
  const double s_next = s_begin_ + (i + 1) * ds_;
  const double tau = std::clamp(t - start_times_[i], 0.0, start_times_[i + 1] - start_times_[i]);
  const double speed = std::sqrt(b_[i]);
  // s' = sqrt(b_i) + a_i tau stays between sqrt(b_i) and sqrt(b_{i+1}) >= 0
  // on the interval, so s is nondecreasing; the clamp only removes rounding.
  s = std::clamp(s_i + speed * tau + 0.5 * a_[i] * tau * tau, s_i, s_next);
  sdot = std::max(speed + a_[i] * tau, 0.0);
  sddot = a_[i];
}

long trajectorySampleCount(double duration, double sample_rate) {
  // k / rate < T for k = 0 .. n - 1; ceil(T rate) is n up to rounding, which
  // the two loops settle with the same division the samples use.
  long n = static_cast<long>(std::ceil(duration * sample_rate));
  while (n > 0 && static_cast<double>(n - 1) / sample_rate >= duration) --n;
  while (static_cast<double>(n) / sample_rate < duration) ++n;
  return n + 1;
}

TimeTrajectory sampleTrajectory(const Model& model, const GeometricPath& path, const PathParameterData& data,
                                const Eigen::Ref<const Eigen::VectorXd>& b, const TrajectorySamplingOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw InputError("trajectory: " + error);
  if (path.dof() != model.nq) {
    throw InputError("trajectory: the path has " + std::to_string(path.dof()) + " joints, the model " +
                     std::to_string(model.nq));
  }
  const PathTimeLaw law(data, b);
  const double T = law.duration();
  const double rate = options.sample_rate;
  // Compare before counting so that a huge rate cannot overflow the count.
  if (!(T * rate < static_cast<double>(options.max_samples - 1))) {
    std::ostringstream message;
    message << "trajectory: " << T << " s at " << rate << " Hz needs more than " << options.max_samples
            << " samples (the most allowed)";
    throw InputError(message.str());
  }
  const long count = trajectorySampleCount(T, rate);
  if (count > options.max_samples) {
    throw InputError("trajectory: more than " + std::to_string(options.max_samples) + " samples");
  }

  const int K = static_cast<int>(count);
  const int nq = model.nq;
  TimeTrajectory out;
  out.sample_rate = rate;
  for (Eigen::VectorXd* v : {&out.t, &out.s, &out.sdot, &out.sddot}) v->resize(K);
  for (Eigen::MatrixXd* m : {&out.q, &out.qd, &out.qdd, &out.tau}) m->resize(nq, K);
  Data workspace(model);
  Eigen::VectorXd dq(nq), ddq(nq);
  const int last_interval = data.num_points - 2;
  int interval = 0;
  for (int k = 0; k < K; ++k) {
    const bool at_end = k == K - 1;
    const double t = at_end ? T : static_cast<double>(k) / rate;
    while (interval < last_interval && t >= law.gridTimes()[interval + 1]) ++interval;
    double s = 0.0, sdot = 0.0, sddot = 0.0;
    law.evaluate(t, interval, s, sdot, sddot);
    if (at_end) {
      s = data.gridPoint(data.num_points - 1);
      if (std::abs(s - 1.0) <= 1e-12) s = 1.0;  // the path's end, not 1 - rounding
    }
    out.t[k] = t;
    out.s[k] = s;
    out.sdot[k] = sdot;
    out.sddot[k] = sddot;
    path.evaluate(s, out.q.col(k), dq, ddq);
    out.qd.col(k) = dq * sdot;
    out.qdd.col(k) = dq * sddot + ddq * (sdot * sdot);
    rnea(model, workspace, out.q.col(k), out.qd.col(k), out.qdd.col(k));
    out.tau.col(k) = workspace.tau;
    for (int j = 0; j < nq; ++j) {
      // Fs sgn(q'), sgn(0) = 0, as the path dynamics have it (path_dynamics.cpp).
      if (dq[j] != 0.0) out.tau(j, k) += model.coulomb_friction[j] * (dq[j] > 0.0 ? 1.0 : -1.0);
      // Fv qd where the problem carries viscous friction (kCoulombViscous).
      if (data.hasViscousFriction()) out.tau(j, k) += model.viscous_friction[j] * out.qd(j, k);
    }
  }
  return out;
}

}  // namespace catchopt
