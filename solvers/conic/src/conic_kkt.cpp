// The reduced KKT system of the conic backend (conic_internal.hpp): with
// H = W^T W, the Newton system [[0, G^T], [G, -H]] (dx, dz) = (r_x, r_z)
// reduces to M dx = r_x + G^T H^-1 r_z, M = G^T H^-1 G, dz = H^-1 (G dx - r_z)
// (CVXOPT sec. 5, its 'chol' KKT solver). M is banded in the stage order but
// for the coupling rows, which enter as U Omega U^T (Sherman-Morrison-Woodbury).
#include <algorithm>
#include <cmath>

#include "conic_internal.hpp"

namespace catchopt::detail::conic {

namespace {
/// Smallest pivot of the banded Cholesky, relative to the diagonal entry.
constexpr double kPivotFloor = 1e-14;
}  // namespace

void ConstraintMatrix::setup(const ConicProgram& program) {
  const auto& G = program.G;
  const int m = static_cast<int>(G.rows()), n = static_cast<int>(G.cols()), nnz = static_cast<int>(G.nonZeros());
  const int* outer = G.outerIndexPtr();
  const int* inner = G.innerIndexPtr();
  const auto width = static_cast<std::size_t>(kRowWidth);
  padded_col_.assign(static_cast<std::size_t>(m) * width, 0);
  padded_source_.assign(static_cast<std::size_t>(m) * width, -1);
  padded_value_.assign(static_cast<std::size_t>(m) * width, 0.0);
  long_rows_.clear();
  long_outer_.assign(1, 0);
  long_col_.clear();
  long_source_.clear();
  for (int r = 0; r < m; ++r) {
    const int count = outer[r + 1] - outer[r];
    if (count > kRowWidth) {
      long_rows_.push_back(r);
      for (int e = outer[r]; e < outer[r + 1]; ++e) {
        long_col_.push_back(inner[e]);
        long_source_.push_back(e);
      }
      long_outer_.push_back(static_cast<int>(long_col_.size()));
      continue;
    }
    const std::size_t first = static_cast<std::size_t>(r) * width;
    for (int k = 0; k < kRowWidth; ++k) {
      const bool present = k < count;
      padded_col_[first + static_cast<std::size_t>(k)] = count > 0 ? inner[outer[r] + (present ? k : 0)] : 0;
      padded_source_[first + static_cast<std::size_t>(k)] = present ? outer[r] + k : -1;
    }
  }
  long_value_.assign(long_source_.size(), 0.0);
  outer_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int e = 0; e < nnz; ++e) ++outer_[static_cast<std::size_t>(inner[e]) + 1];
  for (int j = 0; j < n; ++j) outer_[static_cast<std::size_t>(j) + 1] += outer_[static_cast<std::size_t>(j)];
  row_.assign(static_cast<std::size_t>(nnz), 0);
  source_.assign(static_cast<std::size_t>(nnz), 0);
  value_.assign(static_cast<std::size_t>(nnz), 0.0);
  std::vector<int> next(outer_.begin(), outer_.end() - 1);
  for (int r = 0; r < m; ++r) {
    for (int e = outer[r]; e < outer[r + 1]; ++e) {
      const auto slot = static_cast<std::size_t>(next[static_cast<std::size_t>(inner[e])]++);
      row_[slot] = r;
      source_[slot] = e;
    }
  }
  refresh(program);
}

void ConstraintMatrix::refresh(const ConicProgram& program) {
  const double* value = program.G.valuePtr();
  for (std::size_t e = 0; e < padded_value_.size(); ++e) {
    padded_value_[e] = padded_source_[e] >= 0 ? value[padded_source_[e]] : 0.0;
  }
  for (std::size_t e = 0; e < long_value_.size(); ++e) long_value_[e] = value[long_source_[e]];
  for (std::size_t e = 0; e < value_.size(); ++e) value_[e] = value[source_[e]];
}

void ConstraintMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const double* xp = x.data();
  const int* col = padded_col_.data();
  const double* value = padded_value_.data();
  const auto m = static_cast<int>(y.size());
  for (int r = 0; r < m; ++r, col += kRowWidth, value += kRowWidth) {
    double sum = 0.0;
    for (int k = 0; k < kRowWidth; ++k) sum += value[k] * xp[col[k]];
    y[r] = sum;
  }
  for (std::size_t k = 0; k < long_rows_.size(); ++k) {
    double sum = 0.0;
    for (int e = long_outer_[k]; e < long_outer_[k + 1]; ++e) {
      sum += long_value_[static_cast<std::size_t>(e)] * xp[long_col_[static_cast<std::size_t>(e)]];
    }
    y[long_rows_[k]] = sum;
  }
}

void ConstraintMatrix::multiplyTransposed(const Eigen::VectorXd& z, Eigen::VectorXd& y) const {
  forEachColumnSum(z, [&](int j, double sum) { y[j] = sum; });
}

void ConstraintMatrix::multiplyTransposedAdd(const Eigen::VectorXd& z, double scale, const Eigen::VectorXd& add,
                                             Eigen::VectorXd& y) const {
  forEachColumnSum(z, [&](int j, double sum) { y[j] = sum + scale * add[j]; });
}

void BandedKkt::setup(const ConicProgram& program, const ConeScaling& cones) {
  n_ = program.numVariables();
  const int m = program.numRows();
  coupling_ = program.coupling_rows;
  std::vector<char> is_coupling(static_cast<std::size_t>(m), 0);
  for (const int r : coupling_) is_coupling[static_cast<std::size_t>(r)] = 1;
  blocks_.clear();
  for (int r = 0; r < cones.numLinear(); ++r) {
    if (!is_coupling[static_cast<std::size_t>(r)]) blocks_.push_back({r, 1, -1});
  }
  for (int k = 0; k < cones.numCones(); ++k) blocks_.push_back({cones.coneBegin(k), cones.coneDim(k), k});
  layOutBlocks(program);
  band_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(p_ + 1), 0.0);
  diagonal_.assign(static_cast<std::size_t>(n_), 0.0);
  pivot_inverse_.assign(static_cast<std::size_t>(n_), 0.0);
  std::size_t largest = 1;
  for (const Block& block : blocks_) {
    largest = std::max(largest, static_cast<std::size_t>(block.num_rows) * static_cast<std::size_t>(block.num_cols + 1));
  }
  local_.assign(largest, 0.0);
  // Every block's pairs (a, b), b <= a, and their place in the band.
  pair_slot_.clear();
  for (Block& block : blocks_) {
    block.pair_begin = static_cast<int>(pair_slot_.size());
    const int* cols = cols_.data() + block.col_begin;
    for (int a = 0; a < block.num_cols; ++a) {
      for (int b = 0; b <= a; ++b) pair_slot_.push_back(cols[a] * (p_ + 1) + (cols[a] - cols[b]));
    }
  }
  const auto k = static_cast<Eigen::Index>(coupling_.size());
  coupling_u_.setZero(n_, k);
  coupling_v_.setZero(n_, k);
  capacitance_.setZero(k, k);
  coupling_work_.setZero(k);
  gx_.setZero(m);
  scaled_.setZero(m);
  residual_.setZero(n_);
  correction_.setZero(n_);
  refresh(program);
}

void BandedKkt::layOutBlocks(const ConicProgram& program) {
  const auto& G = program.G;
  p_ = 0;
  cols_.clear();
  int g_size = 0;
  for (Block& block : blocks_) {
    block.col_begin = static_cast<int>(cols_.size());
    for (int r = block.first_row; r < block.first_row + block.num_rows; ++r) {
      for (int e = G.outerIndexPtr()[r]; e < G.outerIndexPtr()[r + 1]; ++e) cols_.push_back(G.innerIndexPtr()[e]);
    }
    const auto first = cols_.begin() + block.col_begin;
    std::sort(first, cols_.end());
    cols_.erase(std::unique(first, cols_.end()), cols_.end());
    block.num_cols = static_cast<int>(cols_.size()) - block.col_begin;
    block.g_begin = g_size;
    g_size += block.num_rows * block.num_cols;
    if (block.num_cols > 0) p_ = std::max(p_, cols_.back() - cols_[static_cast<std::size_t>(block.col_begin)]);
  }
  g_.assign(static_cast<std::size_t>(g_size), 0.0);
}

void BandedKkt::refresh(const ConicProgram& program) {
  const auto& G = program.G;
  std::fill(g_.begin(), g_.end(), 0.0);
  for (const Block& block : blocks_) {
    const int* cols = cols_.data() + block.col_begin;
    double* g = g_.data() + block.g_begin;
    for (int r = 0; r < block.num_rows; ++r) {
      const int row = block.first_row + r;
      for (int e = G.outerIndexPtr()[row]; e < G.outerIndexPtr()[row + 1]; ++e) {
        const auto c = std::lower_bound(cols, cols + block.num_cols, G.innerIndexPtr()[e]) - cols;
        g[r * block.num_cols + c] = G.valuePtr()[e];
      }
    }
  }
  for (std::size_t j = 0; j < coupling_.size(); ++j) {
    const int row = coupling_[j];
    coupling_u_.col(static_cast<Eigen::Index>(j)).setZero();
    for (int e = G.outerIndexPtr()[row]; e < G.outerIndexPtr()[row + 1]; ++e) {
      coupling_u_(G.innerIndexPtr()[e], static_cast<Eigen::Index>(j)) = G.valuePtr()[e];
    }
  }
}

template <int Q>
void BandedKkt::addScaledConeBlock(const ConeScaling& cones, const Block& block, double* band) {
  const int nc = block.num_cols, q = fixedOr<Q>(block.num_rows);
  const double* g = g_.data() + block.g_begin;
  const int* slot = pair_slot_.data() + block.pair_begin;
  const double* wbar = cones.coneWbar(block.cone);
  const double eta_inv = cones.coneEtaInv(block.cone);
  // Column c of the scaled block, W^-1 G_b[:, c], into t (q x nc, column-major).
  double* t = local_.data();
  double* column = t + static_cast<std::ptrdiff_t>(q) * nc;
  for (int c = 0; c < nc; ++c) {
    for (int r = 0; r < q; ++r) column[r] = g[r * nc + c];
    coneWinv<Q>(wbar, eta_inv, q, column, t + static_cast<std::ptrdiff_t>(c) * q);
  }
  for (int a = 0; a < nc; ++a) {
    for (int b = 0; b <= a; ++b) {
      double sum = 0.0;
      for (int r = 0; r < q; ++r) sum += t[a * q + r] * t[b * q + r];
      band[*slot++] += sum;
    }
  }
}

void BandedKkt::assembleBand(const ConeScaling& cones) {
  // M = sum over blocks of (W^-1 G_b)^T (W^-1 G_b): the scaled block is
  // formed first (CVXOPT sec. 5.1), so that W's condition is not squared.
  std::fill(band_.begin(), band_.end(), 0.0);
  double* band = band_.data();
  for (const Block& block : blocks_) {
    const int nc = block.num_cols;
    if (nc == 0) continue;
    if (block.cone < 0) {
      const double* g = g_.data() + block.g_begin;
      const int* slot = pair_slot_.data() + block.pair_begin;
      const double w = cones.orthantW(block.first_row), omega = 1.0 / (w * w);
      for (int a = 0; a < nc; ++a) {
        const double ga = omega * g[a];
        for (int b = 0; b <= a; ++b) band[*slot++] += ga * g[b];
      }
      continue;
    }
    withConeDimension(block.num_rows,
                      [&](auto fixed) { addScaledConeBlock<decltype(fixed)::value>(cones, block, band); });
  }
}

// Banded Cholesky M = L L^T in place (Golub and Van Loan, alg. 4.3.5),
// keeping 1 / L_jj for the solves. P: the bandwidth if fixed (withFixedSize),
// so that away from the ends (p <= j < n - p) every loop has a fixed trip
// count; the operations and their order are those of the run-time loops.
template <int P>
bool BandedKkt::factorBand() {
  const int p = fixedOr<P>(p_);
  // L(j, j) from the pivot's sum. Dynamic regularization (ECOS sec. 5.2): a
  // pivot lost to cancellation is replaced by a small positive one; the
  // refinement against the true system removes the perturbation.
  const auto pivot = [&](int j, double sum) {
    if (!std::isfinite(sum)) return false;
    const double floor = kPivotFloor * std::max(diagonal_[static_cast<std::size_t>(j)], 1e-12);
    band(j, j) = std::sqrt(std::max(sum, floor));
    pivot_inverse_[static_cast<std::size_t>(j)] = 1.0 / band(j, j);
    return true;
  };
  // L(i, j) = (band(i, j) - sum_k L(i, k) L(j, k)) / L(j, j), k from max(0, i - p).
  const auto entry = [&](int i, int j) {
    double sum = band(i, j);
    for (int k = std::max(0, i - p); k < j; ++k) sum -= band(i, k) * band(j, k);
    return sum;
  };
  const auto column = [&](int j) {
    if (!pivot(j, entry(j, j))) return false;
    const int last = std::min(n_ - 1, j + p);
    for (int i = j + 1; i <= last; ++i) band(i, j) = entry(i, j) * pivot_inverse_[static_cast<std::size_t>(j)];
    return true;
  };
  const int steady_begin = std::min(p, n_), steady_end = std::max(steady_begin, n_ - p);
  for (int j = 0; j < steady_begin; ++j) {
    if (!column(j)) return false;
  }
  for (int j = steady_begin; j < steady_end; ++j) {
    if constexpr (P > 0) {
      // Rows j .. j + P, each sum over k = i - P .. j - 1: fixed trip counts.
      double sum = band(j, j);
      for (int k = j - P; k < j; ++k) sum -= band(j, k) * band(j, k);
      if (!pivot(j, sum)) return false;
      const double inverse = pivot_inverse_[static_cast<std::size_t>(j)];
      for (int d = 1; d <= P; ++d) {
        double off = band(j + d, j);
        for (int k = j + d - P; k < j; ++k) off -= band(j + d, k) * band(j, k);
        band(j + d, j) = off * inverse;
      }
    } else {
      if (!column(j)) return false;
    }
  }
  for (int j = steady_end; j < n_; ++j) {
    if (!column(j)) return false;
  }
  return true;
}

bool BandedKkt::factorize(const ConicProgram& program, const ConeScaling& cones, double regularization) {
  (void)program;
  assembleBand(cones);
  // Each pivot raised by `regularization` of itself: a relative
  // perturbation the refinement removes. (One delta for all, relative to
  // the largest pivot, would swamp the small pivots near the optimum,
  // where H^-1 spans many orders of magnitude.)
  for (int i = 0; i < n_; ++i) {
    diagonal_[static_cast<std::size_t>(i)] = band(i, i);
    band(i, i) += regularization * std::max(band(i, i), 1e-12);
  }
  bool finite = true;
  withFixedSize<1, kFixedBandwidths>(p_, [&](auto fixed) { finite = factorBand<decltype(fixed)::value>(); });
  if (!finite) return false;
  return factorizeCoupling(cones);
}

bool BandedKkt::factorizeCoupling(const ConeScaling& cones) {
  // The coupling rows: V = M_band^-1 U, C = Omega^-1 + U^T V (Cholesky, in place).
  const auto k = static_cast<Eigen::Index>(coupling_.size());
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::VectorXd& column = correction_;  // scratch of dim n
    column = coupling_u_.col(j);
    bandSolve(column);
    coupling_v_.col(j) = column;
  }
  for (Eigen::Index a = 0; a < k; ++a) {
    for (Eigen::Index b = 0; b <= a; ++b) {
      double value = coupling_u_.col(a).dot(coupling_v_.col(b));
      if (a == b) value += std::pow(cones.orthantW(coupling_[static_cast<std::size_t>(a)]), 2);
      capacitance_(a, b) = value;
    }
  }
  for (Eigen::Index j = 0; j < k; ++j) {
    for (Eigen::Index i = j; i < k; ++i) {
      double sum = capacitance_(i, j);
      for (Eigen::Index l = 0; l < j; ++l) sum -= capacitance_(i, l) * capacitance_(j, l);
      if (i == j) {
        if (!(sum > 0.0)) return false;
        capacitance_(j, j) = std::sqrt(sum);
      } else {
        capacitance_(i, j) = sum / capacitance_(j, j);
      }
    }
  }
  return true;
}

// L L^T x = b in place. P: the bandwidth if fixed (withFixedSize), so that
// away from the ends every row's sum has p terms, a fixed trip count.
template <int P>
void BandedKkt::bandSolveFixed(double* x) const {
  const double* inverse = pivot_inverse_.data();
  const int p = fixedOr<P>(p_), n = n_;
  // L y = x: row i of L is band_[i (p + 1) + d] = L(i, i - d), contiguous.
  const auto forward = [&](int i, int terms) {
    const double* row = band_.data() + static_cast<std::ptrdiff_t>(i) * (p + 1);
    double sum = x[i];
    for (int d = terms; d >= 1; --d) sum -= row[d] * x[i - d];
    x[i] = sum * inverse[i];
  };
  // L^T x = y: column i of L below the diagonal is L(i + d, i), a stride p apart.
  const auto backward = [&](int i, int terms) {
    double sum = x[i];
    const double* column = band_.data() + static_cast<std::ptrdiff_t>(i) * (p + 1);
    for (int d = 1; d <= terms; ++d) sum -= column[static_cast<std::ptrdiff_t>(d) * (p + 1) + d] * x[i + d];
    x[i] = sum * inverse[i];
  };
  const int head = std::min(p, n), tail = std::max(n - p, 0);
  for (int i = 0; i < head; ++i) forward(i, i);
  for (int i = head; i < n; ++i) forward(i, p);
  for (int i = n - 1; i >= tail; --i) backward(i, n - 1 - i);
  for (int i = tail - 1; i >= 0; --i) backward(i, p);
}

void BandedKkt::bandSolve(Eigen::VectorXd& vector) const {
  withFixedSize<1, kFixedBandwidths>(p_, [&](auto fixed) { bandSolveFixed<decltype(fixed)::value>(vector.data()); });
}

void BandedKkt::applyM(const ConstraintMatrix& g, const ConeScaling& cones, const Eigen::VectorXd& x,
                       Eigen::VectorXd& out) {
  g.multiply(x, gx_);
  cones.applyHinv(gx_, scaled_);
  g.multiplyTransposed(scaled_, out);
}

void BandedKkt::solve(const ConstraintMatrix& g, const ConeScaling& cones, const Eigen::VectorXd& r,
                      int refinement_steps, Eigen::VectorXd& dx) {
  const auto k = static_cast<Eigen::Index>(coupling_.size());
  // x = M^-1 rhs by Sherman-Morrison-Woodbury on the band's factor.
  const auto inverse = [&](Eigen::VectorXd& x) {
    bandSolve(x);
    if (k == 0) return;
    for (Eigen::Index j = 0; j < k; ++j) coupling_work_[j] = coupling_u_.col(j).dot(x);
    for (Eigen::Index i = 0; i < k; ++i) {  // C t = U^T x, C = L L^T
      double sum = coupling_work_[i];
      for (Eigen::Index l = 0; l < i; ++l) sum -= capacitance_(i, l) * coupling_work_[l];
      coupling_work_[i] = sum / capacitance_(i, i);
    }
    for (Eigen::Index i = k - 1; i >= 0; --i) {
      double sum = coupling_work_[i];
      for (Eigen::Index l = i + 1; l < k; ++l) sum -= capacitance_(l, i) * coupling_work_[l];
      coupling_work_[i] = sum / capacitance_(i, i);
    }
    for (Eigen::Index j = 0; j < k; ++j) x -= coupling_work_[j] * coupling_v_.col(j);
  };
  dx = r;
  inverse(dx);
  for (int step = 0; step < refinement_steps; ++step) {
    applyM(g, cones, dx, residual_);
    residual_ = r - residual_;
    correction_ = residual_;
    inverse(correction_);
    dx += correction_;
  }
}

}  // namespace catchopt::detail::conic
