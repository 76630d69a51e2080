// The homogeneous self-dual interior-point iteration of the conic backend
// (conic_solver.hpp). The embedding (CVXOPT sec. 6, ECOS sec. 3):
//   [0]   [ 0    G^T  c] [x]        s, z in K, tau, kappa >= 0,
//   [s] = [-G    0    h] [z]
//   [k]   [-c^T -h^T  0] [tau]
// with residuals R1 = G^T z + c tau, R3 = h tau - G x - s,
// R4 = -c^T x - h^T z - kappa. A Newton step targets (1 - sigma) of them and
// the centred complementarity lambda o (W dz + W^-T ds) = r_c,
// kappa dtau + tau dkappa = r_k. Eliminating ds and dkappa leaves two
// reduced KKT solves with one factorization, (x1, z1) for the residuals and
// (x2, z2) for (-c, h), combined by
//   dtau = (-(1 - sigma) R4 + r_k / tau + c^T x1 + h^T z1) / (kappa / tau + ||W z2||^2),
// since -c^T x2 - h^T z2 = ||W z2||^2 > 0. The directions are carried in
// the scaled space (W dz and W^-T ds), where lambda is well centred: the
// step to the boundary and Mehrotra's correction read them there, and W is
// applied only to move s and z.
#include <algorithm>
#include <cmath>
#include <limits>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "conic_internal.hpp"

namespace catchopt {

using detail::conic::BandedKkt;
using detail::conic::ConeScaling;
using detail::conic::ConstraintMatrix;

struct ConicInteriorPoint::Workspace {
  ConeScaling cones;
  BandedKkt kkt;
  ConstraintMatrix g;
  int n = 0, m = 0;
  std::vector<int> outer, inner, cone_dims;  ///< the structure prepare() saw
  int num_linear = 0;
  Eigen::VectorXd x, s, z, lambda, lambda_squared;
  Eigen::VectorXd r1, r3, dx, dz, ds, x1, wz1, x2, wz2, rhs_n, rc, rz, tmp_m, tmp_m2;
  Eigen::VectorXd wds, wdz;  ///< W^-T ds and W dz of the last direction
  double tau = 1.0, kappa = 1.0;
  ConicSolution solution;
  /// The iterates of the last solve (iterate k in slot k % depth; the
  /// last depth of them), the relative residual each had, and how many
  /// there were (the optimum included) if that solve ended optimal.
  std::vector<Eigen::VectorXd> ring_x, ring_s, ring_z;
  std::vector<double> ring_tau, ring_kappa, ring_residual;
  int kept_iterates = 0;
  bool has_warm = false;

  /// Iterate k (residual: its relative residual) into the ring.
  void remember(int k, double residual);
  /// The residual of the ring's iterate k on program's numbers, relative as in converged().
  double residualOn(const ConicProgram& program, int k);
  /// The latest kept iterate whose residual on program is at most ratio
  /// times its own (the data's change does not dominate it); -1 if none is.
  int warmIterate(const ConicProgram& program, double ratio);

  /// A warm start's badly centred pairs lifted onto theta mu (theta 0: none).
  void liftWarmPairs(double theta);
  /// [[0, G^T], [G, -W^T W]] (dx, dz) = (rx, rz), returning dx and W dz.
  void solveKkt(const Eigen::VectorXd& rx, const Eigen::VectorXd& rz, int refinement, Eigen::VectorXd& out_x,
                Eigen::VectorXd& out_wz);
  /// The same with H^-1 rz given (hinv_rz may be tmp_m).
  void solveKkt(const Eigen::VectorXd& rx, const Eigen::VectorXd& rz, const Eigen::VectorXd& hinv_rz, int refinement,
                Eigen::VectorXd& out_x, Eigen::VectorXd& out_wz);
};

void ConicInteriorPoint::Workspace::solveKkt(const Eigen::VectorXd& rx, const Eigen::VectorXd& rz, int refinement,
                                             Eigen::VectorXd& out_x, Eigen::VectorXd& out_wz) {
  cones.applyHinv(rz, tmp_m);
  solveKkt(rx, rz, tmp_m, refinement, out_x, out_wz);
}

void ConicInteriorPoint::Workspace::solveKkt(const Eigen::VectorXd& rx, const Eigen::VectorXd& rz,
                                             const Eigen::VectorXd& hinv_rz, int refinement, Eigen::VectorXd& out_x,
                                             Eigen::VectorXd& out_wz) {
  // M dx = rx + G^T W^-1 W^-1 rz,  W dz = W^-1 (G dx - rz)  (W symmetric).
  g.multiplyTransposedAdd(hinv_rz, 1.0, rx, rhs_n);
  kkt.solve(g, cones, rhs_n, refinement, out_x);
  g.multiply(out_x, tmp_m);
  cones.applyWinvOfDifference(tmp_m, rz, out_wz);
}

void ConicInteriorPoint::Workspace::liftWarmPairs(double theta) {
  // A warm start is close to the new optimum but not centred for the new
  // numbers: a pair whose complementarity is far below mu (a row or cone
  // that the changed data make active) lets the first step reach its
  // boundary, and Mehrotra's steps then stay at 1e-4 to 1e-2 of the way for
  // up to ten iterations (the 1 kHz closed loop, docs/backends.md). Lifting
  // such a pair onto theta mu keeps the start inside the cones and every
  // other pair as it is (cf. Gondzio and Grothey, "Reoptimization with the
  // primal-dual interior point method", SIAM J. Optim. 13, 2003, on
  // re-centring a warm start's complementarity products).
  if (theta <= 0.0) return;
  const double mu = (s.dot(z) + tau * kappa) / (cones.degree() + 1);
  cones.liftPairs(theta, mu, s, z);
}

void ConicInteriorPoint::Workspace::remember(int k, double residual) {
  const auto slot = static_cast<std::size_t>(k) % ring_x.size();
  ring_x[slot] = x;
  ring_s[slot] = s;
  ring_z[slot] = z;
  ring_tau[slot] = tau;
  ring_kappa[slot] = kappa;
  ring_residual[slot] = residual;
}

double ConicInteriorPoint::Workspace::residualOn(const ConicProgram& program, int k) {
  const auto slot = static_cast<std::size_t>(k) % ring_x.size();
  const double t = ring_tau[slot];
  g.multiply(ring_x[slot], tmp_m);
  tmp_m = t * program.h - tmp_m - ring_s[slot];
  const double pres = tmp_m.norm() / t / std::max(1.0, program.h.norm());
  g.multiplyTransposed(ring_z[slot], rhs_n);
  rhs_n += t * program.c;
  const double dres = rhs_n.norm() / t / std::max(1.0, program.c.norm());
  return std::max(pres, dres);
}

int ConicInteriorPoint::Workspace::warmIterate(const ConicProgram& program, double ratio) {
  // Bisection on k: the old residual falls with k, the data's change does not.
  const int depth = static_cast<int>(ring_x.size());
  int good = std::max(kept_iterates - depth, 0), bad = kept_iterates;  // [good, bad)
  const auto fits = [&](int k) {
    const double own = ring_residual[static_cast<std::size_t>(k) % ring_x.size()];
    return residualOn(program, k) <= ratio * std::max(own, 1e-300);
  };
  if (!fits(good)) return -1;
  while (bad - good > 1) {
    const int middle = (good + bad) / 2;
    (fits(middle) ? good : bad) = middle;
  }
  return good;
}

ConicInteriorPoint::ConicInteriorPoint(const ConicOptions& options) : options_(options) {
  if (std::string error; !options_.IsValid(&error)) throw InputError("conic options: " + error);
}

ConicInteriorPoint::~ConicInteriorPoint() = default;

void ConicInteriorPoint::prepare(const ConicProgram& program) {
  if (const std::string reason = program.invalidReason(); !reason.empty()) {
    throw InputError("conic program: " + reason);
  }
  workspace_ = std::make_unique<Workspace>();
  Workspace& w = *workspace_;
  w.n = program.numVariables();
  w.m = program.numRows();
  w.outer.assign(program.G.outerIndexPtr(), program.G.outerIndexPtr() + w.m + 1);
  w.inner.assign(program.G.innerIndexPtr(), program.G.innerIndexPtr() + program.G.nonZeros());
  w.cone_dims = program.cone_dims;
  w.num_linear = program.num_linear;
  w.cones.setup(program);
  w.kkt.setup(program, w.cones);
  w.g.setup(program);
  for (Eigen::VectorXd* v : {&w.x, &w.dx, &w.x1, &w.x2, &w.rhs_n, &w.r1, &w.solution.x}) v->setZero(w.n);
  for (Eigen::VectorXd* v : {&w.s, &w.z, &w.lambda, &w.lambda_squared, &w.r3, &w.dz, &w.ds, &w.wz1, &w.wz2, &w.rc,
                             &w.rz, &w.tmp_m, &w.tmp_m2, &w.wds, &w.wdz, &w.solution.s, &w.solution.z}) {
    v->setZero(w.m);
  }
  const auto depth = static_cast<std::size_t>(options_.warm_start_depth);
  w.ring_x.assign(depth, Eigen::VectorXd::Zero(w.n));
  w.ring_s.assign(depth, Eigen::VectorXd::Zero(w.m));
  w.ring_z.assign(depth, Eigen::VectorXd::Zero(w.m));
  w.ring_tau.assign(depth, 1.0);
  w.ring_kappa.assign(depth, 1.0);
  w.ring_residual.assign(depth, 0.0);
  w.has_warm = false;
}

bool ConicInteriorPoint::prepared(const ConicProgram& program) const {
  if (!workspace_) return false;
  const Workspace& w = *workspace_;
  return program.numVariables() == w.n && program.numRows() == w.m && program.num_linear == w.num_linear &&
         program.cone_dims == w.cone_dims && program.G.isCompressed() &&
         std::equal(w.outer.begin(), w.outer.end(), program.G.outerIndexPtr()) &&
         program.G.nonZeros() == static_cast<Eigen::Index>(w.inner.size()) &&
         std::equal(w.inner.begin(), w.inner.end(), program.G.innerIndexPtr());
}

namespace {

/// Corrections of dz towards the first row per step (run()).
constexpr int kDualCorrections = 3;
/// The dual row's error after the step, relative to the residual it leaves.
constexpr double kCorrectionAccuracy = 1e-2;

// The iteration on a prepared workspace from its (x, s, z, tau, kappa).
class Iteration {
 public:
  using Workspace = ConicInteriorPoint::Workspace;
  Iteration(const ConicProgram& program, const ConicOptions& options, Workspace& w)
      : p_(program), o_(options), w_(w), h_norm_(std::max(1.0, program.h.norm())),
        c_norm_(std::max(1.0, program.c.norm())) {}

  void run();

 private:
  /// The direction for centring sigma and the complementarity target in
  /// w_.rc and r_kappa: fills dx, wdz, wds and dtau, dkappa, and returns
  /// the step length to the boundary (stepLength).
  double direction(double sigma, double r4, double r_kappa, double& dtau, double& dkappa);
  /// The largest step with tau, kappa >= 0 and the scaled pair in K, given
  /// the scaled pair's (cone_step).
  double stepLength(double cone_step, double dtau, double dkappa) const;
  /// Corrects dz (W^-1 of the scaled direction) towards the first row.
  void correctDualRow(double sigma, double alpha, double dtau);
  bool converged(ConicStatus& status);
  /// kOptimalReducedAccuracy if the iterate meets reduced_tolerance, else kNumericalError.
  ConicStatus stalled() const;
  void finish(ConicStatus status, int iterations);

  const ConicProgram& p_;
  const ConicOptions& o_;
  Workspace& w_;
  double h_norm_, c_norm_;  ///< max(1, ||h||), max(1, ||c||)
};

double Iteration::direction(double sigma, double r4, double r_kappa, double& dtau, double& dkappa) {
  Workspace& w = w_;
  // rz = (1 - sigma) R3 - W (lambda \ rc), rx = -(1 - sigma) R1; lambda \ rc
  // kept in wds for the last line.
  w.cones.newtonRhs(w.lambda, w.rc, w.r3, 1.0 - sigma, w.wds, w.rz, w.tmp_m);
  w.dx = -(1.0 - sigma) * w.r1;
  w.solveKkt(w.dx, w.rz, w.tmp_m, o_.refinement_steps, w.x1, w.wz1);
  // h^T z1 = x2^T rx - (W z2)^T (W z1), from h = G x2 - W^T W z2 and
  // G^T z1 = rx: no W^-1, whose condition near the optimum would swamp it.
  const double h_z1 = w.x2.dot(w.dx) - w.wz2.dot(w.wz1);
  const double denominator = w.kappa / w.tau + w.wz2.squaredNorm();
  dtau = (-(1.0 - sigma) * r4 + r_kappa / w.tau + p_.c.dot(w.x1) + h_z1) / denominator;
  w.dx = w.x1 + dtau * w.x2;
  dkappa = (r_kappa - w.kappa * dtau) / w.tau;
  // W dz = W z1 + dtau W z2 and W^-T ds = lambda \ rc - W dz, with the
  // scaled pair's step to the boundary in the same pass.
  return stepLength(w.cones.combineAndMaxStep(w.lambda, w.wz1, w.wz2, dtau, w.wds, w.wdz), dtau, dkappa);
}

void Iteration::correctDualRow(double sigma, double alpha, double dtau) {
  Workspace& w = w_;
  // The first row, G^T dz + c dtau = -(1 - sigma) R1: W^-1 loses digits
  // near the optimum, so dz gets the least correction in the H metric that
  // restores the row, H^-1 G M^-1 (target - G^T dz). A pass is made only
  // while the row's error would matter: against the residual the step
  // leaves, (1 - alpha (1 - sigma)) ||R1||, or the tolerance (most
  // iterations need none).
  const double allowed = kCorrectionAccuracy * std::max((1.0 - alpha * (1.0 - sigma)) * w.r1.norm(),
                                                        o_.feasibility_tolerance * w.tau * c_norm_);
  for (int pass = 0; pass < kDualCorrections; ++pass) {
    w.g.multiplyTransposed(w.dz, w.rhs_n);
    w.rhs_n = -(1.0 - sigma) * w.r1 - dtau * p_.c - w.rhs_n;
    if (alpha * w.rhs_n.norm() <= allowed) break;
    w.kkt.solve(w.g, w.cones, w.rhs_n, 0, w.x1);
    w.g.multiply(w.x1, w.tmp_m);
    w.cones.applyHinv(w.tmp_m, w.tmp_m2);
    w.dz += w.tmp_m2;
  }
}

double Iteration::stepLength(double cone_step, double dtau, double dkappa) const {
  // In the scaled space: s + a ds in K iff lambda + a W^-T ds in K (W^-T is
  // an automorphism of K), and likewise for z.
  double alpha = cone_step;
  if (dtau < 0.0) alpha = std::min(alpha, -w_.tau / dtau);
  if (dkappa < 0.0) alpha = std::min(alpha, -w_.kappa / dkappa);
  return alpha;
}

bool Iteration::converged(ConicStatus& status) {
  Workspace& w = w_;
  const double h_norm = h_norm_, c_norm = c_norm_;
  const double pcost = p_.c.dot(w.x) / w.tau, dcost = -p_.h.dot(w.z) / w.tau;
  const double gap = w.s.dot(w.z) / (w.tau * w.tau);
  const double pres = w.r3.norm() / w.tau / h_norm, dres = w.r1.norm() / w.tau / c_norm;
  double relgap = std::numeric_limits<double>::infinity();
  if (pcost < 0.0) relgap = gap / -pcost;
  if (dcost > 0.0) relgap = gap / dcost;
  ConicSolution& out = w.solution;
  out.primal_residual = pres;
  out.dual_residual = dres;
  out.gap = gap;
  out.primal_objective = pcost;
  out.dual_objective = dcost;
  if (pres < o_.feasibility_tolerance && dres < o_.feasibility_tolerance &&
      (gap < o_.absolute_tolerance || relgap < o_.relative_tolerance)) {
    status = ConicStatus::kOptimal;
    return true;
  }
  // Farkas: z in K, G^T z = 0, h^T z < 0 (the embedding drives tau to 0).
  const double hz = p_.h.dot(w.z);
  if (hz < 0.0 && w.kappa > w.tau) {
    w.g.multiplyTransposed(w.z, w.rhs_n);
    if (w.rhs_n.norm() / -hz < o_.feasibility_tolerance) {
      status = ConicStatus::kPrimalInfeasible;
      return true;
    }
  }
  const double cx = p_.c.dot(w.x);
  if (cx < 0.0 && w.kappa > w.tau) {
    w.g.multiply(w.x, w.tmp_m);
    w.tmp_m += w.s;
    if (w.tmp_m.norm() / -cx < o_.feasibility_tolerance) {
      status = ConicStatus::kDualInfeasible;
      return true;
    }
  }
  return false;
}

ConicStatus Iteration::stalled() const {
  const ConicSolution& out = w_.solution;
  const double scale = std::max({std::abs(out.primal_objective), std::abs(out.dual_objective), 1e-300});
  const bool close = out.primal_residual < o_.reduced_tolerance && out.dual_residual < o_.reduced_tolerance &&
                     (out.gap < o_.absolute_tolerance || out.gap / scale < o_.reduced_tolerance);
  return close ? ConicStatus::kOptimalReducedAccuracy : ConicStatus::kNumericalError;
}

void Iteration::finish(ConicStatus status, int iterations) {
  Workspace& w = w_;
  ConicSolution& out = w.solution;
  out.status = status;
  out.iterations = iterations;
  out.certificate_residual = 0.0;
  w.has_warm = o_.warm_start && status == ConicStatus::kOptimal;
  if (w.has_warm) {
    w.remember(iterations, std::max(out.primal_residual, out.dual_residual));
    w.kept_iterates = iterations + 1;
  }
  if (status == ConicStatus::kPrimalInfeasible) {
    out.z = (-1.0 / p_.h.dot(w.z)) * w.z;
    out.x.setZero();
    out.s.setZero();
    w.g.multiplyTransposed(out.z, w.rhs_n);
    out.certificate_residual = w.rhs_n.norm();
  } else if (status == ConicStatus::kDualInfeasible) {
    const double scale = -1.0 / p_.c.dot(w.x);
    out.x = scale * w.x;
    out.s = scale * w.s;
    out.z.setZero();
    w.g.multiply(out.x, w.tmp_m);
    w.tmp_m += out.s;
    out.certificate_residual = w.tmp_m.norm();
  } else {
    out.x = w.x / w.tau;
    out.s = w.s / w.tau;
    out.z = w.z / w.tau;
  }
}

void Iteration::run() {
  Workspace& w = w_;
  const int degree = w.cones.degree();
  for (int iteration = 0;; ++iteration) {
    w.g.multiplyTransposedAdd(w.z, w.tau, p_.c, w.r1);
    w.g.multiply(w.x, w.tmp_m);
    w.r3 = w.tau * p_.h - w.tmp_m - w.s;
    const double r4 = -p_.c.dot(w.x) - p_.h.dot(w.z) - w.kappa;
    ConicStatus status = ConicStatus::kNumericalError;
    if (converged(status)) return finish(status, iteration);
    if (o_.warm_start) w.remember(iteration, std::max(w.solution.primal_residual, w.solution.dual_residual));
    if (iteration >= o_.max_iterations) return finish(ConicStatus::kIterationLimit, iteration);
    if (!w.cones.compute(w.s, w.z, w.lambda) || !w.kkt.factorize(p_, w.cones, o_.regularization)) {
      return finish(stalled(), iteration);
    }
    // (x2, W z2) for (-c, h): shared by the predictor and the corrector.
    w.dx = -p_.c;
    w.solveKkt(w.dx, p_.h, o_.refinement_steps, w.x2, w.wz2);
    // Predictor (affine scaling): rc = -lambda o lambda, r_k = -tau kappa.
    w.cones.product(w.lambda, w.lambda, w.lambda_squared);
    w.rc = -w.lambda_squared;
    double dtau = 0.0, dkappa = 0.0;
    const double alpha_affine = std::min(1.0, direction(0.0, r4, -w.tau * w.kappa, dtau, dkappa));
    const double sigma = std::clamp(std::pow(1.0 - alpha_affine, 3), 0.0, 1.0);
    const double mu = (w.s.dot(w.z) + w.tau * w.kappa) / (degree + 1);
    // Corrector: rc = -lambda o lambda - (W^-T ds_a) o (W dz_a) + sigma mu e.
    w.cones.correctorTarget(w.lambda_squared, w.wds, w.wdz, sigma * mu, w.rc);
    const double r_kappa = -w.tau * w.kappa - dtau * dkappa + sigma * mu;
    double alpha = std::min(1.0, o_.step_fraction * direction(sigma, r4, r_kappa, dtau, dkappa));
    if (!(alpha > 1e-10) || !w.dx.allFinite() || !std::isfinite(dtau)) return finish(stalled(), iteration);
    // Back from the scaled space: dz = W^-1 (W dz); ds from the linearized
    // third row, -G dx + h dtau - ds = -(1 - sigma) R3, which keeps the
    // primal residual shrinking by exactly (1 - alpha (1 - sigma)) instead
    // of carrying W's rounding into it.
    w.cones.applyWinv(w.wdz, w.dz);
    correctDualRow(sigma, alpha, dtau);
    w.g.multiply(w.dx, w.tmp_m);
    w.ds = dtau * p_.h - w.tmp_m + (1.0 - sigma) * w.r3;
    // ds and dz are not W^T (W^-T ds) and W^-1 (W dz) to the last digit
    // (the rows restored above): the step that kept the scaled pair inside
    // may leave a cone with them near the optimum; so it is capped on them too.
    alpha = std::min({alpha, o_.step_fraction * w.cones.maxStep(w.s, w.ds), o_.step_fraction * w.cones.maxStep(w.z, w.dz)});
    w.x += alpha * w.dx;
    w.s += alpha * w.ds;
    w.z += alpha * w.dz;
    w.tau += alpha * dtau;
    w.kappa += alpha * dkappa;
  }
}

}  // namespace

const ConicSolution& ConicInteriorPoint::solve(const ConicProgram& program) {
  if (!prepared(program)) prepare(program);
  Workspace& w = *workspace_;
  w.solution.warm_started = false;
  w.kkt.refresh(program);
  w.g.refresh(program);
  // The cold start of CVXOPT's conelp (sec. 6.1): with W = I,
  //   x = argmin ||G x - h||, s = h - G x;   z = G x with G^T G x = -c;
  // each shifted into its cone by (1 + t) e if not interior.
  w.cones.setIdentity();
  if (!w.kkt.factorize(program, w.cones, options_.regularization)) {
    w.solution.status = ConicStatus::kNumericalError;
    w.solution.iterations = 0;
    return w.solution;
  }
  w.dx.setZero();
  w.solveKkt(w.dx, program.h, options_.refinement_steps, w.x, w.wz1);
  w.s = -w.wz1;  // W = I
  w.dx = -program.c;
  w.tmp_m2.setZero();
  w.rz.setZero();
  w.solveKkt(w.dx, w.rz, options_.refinement_steps, w.x1, w.z);
  for (Eigen::VectorXd* u : {&w.s, &w.z}) {
    const double shift = w.cones.boundaryShift(*u);
    if (shift >= -1e-8) w.cones.addIdentity(1.0 + std::max(shift, 0.0), *u);
  }
  w.tau = w.kappa = 1.0;
  Iteration(program, options_, w).run();
  return w.solution;
}

const ConicSolution& ConicInteriorPoint::solve(const ConicProgram& program, const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& z) {
  if (!prepared(program)) prepare(program);
  Workspace& w = *workspace_;
  if (x.size() != w.n || z.size() != w.m || !x.allFinite() || !z.allFinite()) return solve(program);
  w.kkt.refresh(program);
  w.g.refresh(program);
  w.x = x;
  w.g.multiply(w.x, w.tmp_m);
  w.s = program.h - w.tmp_m;
  w.z = z;
  w.cones.pushInside(options_.warm_start_push, w.s);
  w.cones.pushInside(options_.warm_start_push, w.z);
  w.tau = 1.0;
  w.kappa = w.s.dot(w.z) / w.cones.degree();
  w.liftWarmPairs(options_.warm_start_centring);
  w.solution.warm_started = true;
  Iteration(program, options_, w).run();
  return w.solution;
}

bool ConicInteriorPoint::hasWarmPoint() const { return workspace_ && workspace_->has_warm; }

const ConicSolution& ConicInteriorPoint::solveWarm(const ConicProgram& program, const Eigen::VectorXd* x) {
  if (!prepared(program) || !workspace_->has_warm) return solve(program);
  Workspace& w = *workspace_;
  w.kkt.refresh(program);
  w.g.refresh(program);
  // An iterate of the last solve, short of its optimum, on the new numbers
  // (Yildirim and Wright, SIAM J. Optim. 12, 2002; Gondzio and Grothey
  // 2003): close to the central path, it keeps its centrality, and the
  // data's change enters the embedding's residuals, not (s, z). The
  // iterate is the latest whose residual the change does not dominate: an
  // optimum's, at mu ~ 1e-10, would be swamped by a change of 1e-2 and take
  // more steps than a cold start.
  // None fits when the numbers moved far for every kept iterate; after a
  // run of warm solves they all have mu near the optimum's, and from the
  // earliest, whose residual was 1e2 on the new numbers, the iteration
  // crawled (steps of 1e-3 for a dozen iterations) to the precision floor
  // of the cones before the residual was met (a sample of the 1 kHz
  // closed loop at N = 30: 29 iterations, then a numerical failure).
  const int k = w.warmIterate(program, options_.warm_start_ratio);
  if (k < 0) return solve(program);
  const auto slot = static_cast<std::size_t>(k) % w.ring_x.size();
  const double scale = 1.0 / w.ring_tau[slot];
  if (x != nullptr && x->size() == w.n && x->allFinite()) {
    w.x = *x;
  } else {
    w.x = scale * w.ring_x[slot];
  }
  w.s = scale * w.ring_s[slot];
  w.z = scale * w.ring_z[slot];
  w.tau = 1.0;
  w.kappa = scale * w.ring_kappa[slot];
  w.liftWarmPairs(options_.warm_start_centring);
  w.solution.warm_started = true;
  Iteration(program, options_, w).run();
  return w.solution;
}

}  // namespace catchopt
