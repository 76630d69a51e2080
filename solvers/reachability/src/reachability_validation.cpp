#include "reachability_validation.hpp"

#include <cmath>
#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt::detail::reachability {

namespace {

void requireShape(const Eigen::MatrixXd& matrix, int rows, int cols, const char* name) {
  if (matrix.rows() != rows || matrix.cols() != cols) {
    throw InputError(std::string("reachability: ") + name + " is " + std::to_string(matrix.rows()) + " x " +
                     std::to_string(matrix.cols()) + ", expected " + std::to_string(rows) + " x " +
                     std::to_string(cols));
  }
  if (!matrix.allFinite()) throw InputError(std::string("reachability: ") + name + " is not finite");
}

}  // namespace

void validate(const PathConstraintSet& constraints, const PathParameterData& data, const ReachabilityOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("reachability options: " + error);
  const int n = data.num_points;
  const int nq = data.numJoints();
  if (n < 2) throw InputError("reachability: num_points must be >= 2, got " + std::to_string(n));
  if (nq < 1) throw InputError("reachability: tau_max is empty (no joints)");
  if (!(data.ds > 0.0) || !std::isfinite(data.ds)) throw InputError("reachability: ds must be positive and finite");
  if (data.tau_min.size() != nq) throw InputError("reachability: tau_min and tau_max differ in size");
  if (!data.tau_min.allFinite() || !data.tau_max.allFinite() || !(data.tau_min.array() < data.tau_max.array()).all()) {
    throw InputError("reachability: torque limits must be finite with tau_min < tau_max");
  }
  requireShape(data.m_mid, nq, n - 1, "m_mid");
  requireShape(data.c_mid, nq, n - 1, "c_mid");
  requireShape(data.g_mid, nq, n - 1, "g_mid");
  // The path derivatives the acceleration rows read (the speed bounds'
  // dq_squared_max is checked by its constraint's invalidReason below).
  if (data.acceleration_limit.size() > 0) {
    requireShape(data.dq_mid, nq, n - 1, "dq_mid");
    requireShape(data.ddq_mid, nq, n - 1, "ddq_mid");
  }
  for (const auto& constraint : constraints) {
    if (constraint == nullptr) throw InputError("reachability: a constraint of the set is null");
    if (const std::string reason = constraint->invalidReason(data); !reason.empty()) {
      throw InputError("reachability: " + reason);
    }
  }
  if (!(data.b_init >= 0.0) || !std::isfinite(data.b_init)) {
    throw InputError("reachability: b_init must be finite and >= 0 (it is s'^2)");
  }
  if (data.b_end.has_value() && (!(*data.b_end >= 0.0) || !std::isfinite(*data.b_end))) {
    throw InputError("reachability: b_end must be finite and >= 0 (it is s'^2)");
  }
  if (data.t_catch.has_value() && (!(*data.t_catch > 0.0) || !std::isfinite(*data.t_catch))) {
    throw InputError("reachability: t_catch must be positive and finite");
  }
}

}  // namespace catchopt::detail::reachability
