// Path-parameter estimators (path_estimator.hpp).
#include "catchopt/control/path_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "catchopt/core/error.hpp"

namespace catchopt {

bool PathEstimatorOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!(std::isfinite(gamma) && gamma >= 0.0)) return fail("gamma must be >= 0");
  if (!(std::isfinite(search_half_width) && search_half_width > 0.0 && search_half_width <= 1.0))
    return fail("search_half_width must be in (0, 1]");
  if (start_samples < 2) return fail("start_samples must be >= 2");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(std::isfinite(step_tolerance) && step_tolerance > 0.0)) return fail("step_tolerance must be > 0");
  if (discrete_samples < 3) return fail("discrete_samples must be >= 3");
  return true;
}

namespace {

void checkInput(const GeometricPath& path, const Eigen::VectorXd& q_now, const Eigen::VectorXd& dq_ds_now,
                double s_old, const PathEstimatorOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("path estimator: " + error);
  if (q_now.size() != path.dof() || dq_ds_now.size() != path.dof())
    throw InputError("path estimator: q and dq/ds must have dim " + std::to_string(path.dof()));
  if (!q_now.allFinite() || !dq_ds_now.allFinite() || !std::isfinite(s_old) || s_old < 0.0 || s_old > 1.0)
    throw InputError("path estimator: non-finite state or s_old outside [0, 1]");
}

// Residual of the continuous problem at s, its derivative, and the cost.
struct Evaluator {
  const GeometricPath& path;
  const Eigen::VectorXd& q_now;
  const Eigen::VectorXd& dq_now;
  double gamma;
  Eigen::VectorXd &q, &dq, &ddq;

  Evaluator(const GeometricPath& p, const Eigen::VectorXd& qn, const Eigen::VectorXd& dn, double g,
            PathEstimatorWorkspace& workspace)
      : path(p), q_now(qn), dq_now(dn), gamma(g), q(workspace.q), dq(workspace.dq), ddq(workspace.ddq) {
    for (Eigen::VectorXd* v : {&q, &dq, &ddq}) v->resize(p.dof());
  }

  double cost(double s) {
    path.evaluate(s, q, dq, ddq);
    return (q - q_now).squaredNorm() + gamma * (dq - dq_now).squaredNorm();
  }
  // Gauss-Newton step -J^T r / J^T J at s (path already evaluated at s).
  double gaussNewtonStep() const {
    const double jtr = dq.dot(q - q_now) + gamma * ddq.dot(dq - dq_now);
    const double jtj = dq.squaredNorm() + gamma * ddq.squaredNorm();
    return jtj > 0.0 ? -jtr / jtj : 0.0;
  }
};

}  // namespace

PathEstimate estimatePathParameter(const GeometricPath& path, const Eigen::VectorXd& q_now,
                                   const Eigen::VectorXd& dq_ds_now, double s_old,
                                   const PathEstimatorOptions& options) {
  PathEstimatorWorkspace workspace;
  return estimatePathParameter(path, q_now, dq_ds_now, s_old, options, workspace);
}

PathEstimate estimatePathParameter(const GeometricPath& path, const Eigen::VectorXd& q_now,
                                   const Eigen::VectorXd& dq_ds_now, double s_old, const PathEstimatorOptions& options,
                                   PathEstimatorWorkspace& workspace) {
  checkInput(path, q_now, dq_ds_now, s_old, options);
  const double lower = std::max(0.0, s_old - options.search_half_width);
  const double upper = std::min(1.0, s_old + options.search_half_width);
  Evaluator eval(path, q_now, dq_ds_now, options.gamma, workspace);

  // Start at the best of a few samples of the bracket: the cost need not be
  // unimodal on it (a curved path comes back towards q_now).
  PathEstimate best;
  best.s = s_old;
  best.cost = eval.cost(s_old);
  for (int k = 0; k < options.start_samples; ++k) {
    const double s = lower + (upper - lower) * k / (options.start_samples - 1);
    const double c = eval.cost(s);
    if (c < best.cost) best = {s, c, 0, -1};
  }

  // Projected Gauss-Newton with halving line search; exact (quadratic
  // convergence) where the state lies on the path (zero residual).
  double s = best.s, cost = eval.cost(s);
  for (int it = 0; it < options.max_iterations; ++it) {
    const double step = eval.gaussNewtonStep();
    double trial = std::clamp(s + step, lower, upper);
    double delta = trial - s;
    if (std::abs(delta) < options.step_tolerance) break;
    double trial_cost = eval.cost(trial);
    int halvings = 0;
    while (trial_cost > cost && halvings < 30) {
      delta *= 0.5;
      trial = s + delta;
      trial_cost = eval.cost(trial);
      ++halvings;
    }
    best.iterations = it + 1;
    if (trial_cost > cost) {
      eval.cost(s);
      break;
    }
    s = trial;
    cost = trial_cost;
    if (std::abs(delta) < options.step_tolerance) break;
  }
  best.s = s;
  best.cost = cost;
  return best;
}

DiscretePath samplePath(const GeometricPath& path, int num_samples) {
  if (num_samples < 3) throw InputError("discrete path: needs >= 3 samples");
  DiscretePath out;
  out.s.resize(num_samples);
  out.q.resize(path.dof(), num_samples);
  Eigen::VectorXd q(path.dof()), dq(path.dof()), ddq(path.dof());
  for (int k = 0; k < num_samples; ++k) {
    out.s[k] = static_cast<double>(k) / (num_samples - 1);
    path.evaluate(out.s[k], q, dq, ddq);
    out.q.col(k) = q;
  }
  return out;
}

PathEstimate estimatePathParameterDiscrete(const DiscretePath& path, const Eigen::VectorXd& q_now) {
  const int K = static_cast<int>(path.s.size());
  if (K < 3 || path.q.cols() != K) throw InputError("discrete path: needs >= 3 samples, q with one column each");
  if (q_now.size() != path.q.rows() || !q_now.allFinite())
    throw InputError("discrete path estimator: q must be finite, dim " + std::to_string(path.q.rows()));
  // Step 1: nearest sample.
  PathEstimate out;
  Eigen::Index nearest = 0;
  (path.q.colwise() - q_now).colwise().squaredNorm().minCoeff(&nearest);
  const int i = static_cast<int>(nearest);
  const int lo = std::max(0, i - 1), hi = std::min(K - 1, i + 1);
  // Step 2: the line through the neighbours' chord, anchored at sample i,
  // minimised in closed form and clamped to [s_{i-1}, s_{i+1}].
  const Eigen::VectorXd slope = (path.q.col(hi) - path.q.col(lo)) / (path.s[hi] - path.s[lo]);
  const double slope2 = slope.squaredNorm();
  double s = path.s[i];
  if (slope2 > 0.0) s += slope.dot(q_now - path.q.col(i)) / slope2;
  s = std::clamp(s, path.s[lo], path.s[hi]);
  out.s = s;
  out.cost = (slope * (s - path.s[i]) + path.q.col(i) - q_now).squaredNorm();
  out.nearest_sample = i;
  return out;
}

// ---- PathEstimationProblem ----

PathEstimationProblem::PathEstimationProblem(const GeometricPath& path, const Eigen::VectorXd& q_now,
                                             const Eigen::VectorXd& dq_ds_now, double s_old,
                                             const PathEstimatorOptions& options)
    : path_(&path), dof_(path.dof()), q_now_(q_now), dq_now_(dq_ds_now), gamma_(options.gamma) {
  checkInput(path, q_now, dq_ds_now, s_old, options);
  s_old_ = s_old;
  lower_ = std::max(0.0, s_old - options.search_half_width);
  upper_ = std::min(1.0, s_old + options.search_half_width);
  hessian_structure_.rows = {0};
  hessian_structure_.cols = {0};
  for (int k = 0; k < 2 * dof_; ++k) {
    residual_structure_.rows.push_back(k);
    residual_structure_.cols.push_back(0);
  }
  for (Eigen::VectorXd* v : {&q_, &dq_, &ddq_, &q2_, &dq2_, &ddq2_}) v->resize(dof_);
}

void PathEstimationProblem::variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  lower[0] = lower_;
  upper[0] = upper_;
}

void PathEstimationProblem::startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const { x0[0] = s_old_; }

double PathEstimationProblem::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  path_->evaluate(x[0], q_, dq_, ddq_);
  return (q_ - q_now_).squaredNorm() + gamma_ * (dq_ - dq_now_).squaredNorm();
}

void PathEstimationProblem::objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                              Eigen::Ref<Eigen::VectorXd> gradient) const {
  path_->evaluate(x[0], q_, dq_, ddq_);
  gradient[0] = 2.0 * (dq_.dot(q_ - q_now_) + gamma_ * ddq_.dot(dq_ - dq_now_));
}

void PathEstimationProblem::hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                                          const Eigen::Ref<const Eigen::VectorXd>&,
                                          Eigen::Ref<Eigen::VectorXd> values) const {
  // f'' = 2 (|q'|^2 + (q - q_now).q'' + gamma (|q''|^2 + (q' - dq_now).q''')),
  // q''' by a central difference of q'' (kept inside [0, 1]).
  const double h = 1e-5;
  const double s = x[0];
  const double sp = std::min(1.0, s + h), sm = std::max(0.0, s - h);
  path_->evaluate(sp, q2_, dq2_, ddq2_);
  Eigen::VectorXd dddq = ddq2_;
  path_->evaluate(sm, q2_, dq2_, ddq2_);
  dddq = (dddq - ddq2_) / (sp - sm);
  path_->evaluate(s, q_, dq_, ddq_);
  const double hess = 2.0 * (dq_.squaredNorm() + (q_ - q_now_).dot(ddq_) +
                             gamma_ * (ddq_.squaredNorm() + (dq_ - dq_now_).dot(dddq)));
  values[0] = objective_factor * hess;
}

void PathEstimationProblem::residuals(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::VectorXd> values) const {
  path_->evaluate(x[0], q_, dq_, ddq_);
  values.head(dof_) = q_ - q_now_;
  values.tail(dof_) = std::sqrt(gamma_) * (dq_ - dq_now_);
}

void PathEstimationProblem::residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                   Eigen::Ref<Eigen::VectorXd> values) const {
  path_->evaluate(x[0], q_, dq_, ddq_);
  values.head(dof_) = dq_;
  values.tail(dof_) = std::sqrt(gamma_) * ddq_;
}

}  // namespace catchopt
