// The slack-form NLP (evaluation, scaling) and the KKT system of the ipm backend.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ipm_internal.hpp"

namespace catchopt::detail::ipm {

void SlackProblem::setup(const NonlinearProgram& problem) {
  nlp = &problem;
  n = problem.numVariables();
  m = problem.numConstraints();
  x_lower.resize(n);
  x_upper.resize(n);
  g_lower.resize(m);
  g_upper.resize(m);
  row_max.resize(m);
  problem.constraintBounds(g_lower, g_upper);
  slack_of_row.assign(static_cast<std::size_t>(m), -1);
  ns = 0;
  for (int k = 0; k < m; ++k) {
    if (g_lower[k] != g_upper[k]) slack_of_row[static_cast<std::size_t>(k)] = n + ns++;
  }
  nw = n + ns;
  equality_target.resize(m);
  w_lower.resize(nw);
  w_upper.resize(nw);
  has_lower.assign(static_cast<std::size_t>(nw), 0);
  has_upper.assign(static_cast<std::size_t>(nw), 0);
  fixed.assign(static_cast<std::size_t>(nw), 0);
  g.resize(m);
  gradient_x.resize(n);
  jacobian_values.resize(problem.jacobianStructure().size());
  hessian_values.resize(problem.hessianStructure().size());
  unscaled_multipliers.resize(m);
  row_scale.resize(m);
  readBounds();
}

bool SlackProblem::readBounds() {
  nlp->variableBounds(x_lower, x_upper);
  nlp->constraintBounds(g_lower, g_upper);
  for (int k = 0; k < m; ++k) {
    const bool equality = g_lower[k] == g_upper[k];
    if (equality != (slack_of_row[static_cast<std::size_t>(k)] < 0)) return false;
    equality_target[k] = equality ? g_lower[k] : 0.0;
  }
  const double inf = std::numeric_limits<double>::infinity();
  w_lower.setConstant(-inf);
  w_upper.setConstant(inf);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    fixed[u] = x_lower[i] == x_upper[i];
    has_lower[u] = has_upper[u] = 0;
    if (fixed[u]) {
      w_lower[i] = w_upper[i] = x_lower[i];
      continue;
    }
    if (x_lower[i] > -kInfinity) { w_lower[i] = x_lower[i]; has_lower[u] = 1; }
    if (x_upper[i] < kInfinity) { w_upper[i] = x_upper[i]; has_upper[u] = 1; }
  }
  // Slack bounds are set by computeScaling (they carry the row scale).
  computeScaling(Eigen::VectorXd());
  return true;
}

void SlackProblem::computeScaling(const Eigen::Ref<const Eigen::VectorXd>& x) {
  // WB06 eq. (26): scale so that the largest gradient entry at the start is
  // at most 100; never scale up.
  constexpr double kMaxGradient = 100.0;
  objective_scale = 1.0;
  row_scale.setOnes(m);
  if (x.size() == n) {
    nlp->objectiveGradient(x, gradient_x);
    const double largest = gradient_x.lpNorm<Eigen::Infinity>();
    if (std::isfinite(largest) && largest > kMaxGradient) objective_scale = kMaxGradient / largest;
    nlp->jacobianValues(x, jacobian_values);
    row_max.setZero();
    const SparsityPattern& pattern = nlp->jacobianStructure();
    for (int e = 0; e < pattern.size(); ++e) {
      const int k = pattern.rows[static_cast<std::size_t>(e)];
      row_max[k] = std::max(row_max[k], std::abs(jacobian_values[e]));
    }
    for (int k = 0; k < m; ++k) {
      if (std::isfinite(row_max[k]) && row_max[k] > kMaxGradient) row_scale[k] = kMaxGradient / row_max[k];
    }
  }
  for (int k = 0; k < m; ++k) {
    const int j = slack_of_row[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    const auto u = static_cast<std::size_t>(j);
    has_lower[u] = g_lower[k] > -kInfinity;
    has_upper[u] = g_upper[k] < kInfinity;
    w_lower[j] = has_lower[u] ? row_scale[k] * g_lower[k] : -std::numeric_limits<double>::infinity();
    w_upper[j] = has_upper[u] ? row_scale[k] * g_upper[k] : std::numeric_limits<double>::infinity();
  }
}

double SlackProblem::objective(const Eigen::VectorXd& w) const { return objective_scale * nlp->objective(w.head(n)); }

void SlackProblem::objectiveGradient(const Eigen::VectorXd& w, Eigen::VectorXd& gradient) const {
  nlp->objectiveGradient(w.head(n), gradient_x);
  gradient.setZero();
  gradient.head(n) = objective_scale * gradient_x;
  for (int i = 0; i < n; ++i) {
    if (fixed[static_cast<std::size_t>(i)]) gradient[i] = 0.0;
  }
}

void SlackProblem::residual(const Eigen::VectorXd& w, Eigen::VectorXd& c) const {
  nlp->constraints(w.head(n), g);
  for (int k = 0; k < m; ++k) {
    const int j = slack_of_row[static_cast<std::size_t>(k)];
    c[k] = j < 0 ? row_scale[k] * (g[k] - equality_target[k]) : row_scale[k] * g[k] - w[j];
  }
}

void SlackProblem::evaluateJacobian(const Eigen::VectorXd& w) const {
  nlp->jacobianValues(w.head(n), jacobian_values);
  const SparsityPattern& pattern = nlp->jacobianStructure();
  for (int e = 0; e < pattern.size(); ++e) jacobian_values[e] *= row_scale[pattern.rows[static_cast<std::size_t>(e)]];
}

void SlackProblem::evaluateHessian(const Eigen::VectorXd& w, const Eigen::VectorXd& y) const {
  // c_k = d_k g_k (+ affine), so the constraint part is sum_k (d_k y_k) hess g_k.
  unscaled_multipliers = row_scale.cwiseProduct(y);
  nlp->hessianValues(w.head(n), objective_scale, unscaled_multipliers, hessian_values);
}

void SlackProblem::jacobianTransposeTimes(const Eigen::VectorXd& y, Eigen::VectorXd& out) const {
  out.setZero();
  const SparsityPattern& pattern = nlp->jacobianStructure();
  for (int e = 0; e < pattern.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    out[pattern.cols[u]] += jacobian_values[e] * y[pattern.rows[u]];
  }
  for (int k = 0; k < m; ++k) {
    const int j = slack_of_row[static_cast<std::size_t>(k)];
    if (j >= 0) out[j] -= y[k];
  }
  for (int i = 0; i < n; ++i) {
    if (fixed[static_cast<std::size_t>(i)]) out[i] = 0.0;
  }
}

namespace {
/// Index of entry (row, col) in the compressed column-major matrix.
int slotOf(const Eigen::SparseMatrix<double>& matrix, int row, int col) {
  const int* inner = matrix.innerIndexPtr();
  const int begin = matrix.outerIndexPtr()[col], end = matrix.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(inner + begin, inner + end, row) - inner);
}
}  // namespace

void ReusableLdlt::analyse(const SparseMatrix& lower) {
  analyzePattern(lower);
  // P K P^T by the expression Eigen's factorize() uses, once, on a matrix
  // whose values are the positions of K's values: each entry of the result
  // then names its source.
  SparseMatrix positions = lower;
  for (int e = 0; e < positions.nonZeros(); ++e) positions.valuePtr()[e] = static_cast<double>(e);
  permuted_.resize(lower.rows(), lower.cols());
  permuted_.selfadjointView<Eigen::Upper>() = positions.selfadjointView<Eigen::Lower>().twistedBy(m_P);
  source_slot_.resize(static_cast<std::size_t>(permuted_.nonZeros()));
  for (int e = 0; e < permuted_.nonZeros(); ++e) {
    source_slot_[static_cast<std::size_t>(e)] = static_cast<int>(permuted_.valuePtr()[e]);
  }
  work_.resize(lower.rows());
}

void ReusableLdlt::factorizeValues(const SparseMatrix& lower) {
  const double* values = lower.valuePtr();
  double* target = permuted_.valuePtr();
  for (std::size_t e = 0; e < source_slot_.size(); ++e) target[e] = values[source_slot_[e]];
  factorize_preordered<true>(permuted_);
}

void ReusableLdlt::solveInto(const Eigen::VectorXd& rhs, Eigen::VectorXd& sol) {
  // SimplicialCholeskyBase::_solve_impl, with the permutations out of place.
  if (m_info != Eigen::Success) return;
  if (m_P.size() > 0) {
    work_ = m_P * rhs;
  } else {
    work_ = rhs;
  }
  if (m_matrix.nonZeros() > 0) matrixL().solveInPlace(work_);
  if (m_diag.size() > 0) work_ = m_diag.asDiagonal().inverse() * work_;
  if (m_matrix.nonZeros() > 0) matrixU().solveInPlace(work_);
  if (m_P.size() > 0) {
    sol = m_Pinv * work_;
  } else {
    sol = work_;
  }
}

void KktSystem::setup(const SlackProblem& problem) {
  nw_ = problem.nw;
  m_ = problem.m;
  const int size = nw_ + m_;
  const SparsityPattern& hessian = problem.nlp->hessianStructure();
  const SparsityPattern& jacobian = problem.nlp->jacobianStructure();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(hessian.size() + jacobian.size() + problem.ns + size));
  auto lower = [](int r, int c) { return r >= c ? std::pair{r, c} : std::pair{c, r}; };
  for (int e = 0; e < hessian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    const auto [r, c] = lower(hessian.rows[u], hessian.cols[u]);
    entries.emplace_back(r, c, 0.0);
  }
  for (int e = 0; e < jacobian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    entries.emplace_back(nw_ + jacobian.rows[u], jacobian.cols[u], 0.0);
  }
  for (int k = 0; k < m_; ++k) {
    const int j = problem.slack_of_row[static_cast<std::size_t>(k)];
    if (j >= 0) entries.emplace_back(nw_ + k, j, 0.0);
  }
  for (int i = 0; i < size; ++i) entries.emplace_back(i, i, 0.0);
  matrix_.resize(size, size);
  matrix_.setFromTriplets(entries.begin(), entries.end());
  matrix_.makeCompressed();
  hessian_slot_.resize(static_cast<std::size_t>(hessian.size()));
  for (int e = 0; e < hessian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    const auto [r, c] = lower(hessian.rows[u], hessian.cols[u]);
    hessian_slot_[u] = slotOf(matrix_, r, c);
  }
  jacobian_slot_.resize(static_cast<std::size_t>(jacobian.size()));
  for (int e = 0; e < jacobian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    jacobian_slot_[u] = slotOf(matrix_, nw_ + jacobian.rows[u], jacobian.cols[u]);
  }
  slack_slot_.assign(static_cast<std::size_t>(m_), -1);
  for (int k = 0; k < m_; ++k) {
    const int j = problem.slack_of_row[static_cast<std::size_t>(k)];
    if (j >= 0) slack_slot_[static_cast<std::size_t>(k)] = slotOf(matrix_, nw_ + k, j);
  }
  diagonal_slot_.resize(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) diagonal_slot_[static_cast<std::size_t>(i)] = slotOf(matrix_, i, i);
  ldlt_.analyse(matrix_);
  residual_.resize(size);
  correction_.resize(size);
  product_.resize(size);
  hessian_used_.resize(static_cast<std::size_t>(hessian.size()));
  jacobian_used_.resize(static_cast<std::size_t>(jacobian.size()));
  refreshUsage(problem);
}

void KktSystem::refreshUsage(const SlackProblem& problem) {
  const SparsityPattern& hessian = problem.nlp->hessianStructure();
  const SparsityPattern& jacobian = problem.nlp->jacobianStructure();
  for (int e = 0; e < hessian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    hessian_used_[u] = !problem.fixed[static_cast<std::size_t>(hessian.rows[u])] &&
                       !problem.fixed[static_cast<std::size_t>(hessian.cols[u])];
  }
  for (int e = 0; e < jacobian.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    jacobian_used_[u] = !problem.fixed[static_cast<std::size_t>(jacobian.cols[u])];
  }
}

FactorStatus KktSystem::factorize(const SlackProblem& problem, const Eigen::VectorXd& sigma, double delta_w,
                                  double delta_c) {
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  for (std::size_t e = 0; e < hessian_slot_.size(); ++e) {
    if (hessian_used_[e]) values[hessian_slot_[e]] += problem.hessian_values[static_cast<int>(e)];
  }
  for (std::size_t e = 0; e < jacobian_slot_.size(); ++e) {
    if (jacobian_used_[e]) values[jacobian_slot_[e]] += problem.jacobian_values[static_cast<int>(e)];
  }
  for (std::size_t k = 0; k < slack_slot_.size(); ++k) {
    if (slack_slot_[k] >= 0) values[slack_slot_[k]] = -1.0;
  }
  for (int i = 0; i < nw_; ++i) {
    const int slot = diagonal_slot_[static_cast<std::size_t>(i)];
    if (problem.fixed[static_cast<std::size_t>(i)]) {
      values[slot] = 1.0;  // the step of a fixed variable is zero
    } else {
      values[slot] += sigma[i] + delta_w;
    }
  }
  for (int k = 0; k < m_; ++k) values[diagonal_slot_[static_cast<std::size_t>(nw_ + k)]] = -delta_c;
  ldlt_.factorizeValues(matrix_);
  if (ldlt_.info() != Eigen::Success) return FactorStatus::kSingular;
  // Sylvester's law of inertia: the signs of D are the signs of K's
  // eigenvalues; the step is a descent direction of the barrier problem
  // only when W + Sigma is positive definite on the null space of A,
  // i.e. K has nw positive and m negative eigenvalues (WB06 sec. 3.1).
  const Eigen::VectorXd& d = ldlt_.pivots();
  int positive = 0, negative = 0;
  for (int i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i]) || d[i] == 0.0) return FactorStatus::kSingular;
    (d[i] > 0.0 ? positive : negative)++;
  }
  return positive == nw_ && negative == m_ ? FactorStatus::kOk : FactorStatus::kWrongInertia;
}

void KktSystem::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& sol) {
  ldlt_.solveInto(rhs, sol);
  // Iterative refinement against the factorized matrix: the regularized
  // quasi-definite factorization is stable but loses digits when pivots are small.
  for (int step = 0; step < 2; ++step) {
    product_.noalias() = matrix_.selfadjointView<Eigen::Lower>() * sol;
    residual_ = rhs - product_;
    ldlt_.solveInto(residual_, correction_);
    sol += correction_;
  }
}

double KktSystem::primalCurvature(const Eigen::VectorXd& dw) {
  residual_.setZero();
  residual_.head(nw_) = dw;
  product_.noalias() = matrix_.selfadjointView<Eigen::Lower>() * residual_;
  return residual_.dot(product_);
}

}  // namespace catchopt::detail::ipm
