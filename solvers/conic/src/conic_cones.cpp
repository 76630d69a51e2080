// Cone algebra and Nesterov-Todd scaling of the conic backend
// (conic_internal.hpp; CVXOPT sec. 4, ECOS sec. 4.1).
#include <algorithm>
#include <cmath>
#include <limits>

#include "conic_internal.hpp"

namespace catchopt::detail::conic {

namespace {
// ||u_1||^2 of the cone at [begin, begin + q).
double tailSquared(const Eigen::VectorXd& u, int begin, int q) { return u.segment(begin + 1, q - 1).squaredNorm(); }

// (u0 - ||u1||)(u0 + ||u1||), at least 0, of one cone: what the step to its
// boundary needs of u alone, shared by the directions from u.
template <int Q>
double coneResidual(int q_runtime, const double* up) {
  const int q = fixedOr<Q>(q_runtime);
  double u_tail = 0.0;
  for (int j = 1; j < q; ++j) u_tail += up[j] * up[j];
  u_tail = std::sqrt(u_tail);
  return std::max((up[0] - u_tail) * (up[0] + u_tail), 0.0);
}

// The largest alpha with u + alpha du in Q^q (infinity if every alpha): the
// first positive root of (u0 + a du0)^2 - ||u1 + a du1||^2, and u0 + a du0 >= 0.
// qc: u's coneResidual.
template <int Q>
double coneMaxStep(int q_runtime, const double* up, double qc, const double* dp) {
  const int q = fixedOr<Q>(q_runtime);
  double alpha = std::numeric_limits<double>::infinity();
  double du_tail = 0.0, cross = 0.0;
  for (int j = 1; j < q; ++j) {
    du_tail += dp[j] * dp[j];
    cross += up[j] * dp[j];
  }
  const double qa = dp[0] * dp[0] - du_tail;
  const double qb = up[0] * dp[0] - cross;
  if (dp[0] < 0.0) alpha = -up[0] / dp[0];
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) return alpha;
  const double root = qb >= 0.0 ? -(qb + std::sqrt(disc)) : -(qb - std::sqrt(disc));
  for (const double candidate : {qa != 0.0 ? root / qa : -1.0, root != 0.0 ? qc / root : -1.0}) {
    if (candidate > 0.0) alpha = std::min(alpha, candidate);
  }
  return alpha;
}
// alpha lowered to the steps from u along du and along dv to the boundary of
// one orthant row (u, du, dv its entries) or of one cone (Q as coneMaxStep):
// the step length of the iteration's two scaled directions.
inline void lowerToRowSteps(double u, double du, double dv, double& alpha) {
  if (du < 0.0) alpha = std::min(alpha, -u / du);
  if (dv < 0.0) alpha = std::min(alpha, -u / dv);
}
template <int Q>
void lowerToConeSteps(int q, const double* up, const double* dp, const double* vp, double& alpha) {
  const double u_residual = coneResidual<Q>(q, up);
  alpha = std::min({alpha, coneMaxStep<Q>(q, up, u_residual, dp), coneMaxStep<Q>(q, up, u_residual, vp)});
}

// out = W u on one cone (eta, its scaling point w); out must not alias u.
template <int Q>
void coneW(const double* w, double eta, int q_runtime, const double* uk, double* ok) {
  const int q = fixedOr<Q>(q_runtime);
  double t = 0.0;
  for (int j = 1; j < q; ++j) t += w[j] * uk[j];
  const double c = uk[0] + t / (1.0 + w[0]);
  ok[0] = eta * (w[0] * uk[0] + t);
  for (int j = 1; j < q; ++j) ok[j] = eta * (uk[j] + c * w[j]);
}

// out = lambda \ r on one cone: Arrow(lambda) out = r,
// out0 = (l0 r0 - l1^T r1) / (l0^2 - ||l1||^2), out1 = (r1 - out0 l1) / l0.
template <int Q>
void coneDivide(int q_runtime, const double* lp, const double* rp, double* op) {
  const int q = fixedOr<Q>(q_runtime);
  const double l0 = lp[0];
  double tail = 0.0, dot = 0.0;
  for (int j = 1; j < q; ++j) {
    tail += lp[j] * lp[j];
    dot += lp[j] * rp[j];
  }
  const double x0 = (l0 * rp[0] - dot) / (l0 * l0 - tail), inv_l0 = 1.0 / l0;
  for (int j = 1; j < q; ++j) op[j] = (rp[j] - x0 * lp[j]) * inv_l0;
  op[0] = x0;
}

// out = u o v on one cone: (u^T v, u0 v1 + v0 u1).
template <int Q>
void coneProduct(int q_runtime, const double* up, const double* vp, double* op) {
  const int q = fixedOr<Q>(q_runtime);
  const double u0 = up[0], v0 = vp[0];
  double dot = u0 * v0;
  for (int j = 1; j < q; ++j) dot += up[j] * vp[j];
  for (int j = 1; j < q; ++j) op[j] = u0 * vp[j] + v0 * up[j];
  op[0] = dot;
}
}  // namespace

void ConeScaling::setup(const ConicProgram& program) {
  m_ = program.numRows();
  l_ = program.num_linear;
  dims_ = program.cone_dims;
  begin_.resize(dims_.size());
  eta_.assign(dims_.size(), 1.0);
  int row = l_;
  for (std::size_t k = 0; k < dims_.size(); ++k) {
    begin_[k] = row;
    row += dims_[k];
  }
  w_linear_.setOnes(l_);
  winv_linear_.setOnes(l_);
  eta_inv_.assign(dims_.size(), 1.0);
  wbar_.setZero(m_);
  setIdentity();
}

void ConeScaling::setIdentity() {
  w_linear_.setOnes();
  winv_linear_.setOnes();
  wbar_.setZero();
  for (int k = 0; k < numCones(); ++k) {
    eta_[static_cast<std::size_t>(k)] = 1.0;
    eta_inv_[static_cast<std::size_t>(k)] = 1.0;
    wbar_[coneBegin(k)] = 1.0;
  }
}

// One cone's scaling (CVXOPT sec. 4.2): false if (s, z) is not interior.
template <int Q>
bool ConeScaling::scaleCone(int k, const double* sp, const double* zp) {
  const int b = begin_[static_cast<std::size_t>(k)], q = fixedOr<Q>(dims_[static_cast<std::size_t>(k)]);
  double* wbar = wbar_.data();
  const double* sk = sp + b;
  const double* zk = zp + b;
  double s_tail = 0.0, z_tail = 0.0, dot = sk[0] * zk[0];
  for (int j = 1; j < q; ++j) {
    s_tail += sk[j] * sk[j];
    z_tail += zk[j] * zk[j];
    dot += sk[j] * zk[j];
  }
  // u0^2 - ||u1||^2 as (u0 - ||u1||)(u0 + ||u1||): fewer digits lost near the boundary.
  s_tail = std::sqrt(s_tail);
  z_tail = std::sqrt(z_tail);
  const double s_res = (sk[0] - s_tail) * (sk[0] + s_tail), z_res = (zk[0] - z_tail) * (zk[0] + z_tail);
  if (!(sk[0] > 0.0 && zk[0] > 0.0 && s_res > 0.0 && z_res > 0.0)) return false;
  const double s_norm = std::sqrt(s_res), z_norm = std::sqrt(z_res);
  const double gamma = std::sqrt(0.5 * (1.0 + dot / (s_norm * z_norm)));
  const double cs = 1.0 / (2.0 * gamma * s_norm), cz = 1.0 / (2.0 * gamma * z_norm);
  double tail = 0.0;
  for (int j = 1; j < q; ++j) {
    wbar[b + j] = cs * sk[j] - cz * zk[j];
    tail += wbar[b + j] * wbar[b + j];
  }
  // wbar^T J wbar = 1 holds only to rounding after the division; wbar0
  // from the tail makes it exact, so that W and W^-1 = J Wbar J / eta
  // describe one matrix.
  wbar[b] = std::sqrt(1.0 + tail);
  eta_[static_cast<std::size_t>(k)] = std::sqrt(s_norm / z_norm);
  eta_inv_[static_cast<std::size_t>(k)] = 1.0 / eta_[static_cast<std::size_t>(k)];
  return true;
}

bool ConeScaling::compute(const Eigen::VectorXd& s, const Eigen::VectorXd& z, Eigen::VectorXd& lambda) {
  const double* sp = s.data();
  const double* zp = z.data();
  for (int i = 0; i < l_; ++i) {
    if (!(sp[i] > 0.0 && zp[i] > 0.0)) return false;
    w_linear_[i] = std::sqrt(sp[i] / zp[i]);
    winv_linear_[i] = 1.0 / w_linear_[i];
  }
  bool interior = true;
  forEachCone([&](int k, int, int, auto fixed) {
    if (interior) interior = scaleCone<decltype(fixed)::value>(k, sp, zp);
  });
  if (!interior) return false;
  applyW(z, lambda);
  return lambda.allFinite();
}

void ConeScaling::applyW(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  const double* up = u.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = w_linear_[i] * up[i];
  forEachCone([&](int k, int b, int q, auto fixed) {
    coneW<decltype(fixed)::value>(wbar_.data() + b, eta_[static_cast<std::size_t>(k)], q, up + b, op + b);
  });
}

void ConeScaling::applyWinv(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  const double* up = u.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = winv_linear_[i] * up[i];
  forEachCone([&](int k, int b, int q, auto fixed) {
    coneWinv<decltype(fixed)::value>(coneWbar(k), coneEtaInv(k), q, up + b, op + b);
  });
}

void ConeScaling::applyHinv(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  const double* up = u.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = winv_linear_[i] * (winv_linear_[i] * up[i]);
  forEachCone([&](int k, int b, int q, auto fixed) {
    coneWinv<decltype(fixed)::value>(coneWbar(k), coneEtaInv(k), q, up + b, op + b);
    coneWinv<decltype(fixed)::value>(coneWbar(k), coneEtaInv(k), q, op + b, op + b);
  });
}

void ConeScaling::product(const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const double* up = u.data();
  const double* vp = v.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = up[i] * vp[i];
  forEachCone([&](int, int b, int q, auto fixed) { coneProduct<decltype(fixed)::value>(q, up + b, vp + b, op + b); });
}

void ConeScaling::divide(const Eigen::VectorXd& lambda, const Eigen::VectorXd& r, Eigen::VectorXd& out) const {
  const double* lp = lambda.data();
  const double* rp = r.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = rp[i] / lp[i];
  forEachCone([&](int, int b, int q, auto fixed) { coneDivide<decltype(fixed)::value>(q, lp + b, rp + b, op + b); });
}

// The fused passes below do per row or cone what the one-operation
// passes would do in turn, in the same order, so their results are those
// of the passes to the bit; each saves the memory traffic and loop set-up
// of the passes it replaces (the path programs' cones have 3-8 rows).

void ConeScaling::newtonRhs(const Eigen::VectorXd& lambda, const Eigen::VectorXd& rc, const Eigen::VectorXd& r3,
                            double factor, Eigen::VectorXd& wds, Eigen::VectorXd& rz, Eigen::VectorXd& hinv_rz) const {
  const double* lp = lambda.data();
  const double* cp = rc.data();
  const double* rp = r3.data();
  double* dp = wds.data();
  double* zp = rz.data();
  double* hp = hinv_rz.data();
  for (int i = 0; i < l_; ++i) {
    dp[i] = cp[i] / lp[i];
    zp[i] = factor * rp[i] - w_linear_[i] * dp[i];
    hp[i] = winv_linear_[i] * (winv_linear_[i] * zp[i]);
  }
  forEachCone([&](int k, int b, int q, auto fixed) {
    constexpr int kQ = decltype(fixed)::value;
    coneDivide<kQ>(q, lp + b, cp + b, dp + b);
    coneW<kQ>(wbar_.data() + b, eta_[static_cast<std::size_t>(k)], q, dp + b, zp + b);
    for (int j = 0; j < q; ++j) zp[b + j] = factor * rp[b + j] - zp[b + j];
    coneWinv<kQ>(coneWbar(k), coneEtaInv(k), q, zp + b, hp + b);
    coneWinv<kQ>(coneWbar(k), coneEtaInv(k), q, hp + b, hp + b);
  });
}

void ConeScaling::applyWinvOfDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                        Eigen::VectorXd& out) const {
  const double* ap = a.data();
  const double* bp = b.data();
  double* op = out.data();
  for (int i = 0; i < l_; ++i) op[i] = winv_linear_[i] * (ap[i] - bp[i]);
  forEachCone([&](int k, int first, int q, auto fixed) {
    for (int j = first; j < first + q; ++j) op[j] = ap[j] - bp[j];
    coneWinv<decltype(fixed)::value>(coneWbar(k), coneEtaInv(k), q, op + first, op + first);
  });
}

void ConeScaling::correctorTarget(const Eigen::VectorXd& lambda_squared, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& v, double t, Eigen::VectorXd& rc) const {
  const double* lp = lambda_squared.data();
  const double* up = u.data();
  const double* vp = v.data();
  double* op = rc.data();
  for (int i = 0; i < l_; ++i) op[i] = (-lp[i] - up[i] * vp[i]) + t;
  forEachCone([&](int, int b, int q, auto fixed) {
    coneProduct<decltype(fixed)::value>(q, up + b, vp + b, op + b);
    for (int j = b; j < b + q; ++j) op[j] = -lp[j] - op[j];
    op[b] += t;
  });
}

void ConeScaling::addIdentity(double t, Eigen::VectorXd& out) const {
  out.head(l_).array() += t;
  for (int k = 0; k < numCones(); ++k) out[coneBegin(k)] += t;
}

double ConeScaling::maxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du) const {
  double alpha = std::numeric_limits<double>::infinity();
  const double* up = u.data();
  const double* dp = du.data();
  for (int i = 0; i < l_; ++i) {
    if (dp[i] < 0.0) alpha = std::min(alpha, -up[i] / dp[i]);
  }
  forEachCone([&](int, int b, int q, auto fixed) {
    constexpr int kQ = decltype(fixed)::value;
    const double u_residual = coneResidual<kQ>(q, up + b);
    alpha = std::min(alpha, coneMaxStep<kQ>(q, up + b, u_residual, dp + b));
  });
  return alpha;
}

double ConeScaling::maxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du, const Eigen::VectorXd& dv) const {
  // min is exact: the same number as the two one-direction passes.
  double alpha = std::numeric_limits<double>::infinity();
  const double* up = u.data();
  const double* dp = du.data();
  const double* vp = dv.data();
  for (int i = 0; i < l_; ++i) lowerToRowSteps(up[i], dp[i], vp[i], alpha);
  forEachCone([&](int, int b, int q, auto fixed) {
    lowerToConeSteps<decltype(fixed)::value>(q, up + b, dp + b, vp + b, alpha);
  });
  return alpha;
}

double ConeScaling::combineAndMaxStep(const Eigen::VectorXd& lambda, const Eigen::VectorXd& wz1,
                                      const Eigen::VectorXd& wz2, double dtau, Eigen::VectorXd& wds,
                                      Eigen::VectorXd& wdz) const {
  // wdz = wz1 + dtau wz2, wds -= wdz, then maxStep(lambda, wds, wdz) (the
  // same minima in the same order).
  double alpha = std::numeric_limits<double>::infinity();
  const double* up = lambda.data();
  const double* ap = wz1.data();
  const double* bp = wz2.data();
  double* sp = wds.data();
  double* zp = wdz.data();
  for (int i = 0; i < l_; ++i) {
    zp[i] = ap[i] + dtau * bp[i];
    sp[i] = sp[i] - zp[i];
    lowerToRowSteps(up[i], sp[i], zp[i], alpha);
  }
  forEachCone([&](int, int b, int q, auto fixed) {
    for (int j = b; j < b + q; ++j) {
      zp[j] = ap[j] + dtau * bp[j];
      sp[j] = sp[j] - zp[j];
    }
    lowerToConeSteps<decltype(fixed)::value>(q, up + b, sp + b, zp + b, alpha);
  });
  return alpha;
}

double ConeScaling::boundaryShift(const Eigen::VectorXd& u) const {
  double shift = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < l_; ++i) shift = std::max(shift, -u[i]);
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    shift = std::max(shift, std::sqrt(tailSquared(u, b, q)) - u[b]);
  }
  return shift;
}

void ConeScaling::pushInside(double margin, Eigen::VectorXd& u) const {
  for (int i = 0; i < l_; ++i) u[i] = std::max(u[i], margin);
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    u[b] = std::max(u[b], std::sqrt(tailSquared(u, b, q)) + margin);
  }
}

int ConeScaling::liftPairs(double theta, double mu, Eigen::VectorXd& s, Eigen::VectorXd& z) const {
  const double target = theta * mu;
  int lifted = 0;
  // factor^2 * product = target; a pair on the boundary (product 0) has no
  // factor and stays (a warm start is interior: pushed, or an iterate).
  const auto lift = [&](double product, double* sk, double* zk, int q) {
    if (!(product > 0.0 && product < target)) return;
    const double factor = std::sqrt(target / product);
    for (int j = 0; j < q; ++j) {
      sk[j] *= factor;
      zk[j] *= factor;
    }
    ++lifted;
  };
  for (int i = 0; i < l_; ++i) lift(s[i] * z[i], &s[i], &z[i], 1);
  forEachCone([&](int, int b, int q, auto fixed) {
    constexpr int kQ = decltype(fixed)::value;
    const double product = std::sqrt(coneResidual<kQ>(q, s.data() + b)) * std::sqrt(coneResidual<kQ>(q, z.data() + b));
    lift(product, s.data() + b, z.data() + b, q);
  });
  return lifted;
}

bool ConeScaling::contains(const Eigen::VectorXd& u, double tolerance) const {
  const double slack = tolerance * std::max(1.0, u.norm());
  for (int i = 0; i < l_; ++i) {
    if (u[i] < -slack) return false;
  }
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    if (u[b] < std::sqrt(tailSquared(u, b, q)) - slack) return false;
  }
  return true;
}

}  // namespace catchopt::detail::conic
