// Feasibility restoration of the ipm backend (WB06 sec. 3.3).
//
// When the line search cannot find an acceptable step, the iteration
// leaves the barrier problem and minimizes the constraint violation alone,
// close to where it stopped (WB06 eq. 30):
//
//   min  rho sum_k (p_k + n_k) + zeta / 2 sum_i (D_i (x_i - x_R,i))^2
//   s.t. g_L,k <= d_k g_k(x) - p_k + n_k <= g_U,k  (row scale d as in the
//        main iteration),  x_L <= x <= x_U,  p, n >= 0,
//
// with rho = 1000, zeta = sqrt(mu) and D_i = min(1, 1 / |x_R,i|). It is a
// NonlinearProgram of its own, solved by the same interior-point iteration
// (without a restoration of its own). The l1 penalty is exact: when the
// rows can be satisfied near x_R, its optimum has p = n = 0 and the main
// iteration goes on from there; when its optimum keeps p + n > 0, that
// point is a stationary point of the l1 violation: the problem is locally
// infeasible, which is the only case the backend reports as infeasible.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ipm_internal.hpp"

namespace catchopt::detail::ipm {

namespace {

class RestorationProblem final : public NonlinearProgram {
 public:
  RestorationProblem(const NonlinearProgram& nlp, const Eigen::VectorXd& row_scale, const Eigen::VectorXd& x_reference,
                     double rho, double zeta)
      : nlp_(nlp), d_(row_scale), x_ref_(x_reference), rho_(rho), zeta_(zeta) {
    n_ = nlp.numVariables();
    m_ = nlp.numConstraints();
    weight_.resize(n_);
    for (int i = 0; i < n_; ++i) weight_[i] = std::pow(std::min(1.0, 1.0 / std::max(1e-300, std::abs(x_ref_[i]))), 2);
    const SparsityPattern& jacobian = nlp.jacobianStructure();
    jacobian_ = jacobian;
    for (int k = 0; k < m_; ++k) {
      jacobian_.rows.push_back(k);
      jacobian_.cols.push_back(n_ + k);
      jacobian_.rows.push_back(k);
      jacobian_.cols.push_back(n_ + m_ + k);
    }
    hessian_ = nlp.hessianStructure();
    for (int i = 0; i < n_; ++i) {
      hessian_.rows.push_back(i);
      hessian_.cols.push_back(i);
    }
    inner_jacobian_.resize(jacobian.size());
    inner_hessian_.resize(nlp.hessianStructure().size());
    g_.resize(m_);
    scaled_multipliers_.resize(m_);
  }

  std::string name() const override { return nlp_.name() + "/restoration"; }
  int numVariables() const override { return n_ + 2 * m_; }
  int numConstraints() const override { return m_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    nlp_.variableBounds(lower.head(n_), upper.head(n_));
    lower.tail(2 * m_).setZero();
    upper.tail(2 * m_).setConstant(kInfinity);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    nlp_.constraintBounds(lower, upper);
    for (int k = 0; k < m_; ++k) {
      if (lower[k] > -kInfinity) lower[k] *= d_[k];
      if (upper[k] < kInfinity) upper[k] *= d_[k];
    }
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override {
    x0.setZero();
    x0.head(n_) = x_ref_;
  }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    const Eigen::VectorXd dx = x.head(n_) - x_ref_;
    return rho_ * x.tail(2 * m_).sum() + 0.5 * zeta_ * dx.cwiseProduct(dx).dot(weight_);
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> gradient) const override {
    gradient.head(n_) = zeta_ * weight_.cwiseProduct(x.head(n_) - x_ref_);
    gradient.tail(2 * m_).setConstant(rho_);
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override {
    nlp_.constraints(x.head(n_), g_);
    values = d_.cwiseProduct(g_) - x.segment(n_, m_) + x.tail(m_);
  }
  const SparsityPattern& jacobianStructure() const override { return jacobian_; }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override {
    nlp_.jacobianValues(x.head(n_), inner_jacobian_);
    const SparsityPattern& inner = nlp_.jacobianStructure();
    for (int e = 0; e < inner.size(); ++e) values[e] = d_[inner.rows[static_cast<std::size_t>(e)]] * inner_jacobian_[e];
    for (int k = 0; k < m_; ++k) {
      values[inner.size() + 2 * k] = -1.0;
      values[inner.size() + 2 * k + 1] = 1.0;
    }
  }
  const SparsityPattern& hessianStructure() const override { return hessian_; }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                     const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                     Eigen::Ref<Eigen::VectorXd> values) const override {
    // The original objective is absent: only the rows' curvature, d_k y_k hess g_k.
    scaled_multipliers_ = d_.cwiseProduct(multipliers);
    nlp_.hessianValues(x.head(n_), 0.0, scaled_multipliers_, inner_hessian_);
    const int inner = static_cast<int>(inner_hessian_.size());
    values.head(inner) = inner_hessian_;
    values.tail(n_) = objective_factor * zeta_ * weight_;
  }

  /// p and n that put row k exactly on its nearest bound at x_R (WB06 eq. 33).
  void initialPenalties(double mu, Eigen::Ref<Eigen::VectorXd> w) const {
    Eigen::VectorXd lower(m_), upper(m_);
    constraintBounds(lower, upper);
    nlp_.constraints(x_ref_, g_);
    for (int k = 0; k < m_; ++k) {
      const double value = d_[k] * g_[k];
      const double c = value - std::clamp(value, lower[k], upper[k]);  // p - n must equal c
      const double half = (mu - rho_ * c) / (2.0 * rho_);
      const double negative = half + std::sqrt(half * half + mu * c / (2.0 * rho_));
      w[n_ + m_ + k] = negative;
      w[n_ + k] = c + negative;
    }
  }

 private:
  const NonlinearProgram& nlp_;
  Eigen::VectorXd d_, x_ref_, weight_;
  double rho_, zeta_;
  int n_ = 0, m_ = 0;
  SparsityPattern jacobian_, hessian_;
  mutable Eigen::VectorXd inner_jacobian_, inner_hessian_, g_, scaled_multipliers_;
};

}  // namespace

double rowViolation(const NonlinearProgram& problem, const Eigen::VectorXd& x) {
  const int m = problem.numConstraints();
  Eigen::VectorXd g(m), lower(m), upper(m);
  problem.constraints(x, g);
  problem.constraintBounds(lower, upper);
  double violation = 0.0;
  for (int k = 0; k < m; ++k) violation = std::max({violation, lower[k] - g[k], g[k] - upper[k]});
  return std::isfinite(violation) ? violation : std::numeric_limits<double>::infinity();
}

RestorationOutcome restoreFeasibility(const NonlinearProgram& problem, const Eigen::VectorXd& row_scale,
                                      const Eigen::VectorXd& x, double mu, const IpmSettings& settings) {
  constexpr double kRho = 1000.0;
  RestorationOutcome outcome;
  RestorationProblem restoration(problem, row_scale, x, kRho, std::sqrt(mu));
  const int n = problem.numVariables();
  Eigen::VectorXd start(restoration.numVariables());
  start.head(n) = x;
  restoration.initialPenalties(mu, start);

  IpmSettings inner = settings;
  inner.allow_restoration = false;
  inner.warm = false;
  // The current point is already inside its bounds: push only a little so
  // that the restoration starts where the main iteration stopped.
  inner.options.bound_push = 1e-8;
  inner.mu_init = std::max(mu, 1e-8);
  const Eigen::VectorXd none;
  const IpmOutcome result = runInteriorPoint(restoration, inner, start, none, none, none);
  outcome.iterations = result.iterations;
  if (result.x.size() != restoration.numVariables()) {
    outcome.message = "restoration phase failed: " + result.message;
    return outcome;
  }
  outcome.x = result.x.head(n);
  outcome.violation = rowViolation(problem, outcome.x);
  if (result.kind != IpmOutcome::Kind::kOptimal) {
    outcome.message = "restoration phase did not converge: " + result.message;
    return outcome;
  }
  if (outcome.violation <= settings.options.constraint_violation_tolerance) {
    outcome.kind = RestorationOutcome::Kind::kFeasiblePoint;
    outcome.message = "restored";
  } else if (outcome.violation > std::sqrt(settings.options.constraint_violation_tolerance)) {
    outcome.kind = RestorationOutcome::Kind::kLocallyInfeasible;
    outcome.message = "the constraint violation has a local minimum " + std::to_string(outcome.violation) +
                      " (restoration phase converged)";
  } else {
    // Between the two tolerances: closer to feasible than the certificate
    // allows, but not within the tolerance: go on from there.
    outcome.kind = RestorationOutcome::Kind::kFeasiblePoint;
    outcome.message = "restored to violation " + std::to_string(outcome.violation);
  }
  return outcome;
}

}  // namespace catchopt::detail::ipm
