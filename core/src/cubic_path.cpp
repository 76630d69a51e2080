#include "catchopt/core/path/cubic_path.hpp"

#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace {
void checkVector(const Eigen::VectorXd& v, const char* name, Eigen::Index n) {
  if (v.size() != n) {
    throw InputError(std::string("CubicPath: ") + name + " has dim " + std::to_string(v.size()) + ", expected " +
                     std::to_string(n));
  }
  if (!v.allFinite()) throw InputError(std::string("CubicPath: ") + name + " has a NaN or infinite entry");
}
}  // namespace

CubicPath::CubicPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end, const Eigen::VectorXd& dq_start,
                     const Eigen::VectorXd& dq_end) {
  if (q_start.size() < 1) throw InputError("CubicPath: q_start is empty");
  checkVector(q_start, "q_start", q_start.size());
  checkVector(q_end, "q_end", q_start.size());
  checkVector(dq_start, "dq_start", q_start.size());
  checkVector(dq_end, "dq_end", q_start.size());
  // Hermite basis h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s,
  // h01 = -2s^3 + 3s^2, h11 = s^3 - s^2, collected by powers of s.
  c0_ = q_start;
  c1_ = dq_start;
  c2_ = 3.0 * (q_end - q_start) - 2.0 * dq_start - dq_end;
  c3_ = 2.0 * (q_start - q_end) + dq_start + dq_end;
}

void CubicPath::evaluateImpl(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                             Eigen::Ref<Eigen::VectorXd> ddq) const {
  q = c0_ + s * (c1_ + s * (c2_ + s * c3_));
  dq = c1_ + s * (2.0 * c2_ + 3.0 * s * c3_);
  ddq = 2.0 * c2_ + 6.0 * s * c3_;
}

}  // namespace catchopt
