#pragma once
// QuarticPath: a quartic polynomial per joint, the report's path for a moving
// catch point ("Path Generation"): four conditions
//   q(0) = q_now,  q'(0) = q'_now,  q(1) = q_catch,  q'(1) = 0
// fix four of the five coefficients; the fifth minimises the change from the
// old path, sum_i ||q_new(s_i) - q_old(s_i)||^2 over a grid s_i = i / (K - 1),
// an equality-constrained least squares solved through its KKT system
//   [2 A^T A  E^T] [c]   [2 A^T y]
//   [E        0  ] [l] = [d      ]
// with A the K x 5 monomial matrix and E the 4 x 5 condition matrix. A and E
// are the same for every joint, so the joints decouple: one LU factor of the
// 9 x 9 KKT matrix serves all joints as right-hand sides.
//
// Reparameterisation (regenerate()): the new path's s runs 0..1 from the
// current point s_now of the old path, i.e. sigma(s) = s_now + (1 - s_now) s
// maps the new parameter onto the old one's remaining part [s_now, 1]. The
// reference samples are q_old(sigma(s_i)), and the current derivative is
// carried over by the chain rule, q'_new(0) = (1 - s_now) q'_old(s_now), so
// that the joint velocity qd = q' ds/dt is unchanged when ds_new/dt =
// ds_old/dt / (1 - s_now). With an unchanged catch point and an old path
// that is itself a polynomial of degree <= 4 meeting the four conditions
// (cubic or quartic ending at rest), the regenerated path is exactly the old
// path's remaining part (zero residual).

#include <Eigen/Core>

#include "catchopt/core/geometric_path.hpp"

namespace catchopt {

class QuarticPath : public GeometricPath {
 public:
  /// q_j(s) = sum_k coefficients(j, k) s^k; coefficients: n x 5, finite.
  /// Throws InputError otherwise.
  explicit QuarticPath(const Eigen::MatrixXd& coefficients);

  /// The constrained fit above. q_start, dq_start, q_end, dq_end: dim n;
  /// reference: K x n samples of the old path at s_i = i / (K - 1), K >= 3.
  /// Throws InputError on wrong sizes or non-finite input.
  static QuarticPath fit(const Eigen::VectorXd& q_start, const Eigen::VectorXd& dq_start,
                         const Eigen::VectorXd& q_end, const Eigen::VectorXd& dq_end,
                         const Eigen::MatrixXd& reference);

  /// The report's regeneration from old_path at s_now in [0, 1) towards a
  /// new q_end (dim n, q'(1) = 0), with num_samples grid points (>= 3).
  static QuarticPath regenerate(const GeometricPath& old_path, double s_now, const Eigen::VectorXd& q_end,
                                int num_samples = 50);
  /// The same four conditions, the fifth coefficient fitted to the straight
  /// joint-space line from q_old(s_now) to q_end instead of the old path's
  /// remainder. After a first estimate far off (an early, noisy catch
  /// point), the old path runs towards a configuration the arm no longer
  /// needs, and a path kept close to it is long; the line keeps the new path
  /// as short as the carried-over slope allows.
  static QuarticPath regenerateTowardsChord(const GeometricPath& old_path, double s_now, const Eigen::VectorXd& q_end,
                                            int num_samples = 50);

  int dof() const override { return static_cast<int>(coefficients_.rows()); }
  /// n x 5, column k multiplies s^k.
  const Eigen::MatrixXd& coefficients() const { return coefficients_; }

 protected:
  void evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                    Eigen::Ref<Eigen::VectorXd> ddq) const override;

 private:
  Eigen::MatrixXd coefficients_;
};

}  // namespace catchopt
