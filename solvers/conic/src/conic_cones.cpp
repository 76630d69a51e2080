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
// u0^2 - ||u1||^2 as (u0 - ||u1||)(u0 + ||u1||): fewer digits lost near the boundary.
double coneResidual(const Eigen::VectorXd& u, int begin, int q) {
  const double tail = u.segment(begin + 1, q - 1).norm();
  return (u[begin] - tail) * (u[begin] + tail);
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
  wbar_.setZero(m_);
  setIdentity();
}

void ConeScaling::setIdentity() {
  w_linear_.setOnes();
  wbar_.setZero();
  for (int k = 0; k < numCones(); ++k) {
    eta_[static_cast<std::size_t>(k)] = 1.0;
    wbar_[coneBegin(k)] = 1.0;
  }
}

bool ConeScaling::compute(const Eigen::VectorXd& s, const Eigen::VectorXd& z, Eigen::VectorXd& lambda) {
  for (int i = 0; i < l_; ++i) {
    if (!(s[i] > 0.0 && z[i] > 0.0)) return false;
    w_linear_[i] = std::sqrt(s[i] / z[i]);
  }
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    const double s_res = coneResidual(s, b, q), z_res = coneResidual(z, b, q);
    if (!(s[b] > 0.0 && z[b] > 0.0 && s_res > 0.0 && z_res > 0.0)) return false;
    const double s_norm = std::sqrt(s_res), z_norm = std::sqrt(z_res);
    const double dot = s.segment(b, q).dot(z.segment(b, q)) / (s_norm * z_norm);
    const double gamma = std::sqrt(0.5 * (1.0 + dot));
    wbar_[b] = (s[b] / s_norm + z[b] / z_norm) / (2.0 * gamma);
    wbar_.segment(b + 1, q - 1) = (s.segment(b + 1, q - 1) / s_norm - z.segment(b + 1, q - 1) / z_norm) / (2.0 * gamma);
    // wbar^T J wbar = 1 holds only to rounding after the division; wbar0
    // from the tail makes it exact, so that W and W^-1 = J Wbar J / eta
    // describe one matrix.
    wbar_[b] = std::sqrt(1.0 + wbar_.segment(b + 1, q - 1).squaredNorm());
    eta_[static_cast<std::size_t>(k)] = std::sqrt(s_norm / z_norm);
  }
  applyW(z, lambda);
  return lambda.allFinite();
}

void ConeScaling::applyW(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  out.head(l_) = w_linear_.cwiseProduct(u.head(l_));
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    const double eta = eta_[static_cast<std::size_t>(k)], w0 = wbar_[b];
    const auto w1 = wbar_.segment(b + 1, q - 1);
    const double t = w1.dot(u.segment(b + 1, q - 1));
    out[b] = eta * (w0 * u[b] + t);
    out.segment(b + 1, q - 1) = eta * (u.segment(b + 1, q - 1) + (u[b] + t / (1.0 + w0)) * w1);
  }
}

void ConeScaling::applyWinv(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  // Wbar^-1 = J Wbar J.
  out.head(l_) = u.head(l_).cwiseQuotient(w_linear_);
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    const double eta = eta_[static_cast<std::size_t>(k)], w0 = wbar_[b];
    const auto w1 = wbar_.segment(b + 1, q - 1);
    const double t = w1.dot(u.segment(b + 1, q - 1));
    out[b] = (w0 * u[b] - t) / eta;
    out.segment(b + 1, q - 1) = (u.segment(b + 1, q - 1) - (u[b] - t / (1.0 + w0)) * w1) / eta;
  }
}

void ConeScaling::applyConeWinv(int cone, const double* u, double* out) const {
  const int b = coneBegin(cone), q = coneDim(cone);
  const double eta = eta_[static_cast<std::size_t>(cone)], w0 = wbar_[b];
  double t = 0.0;
  for (int k = 1; k < q; ++k) t += wbar_[b + k] * u[k];
  const double u0 = u[0], c = u0 - t / (1.0 + w0);
  out[0] = (w0 * u0 - t) / eta;
  for (int k = 1; k < q; ++k) out[k] = (u[k] - c * wbar_[b + k]) / eta;
}

void ConeScaling::product(const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  out.head(l_) = u.head(l_).cwiseProduct(v.head(l_));
  for (int k = 0; k < numCones(); ++k) {
    const int b = coneBegin(k), q = coneDim(k);
    const double u0 = u[b], v0 = v[b];
    out[b] = u.segment(b, q).dot(v.segment(b, q));
    out.segment(b + 1, q - 1) = u0 * v.segment(b + 1, q - 1) + v0 * u.segment(b + 1, q - 1);
  }
}

void ConeScaling::divide(const Eigen::VectorXd& lambda, const Eigen::VectorXd& r, Eigen::VectorXd& out) const {
  out.head(l_) = r.head(l_).cwiseQuotient(lambda.head(l_));
  for (int k = 0; k < numCones(); ++k) {
    // Arrow(lambda) out = r: out0 = (l0 r0 - l1^T r1) / (l0^2 - ||l1||^2),
    // out1 = (r1 - out0 l1) / l0.
    const int b = coneBegin(k), q = coneDim(k);
    const double l0 = lambda[b];
    const auto l1 = lambda.segment(b + 1, q - 1);
    const double det = l0 * l0 - l1.squaredNorm();
    const double x0 = (l0 * r[b] - l1.dot(r.segment(b + 1, q - 1))) / det;
    out[b] = x0;
    out.segment(b + 1, q - 1) = (r.segment(b + 1, q - 1) - x0 * l1) / l0;
  }
}

void ConeScaling::addIdentity(double t, Eigen::VectorXd& out) const {
  out.head(l_).array() += t;
  for (int k = 0; k < numCones(); ++k) out[coneBegin(k)] += t;
}

double ConeScaling::maxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du) const {
  double alpha = std::numeric_limits<double>::infinity();
  for (int i = 0; i < l_; ++i) {
    if (du[i] < 0.0) alpha = std::min(alpha, -u[i] / du[i]);
  }
  for (int k = 0; k < numCones(); ++k) {
    // The first positive root of (u0 + a du0)^2 - ||u1 + a du1||^2.
    const int b = coneBegin(k), q = coneDim(k);
    const double qa = du[b] * du[b] - tailSquared(du, b, q);
    const double qb = u[b] * du[b] - u.segment(b + 1, q - 1).dot(du.segment(b + 1, q - 1));
    const double qc = std::max(coneResidual(u, b, q), 0.0);
    if (du[b] < 0.0) alpha = std::min(alpha, -u[b] / du[b]);
    const double disc = qb * qb - qa * qc;
    if (disc < 0.0) continue;
    const double root = qb >= 0.0 ? -(qb + std::sqrt(disc)) : -(qb - std::sqrt(disc));
    for (const double candidate : {qa != 0.0 ? root / qa : -1.0, root != 0.0 ? qc / root : -1.0}) {
      if (candidate > 0.0) alpha = std::min(alpha, candidate);
    }
  }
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
