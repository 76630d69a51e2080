#pragma once
// Path-parameter estimation: which s of the path the measured state belongs
// to (the report's "Path Parameter Estimation").
//
// Continuous path (the report's first estimator):
//   min_s  ||q(s) - q_now||^2 + gamma ||q'(s) - dq/ds|_now||^2
//   s.t.   max(0, s_old - delta_s) <= s <= min(1, s_old + delta_s)
// with dq/ds|_now = qd_now / sqrt(b), b = s'^2 the controller's current
// estimate. Two ways to solve it:
//  * PathEstimationProblem: the problem above as a one-variable,
//    bound-constrained least-squares NonlinearProgram (residual form
//    r = [q(s) - q_now; sqrt(gamma) (q'(s) - dq/ds)]), for any backend
//    (Ceres uses the residuals, NLopt the gradient);
//  * estimatePathParameter(): a dedicated 1-D method, the grid-started
//    projected Gauss-Newton iteration on the bracket below. It is written
//    here because a general NLP backend pays a set-up cost per call that is
//    large against a 6-dimensional residual (benchmarks/control measures both).
//
// Discrete path (the report's two-step estimator, for a path known only as
// samples q_i at s_i): the nearest sample i*, then the projection onto the
// straight line through its neighbours,
//   q_l(s) = (q_{i+1} - q_{i-1}) / (s_{i+1} - s_{i-1}) (s - s_i*) + q_i*,
//   min_s ||q_l(s) - q_now||^2,  s_{i-1} <= s <= s_{i+1}.
// The report's slide prints the slope as "(q_{i+1} - q_i - 1) / (s_{i+1} -
// s_{i-1})" and the index range as "1 <= s <= N_t"; both are typesetting
// slips for q_{i-1} and the sample index range 0..K-1 (clamped at the ends).

#include <Eigen/Core>
#include <string>
#include <array>
#include <vector>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/core/geometric_path.hpp"
#include "catchopt/problems/least_squares_program.hpp"

namespace catchopt {

enum class PathEstimatorKind {
  kContinuous,  ///< the least-squares problem on the continuous path
  kDiscrete,    ///< the two-step estimator on path samples
};
/// Names in configuration files (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<PathEstimatorKind>, 2> enumNames(PathEstimatorKind) {
  return {{{PathEstimatorKind::kContinuous, "continuous"}, {PathEstimatorKind::kDiscrete, "discrete"}}};
}

struct PathEstimatorOptions {
  PathEstimatorKind kind = PathEstimatorKind::kContinuous;
  /// Weight gamma of the slope residual [rad^2 per (rad/unit s)^2 = 1], >= 0.
  /// Small: the position residual dominates; the slope term only separates
  /// nearby s where the path crosses itself.
  double gamma = 1e-3;
  /// Half-width delta_s of the search bracket about s_old, in (0, 1].
  double search_half_width = 0.05;
  /// Grid points on the bracket from which the Gauss-Newton iteration starts
  /// at the best one (>= 2); guards against a local minimum of a curved path.
  int start_samples = 9;
  /// Gauss-Newton iterations (>= 1); a step below step_tolerance ends them.
  int max_iterations = 20;
  double step_tolerance = 1e-12;
  /// Samples of the discrete estimator's path, s_k = k / (K - 1), >= 3.
  int discrete_samples = 200;

  bool IsValid(std::string* error) const;
};

struct PathEstimate {
  double s = 0.0;           ///< the estimate, in the bracket
  double cost = 0.0;        ///< the objective at s
  int iterations = 0;       ///< Gauss-Newton iterations (continuous)
  int nearest_sample = -1;  ///< i* (discrete)
};

/// The continuous estimator with the dedicated 1-D method. q_now, dq_ds_now:
/// dim path.dof(); s_old in [0, 1]. Throws InputError on wrong sizes or
/// non-finite input.
PathEstimate estimatePathParameter(const GeometricPath& path, const Eigen::VectorXd& q_now,
                                   const Eigen::VectorXd& dq_ds_now, double s_old,
                                   const PathEstimatorOptions& options = {});
/// Scratch of estimatePathParameter(): q, q', q'' of the path, dim
/// path.dof(), sized by the first call.
struct PathEstimatorWorkspace {
  Eigen::VectorXd q, dq, ddq;
};
/// The same on a workspace: no allocation once it has its sizes.
PathEstimate estimatePathParameter(const GeometricPath& path, const Eigen::VectorXd& q_now,
                                   const Eigen::VectorXd& dq_ds_now, double s_old, const PathEstimatorOptions& options,
                                   PathEstimatorWorkspace& workspace);

/// The discrete path: K samples of a path.
struct DiscretePath {
  Eigen::VectorXd s;  ///< dim K, increasing
  Eigen::MatrixXd q;  ///< dof x K
};
/// Samples path at s_k = k / (K - 1). K >= 3.
DiscretePath samplePath(const GeometricPath& path, int num_samples);

/// The report's two-step estimator. q_now: dim dof. Throws InputError on a
/// wrong size or fewer than 3 samples.
PathEstimate estimatePathParameterDiscrete(const DiscretePath& path, const Eigen::VectorXd& q_now);

/// The continuous estimation problem as a NonlinearProgram (see the file
/// comment): 1 variable, no constraints, least squares with residualScale() 2.
/// The exact Hessian needs q'''(s), which GeometricPath does not offer; it is
/// taken by a central difference of q''(s) (step 1e-5, error O(1e-10) for the
/// polynomial paths), so Hessian-based backends see a consistent model.
class PathEstimationProblem : public LeastSquaresProgram {
 public:
  /// path must outlive the problem.
  PathEstimationProblem(const GeometricPath& path, const Eigen::VectorXd& q_now, const Eigen::VectorXd& dq_ds_now,
                        double s_old, const PathEstimatorOptions& options = {});

  std::string name() const override { return "path_estimation"; }
  int numVariables() const override { return 1; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override;
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> gradient) const override;
  const SparsityPattern& hessianStructure() const override { return hessian_structure_; }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                     const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                     Eigen::Ref<Eigen::VectorXd> values) const override;

  double residualScale() const override { return 2.0; }
  int numResiduals() const override { return 2 * dof_; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override;
  const SparsityPattern& residualJacobianStructure() const override { return residual_structure_; }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  const GeometricPath* path_;
  int dof_;
  Eigen::VectorXd q_now_, dq_now_;
  double gamma_, lower_, upper_, s_old_;
  SparsityPattern hessian_structure_, residual_structure_;
  mutable Eigen::VectorXd q_, dq_, ddq_, q2_, dq2_, ddq2_;
};

}  // namespace catchopt
