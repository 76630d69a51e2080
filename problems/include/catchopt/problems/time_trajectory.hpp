#pragma once
// A solved path-parameter profile b (dim N) resampled uniformly in time: the
// motion q(t), qd(t), qdd(t) and its torque tau(t), as a robot controller or
// a plotting tool wants it.
//
// The problem's own interpolation (path_parameter_data.hpp): b = s'^2 is
// linear in s on each interval [s_i, s_{i+1}], so s'' = a_i is constant on it
// and, with tau the time since the interval began (Verscheure et al. 2009),
//   s(tau)  = s_i + sqrt(b_i) tau + a_i tau^2 / 2,
//   s'(tau) = sqrt(b_i) + a_i tau,        s''(tau) = a_i,
//   dt_i    = 2 ds / (sqrt(b_i) + sqrt(b_{i+1})),
// which ends the interval at s_{i+1} with s' = sqrt(b_{i+1}) exactly.
// Which a: the form used here is a_i = (b_{i+1} - b_i) / (2 ds), computed
// from b, not the problem's stage variables a_i. The problem imposes
// b_{i+1} - b_i = 2 a_i ds as an equality constraint (path_parameter_nlp.cpp;
// the eliminated layout substitutes exactly this expression), so both agree
// up to the solver's residual (the verifier's max_dynamics_residual / 2 ds);
// taking a from b makes s, s' continuous and s(T) the path's end to rounding,
// and makes T the verifier's duration (the same dt_i).
//
// With q(s), q'(s), q''(s) of the path (GeometricPath):
//   qd  = q'(s) s',    qdd = q'(s) s'' + q''(s) s'^2,
//   tau = rnea(q, qd, qdd) + Fs sgn(q'(s)) (+ Fv qd with Friction::kCoulombViscous)
// the optimizer's model: tau = m a + c b + g with g = G + Fs sgn(q')
// (path_dynamics.hpp), plus fv sqrt(b) = Fv qd where the data carry it.
// At an interval boundary a sample takes the acceleration of the interval
// that starts there (s'' jumps; the verifier's tau_grid does the same), the
// last sample the last interval's.
//
// Samples: t_k = k / rate for every k with t_k < T, then one more at T
// exactly, where s is the grid's end s_begin + (N - 1) ds (= 1) and
// s' = sqrt(b_{N-1}). t = 0 is at s_begin.

#include <Eigen/Core>
#include <string>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

struct Model;

struct TrajectorySamplingOptions {
  /// Samples per second [Hz], finite and > 0. 1000 Hz: a common joint
  /// servo rate, and a multiple of the closed loop's 250 Hz.
  double sample_rate = 1000.0;
  /// The most samples a trajectory may have (T rate + 2 at most); a larger
  /// one is refused (InputError) before anything is allocated. 10^6: 1000 s
  /// at 1 kHz, some 650 MB of CSV for six joints.
  long max_samples = 1'000'000;

  bool IsValid(std::string* error) const;
};

/// The samples, column k (or entry k) at time t[k]; K samples, nq joints.
struct TimeTrajectory {
  Eigen::VectorXd t;        ///< dim K [s], t[0] = 0, t[K-1] = T
  Eigen::VectorXd s;        ///< dim K, from s_begin to 1, nondecreasing
  Eigen::VectorXd sdot;     ///< dim K, s' = sqrt(b(s)) [1/s]
  Eigen::VectorXd sddot;    ///< dim K, s'' [1/s^2]
  Eigen::MatrixXd q;        ///< nq x K [rad]
  Eigen::MatrixXd qd;       ///< nq x K [rad/s]
  Eigen::MatrixXd qdd;      ///< nq x K [rad/s^2]
  Eigen::MatrixXd tau;      ///< nq x K [Nm], the optimizer's model
  double sample_rate = 0.0; ///< Hz

  int numSamples() const { return static_cast<int>(t.size()); }
  int numJoints() const { return static_cast<int>(q.rows()); }
  double duration() const { return t.size() > 0 ? t[t.size() - 1] : 0.0; }
};

/// The closed-form time law of a profile b on data's grid (the formulas
/// above): interval start times and (s, s', s'') at any t in [0, T].
class PathTimeLaw {
 public:
  /// b: dim data.num_points, finite; entries in [-1e-8, 0) (an interior-point
  /// solver's b_end = 0) are taken as 0. Throws InputError for a wrong size, a
  /// non-finite or clearly negative b, or an interval with
  /// b_i = b_{i+1} = 0 (it never ends: T is infinite).
  PathTimeLaw(const PathParameterData& data, const Eigen::Ref<const Eigen::VectorXd>& b);

  double duration() const { return start_times_[start_times_.size() - 1]; }
  /// t_i, the time s reaches s_i: dim N, t_0 = 0, t_{N-1} = T.
  const Eigen::VectorXd& gridTimes() const { return start_times_; }
  /// a_i = (b_{i+1} - b_i) / (2 ds): dim N - 1.
  const Eigen::VectorXd& accelerations() const { return a_; }
  /// The interval whose [t_i, t_{i+1}) holds t (N - 2 for t >= t_{N-2}).
  int intervalAt(double t) const;
  /// s, s', s'' at t in [0, T] (clamped), on interval (from intervalAt(t)).
  void evaluate(double t, int interval, double& s, double& sdot, double& sddot) const;
  void evaluate(double t, double& s, double& sdot, double& sddot) const { evaluate(t, intervalAt(t), s, sdot, sddot); }

 private:
  double s_begin_ = 0.0, ds_ = 0.0;
  Eigen::VectorXd b_, a_, start_times_;
};

/// Number of samples t_k = k / rate < T plus the one at T; rate > 0, T >= 0.
long trajectorySampleCount(double duration, double sample_rate);

/// The trajectory of profile b along path on data's grid (data built from
/// model and path, e.g. by buildPathParameterData), sampled at
/// options.sample_rate. Throws InputError for invalid options, a profile
/// PathTimeLaw refuses, more than options.max_samples samples, or
/// path.dof() != model.nq.
TimeTrajectory sampleTrajectory(const Model& model, const GeometricPath& path, const PathParameterData& data,
                                const Eigen::Ref<const Eigen::VectorXd>& b,
                                const TrajectorySamplingOptions& options = {});

}  // namespace catchopt
