#pragma once
// The conic backend's internals: cone algebra with Nesterov-Todd scaling
// (conic_cones.cpp) and the banded reduced KKT system (conic_kkt.cpp).
// Notation of Vandenberghe, "The CVXOPT linear and quadratic cone program
// solvers" (2010), sec. 4-5: J = diag(1, -I), u o v = (u^T v, u0 v1 + v0 u1),
// e = (1, 0, ..., 0); for the orthant u o v = u .* v, e = 1.

#include <Eigen/Core>
#include <type_traits>
#include <utility>
#include <vector>

#include "catchopt/problems/conic_program.hpp"

namespace catchopt::detail::conic {

/// Calls f(std::integral_constant<int, value>{}) if First <= value <= Last,
/// else f(std::integral_constant<int, 0>{}) (the size read at run time).
/// A kernel written for a size Q > 0 has fixed trip counts, which the
/// compiler unrolls (most of the path programs' loops run 2-8 times, and a
/// run-time loop's set-up costs more than its body); the operations and
/// their order are those of the run-time loop, so no result changes by a bit.
template <int First, int Last, class F>
inline void withFixedSize(int value, F&& f) {
  if constexpr (First > Last) {
    f(std::integral_constant<int, 0>{});
  } else {
    if (value == First) return f(std::integral_constant<int, First>{});
    withFixedSize<First + 1, Last>(value, std::forward<F>(f));
  }
}

/// A kernel's trip count: Size if fixed (withFixedSize), else the run-time one.
template <int Size>
constexpr int fixedOr(int runtime) {
  return Size > 0 ? Size : runtime;
}

/// withFixedSize for a cone's dimension: 3 (the speed and time cones) to
/// 10 (the energy cone: 4 or 5 rows, or nq + 2 for nq <= 3 joints; the
/// rest for programs of other sources).
template <class F>
inline void withConeDimension(int q, F&& f) {
  withFixedSize<3, 10>(q, std::forward<F>(f));
}

/// out = W^-1 u on one cone of dimension q (Q: q if fixed, else 0), with
/// its scaling point w and 1 / eta; u and out may alias. Wbar^-1 = J Wbar J.
template <int Q>
inline void coneWinv(const double* w, double eta_inv, int q_runtime, const double* u, double* out) {
  const int q = fixedOr<Q>(q_runtime);
  double t = 0.0;
  for (int k = 1; k < q; ++k) t += w[k] * u[k];
  const double u0 = u[0], c = u0 - t / (1.0 + w[0]);
  out[0] = (w[0] * u0 - t) * eta_inv;
  for (int k = 1; k < q; ++k) out[k] = (u[k] - c * w[k]) * eta_inv;
}

/// The cone K = R^l_+ x Q^{q_1} x ... and its Nesterov-Todd scaling W at (s, z):
/// W z = W^-T s = lambda. For the orthant W = diag(sqrt(s / z)); for a
/// second-order cone W = eta Wbar with Wbar the arrow-like matrix of the
/// scaling point wbar, wbar^T J wbar = 1 (CVXOPT sec. 4.2, eq. 4.7):
///   Wbar = [[wbar0, wbar1^T], [wbar1, I + wbar1 wbar1^T / (1 + wbar0)]].
class ConeScaling {
 public:
  void setup(const ConicProgram& program);
  int rows() const { return m_; }
  int degree() const { return l_ + static_cast<int>(dims_.size()); }

  /// W = I (the cold start's systems).
  void setIdentity();
  /// NT scaling at (s, z) in the cone's interior; lambda = W z. False if a
  /// point is not interior.
  bool compute(const Eigen::VectorXd& s, const Eigen::VectorXd& z, Eigen::VectorXd& lambda);
  /// out = W u, out = W^-1 u (W symmetric). out must not alias u.
  void applyW(const Eigen::VectorXd& u, Eigen::VectorXd& out) const;
  void applyWinv(const Eigen::VectorXd& u, Eigen::VectorXd& out) const;
  /// out = H^-1 u = W^-1 W^-1 u in one pass (out must not alias u).
  void applyHinv(const Eigen::VectorXd& u, Eigen::VectorXd& out) const;
  /// The scaling point wbar of a cone (at its rows) and its 1 / eta.
  const double* coneWbar(int cone) const { return wbar_.data() + begin_[static_cast<std::size_t>(cone)]; }
  double coneEtaInv(int cone) const { return eta_inv_[static_cast<std::size_t>(cone)]; }
  /// W_ii of an orthant row.
  double orthantW(int row) const { return w_linear_[row]; }

  int numCones() const { return static_cast<int>(dims_.size()); }
  int coneBegin(int cone) const { return begin_[static_cast<std::size_t>(cone)]; }
  int coneDim(int cone) const { return dims_[static_cast<std::size_t>(cone)]; }
  int numLinear() const { return l_; }

  /// u o v.
  void product(const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  /// out = lambda \ r: the solution of lambda o out = r.
  void divide(const Eigen::VectorXd& lambda, const Eigen::VectorXd& r, Eigen::VectorXd& out) const;
  /// out += t e.
  void addIdentity(double t, Eigen::VectorXd& out) const;
  /// The Newton system's right side in one pass: wds = lambda \ rc,
  /// rz = factor r3 - W wds, hinv_rz = H^-1 rz (no argument aliases another).
  void newtonRhs(const Eigen::VectorXd& lambda, const Eigen::VectorXd& rc, const Eigen::VectorXd& r3, double factor,
                 Eigen::VectorXd& wds, Eigen::VectorXd& rz, Eigen::VectorXd& hinv_rz) const;
  /// out = W^-1 (a - b); out may alias a.
  void applyWinvOfDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& out) const;
  /// Mehrotra's corrector target rc = -lambda_squared - u o v + t e.
  void correctorTarget(const Eigen::VectorXd& lambda_squared, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                       double t, Eigen::VectorXd& rc) const;
  /// The largest alpha with u + alpha du in K (infinity if every alpha).
  double maxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du) const;
  /// min(maxStep(u, du), maxStep(u, dv)) in one pass (u's cone norms once).
  double maxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du, const Eigen::VectorXd& dv) const;
  /// wdz = wz1 + dtau wz2 and wds -= wdz, then maxStep(lambda, wds, wdz), in one pass.
  double combineAndMaxStep(const Eigen::VectorXd& lambda, const Eigen::VectorXd& wz1, const Eigen::VectorXd& wz2,
                           double dtau, Eigen::VectorXd& wds, Eigen::VectorXd& wdz) const;
  /// The least t with u + t e in K (negative: u interior).
  double boundaryShift(const Eigen::VectorXd& u) const;
  /// Pushes u to at least `margin` inside every cone (u0 >= ||u1|| + margin,
  /// u_i >= margin): the warm start's repair.
  void pushInside(double margin, Eigen::VectorXd& u) const;
  /// Lifts every pair (s_k, z_k) of a cone or an orthant row whose
  /// complementarity ||s_k||_J ||z_k||_J (s_i z_i on the orthant) is below
  /// theta mu by one common factor onto theta mu; the other pairs are left
  /// as they are. Both stay inside their cones. Returns how many moved.
  int liftPairs(double theta, double mu, Eigen::VectorXd& s, Eigen::VectorXd& z) const;
  /// True if u in K up to tolerance (relative to ||u||).
  bool contains(const Eigen::VectorXd& u, double tolerance) const;

 private:
  template <int Q>
  bool scaleCone(int cone, const double* s, const double* z);
  /// f(k, b, q, fixed) for every cone k, at rows [b, b + q); fixed is its
  /// dimension as a compile-time constant (withConeDimension), or 0 and q
  /// the run-time one. The one loop over the cones of every kernel below.
  template <class F>
  void forEachCone(F&& f) const {
    for (int k = 0; k < numCones(); ++k) {
      const int b = begin_[static_cast<std::size_t>(k)], q = dims_[static_cast<std::size_t>(k)];
      withConeDimension(q, [&](auto fixed) { f(k, b, fixedOr<decltype(fixed)::value>(q), fixed); });
    }
  }

  int m_ = 0, l_ = 0;
  std::vector<int> dims_, begin_;
  Eigen::VectorXd w_linear_, winv_linear_;  ///< orthant: W_ii and 1 / W_ii
  std::vector<double> eta_, eta_inv_;       ///< per cone
  Eigen::VectorXd wbar_;                    ///< per cone, at the cone's rows
};

/// G in the two layouts the iteration multiplies with. For G x: every row
/// of at most kRowWidth entries padded to that width (zero values on the
/// row's first column), so that a row is one fixed sum and not a loop of
/// one to three trips (the path programs' rows: 1-3 entries); the longer
/// rows (T_catch) in a CSR of their own. For G^T z: G^T row-major
/// (G column by column), so that each y_j is one gathered sum. The sums run
/// in G's order of entries either way (a padded entry adds 0).
class ConstraintMatrix {
 public:
  static constexpr int kRowWidth = 3;
  /// The layouts of program's G (allocates), then refresh().
  void setup(const ConicProgram& program);
  /// Re-reads the values of G (same pattern).
  void refresh(const ConicProgram& program);
  /// y = G x.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// y = G^T z.
  void multiplyTransposed(const Eigen::VectorXd& z, Eigen::VectorXd& y) const;
  /// y = G^T z + scale add (each y_j the sum, then the term added).
  void multiplyTransposedAdd(const Eigen::VectorXd& z, double scale, const Eigen::VectorXd& add,
                             Eigen::VectorXd& y) const;

 private:
  /// f(j, (G^T z)_j) for every column j.
  template <class F>
  void forEachColumnSum(const Eigen::VectorXd& z, F&& f) const {
    const double* zp = z.data();
    const int n = static_cast<int>(outer_.size()) - 1;
    for (int j = 0; j < n; ++j) {
      double sum = 0.0;
      for (int e = outer_[static_cast<std::size_t>(j)]; e < outer_[static_cast<std::size_t>(j) + 1]; ++e) {
        sum += value_[static_cast<std::size_t>(e)] * zp[row_[static_cast<std::size_t>(e)]];
      }
      f(j, sum);
    }
  }

  std::vector<int> padded_col_, padded_source_;  ///< per row kRowWidth: column, index in G (-1: padding)
  std::vector<double> padded_value_;
  std::vector<int> long_rows_;                         ///< rows of more than kRowWidth entries
  std::vector<int> long_outer_, long_col_, long_source_;  ///< their entries (CSR) and indices in G
  std::vector<double> long_value_;
  std::vector<int> outer_, row_, source_;  ///< G^T: per column its rows and each entry's index in G
  std::vector<double> value_;
};

/// The reduced KKT matrix M = (W^-1 G)^T (W^-1 G) + delta I in the variable order:
/// a symmetric band of half-width p (the band rows of G) plus the coupling
/// rows as a low-rank term U Omega U^T, solved by Sherman-Morrison-Woodbury.
/// Laid out once (setup), refilled and factorized each iteration.
class BandedKkt {
 public:
  void setup(const ConicProgram& program, const ConeScaling& cones);
  int bandwidth() const { return p_; }
  /// Re-reads the values of G into the blocks (after the program's update).
  void refresh(const ConicProgram& program);
  /// Assembles and factorizes M at the scaling's H^-1. False if not
  /// positive definite (the caller stops with a numerical error).
  bool factorize(const ConicProgram& program, const ConeScaling& cones, double regularization);
  /// dx = M^-1 r (with refinement_steps of iterative refinement against
  /// the unregularized M). dx must not alias r.
  void solve(const ConstraintMatrix& g, const ConeScaling& cones, const Eigen::VectorXd& r, int refinement_steps,
             Eigen::VectorXd& dx);

 private:
  /// A group of rows of G whose H^-1 block is dense (one orthant row or one
  /// cone): its columns cols_[col_begin ..], its dense G block at g_[g_begin ..]
  /// (num_rows x num_cols, row-major) and the band slots of its column pairs
  /// at pair_slot_[pair_begin ..]. Flat arrays: one pass over memory per assembly.
  struct Block {
    int first_row = 0, num_rows = 0, cone = -1;
    int col_begin = 0, num_cols = 0, g_begin = 0, pair_begin = 0;
  };
  /// Columns, G blocks and the bandwidth of blocks_ (allocates).
  void layOutBlocks(const ConicProgram& program);
  double& band(int i, int j) { return band_[static_cast<std::size_t>(i * (p_ + 1) + (i - j))]; }
  double band(int i, int j) const { return band_[static_cast<std::size_t>(i * (p_ + 1) + (i - j))]; }
  void bandSolve(Eigen::VectorXd& x) const;
  /// The largest bandwidth with a kernel of its own (withFixedSize).
  static constexpr int kFixedBandwidths = 8;
  template <int P>
  bool factorBand();
  template <int P>
  void bandSolveFixed(double* x) const;
  /// Assembles the band of M from the blocks (the scaled blocks W^-1 G_b).
  void assembleBand(const ConeScaling& cones);
  /// A cone block's (W^-1 G_b)^T (W^-1 G_b) added into the band (Q: its
  /// dimension if fixed, withConeDimension).
  template <int Q>
  void addScaledConeBlock(const ConeScaling& cones, const Block& block, double* band);
  /// The coupling rows' factor after the band's: false if not positive definite.
  bool factorizeCoupling(const ConeScaling& cones);
  void applyM(const ConstraintMatrix& g, const ConeScaling& cones, const Eigen::VectorXd& x, Eigen::VectorXd& out);

  int n_ = 0, p_ = 0;
  std::vector<Block> blocks_;
  std::vector<int> cols_, pair_slot_;
  std::vector<double> g_;
  std::vector<double> band_, local_, diagonal_, pivot_inverse_;
  std::vector<int> coupling_;          ///< rows of G
  Eigen::MatrixXd coupling_u_;         ///< n x k: G rows of the coupling rows, transposed
  Eigen::MatrixXd coupling_v_;         ///< n x k: M_band^-1 U
  Eigen::MatrixXd capacitance_;        ///< k x k: Omega^-1 + U^T M_band^-1 U, Cholesky factor
  Eigen::VectorXd coupling_work_, gx_, scaled_, residual_, correction_;
};

}  // namespace catchopt::detail::conic
