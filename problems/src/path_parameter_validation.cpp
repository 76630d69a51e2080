// Validation of PathParameterData and of the problem options: every
// path-parameter problem, the verifier and the backends trust these numbers.
#include <cmath>
#include <sstream>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"

namespace catchopt {

bool PathProblemOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (device == SqrtDevice::kFloor && !(std::isfinite(floor_epsilon) && floor_epsilon > 0.0)) {
    return fail("floor_epsilon must be a finite number > 0 with the floor device");
  }
  return true;
}

namespace {
// The checks build their message only when they fail: update() validates
// every sample and must not allocate.
[[noreturn]] void refuse(const std::string& message) { throw InputError("path-parameter data: " + message); }

void requireShape(const Eigen::MatrixXd& matrix, int rows, int cols, const char* name) {
  if (matrix.rows() == rows && matrix.cols() == cols && matrix.allFinite()) return;
  std::ostringstream text;
  text << name << " must be " << rows << " x " << cols << " and finite, got " << matrix.rows() << " x "
       << matrix.cols();
  refuse(text.str());
}
}  // namespace

void validatePathParameterData(const PathParameterData& data) {
  if (data.num_points < 2) refuse("N = " + std::to_string(data.num_points) + " must be >= 2");
  if (!(std::isfinite(data.s_begin) && data.s_begin >= 0.0 && data.s_begin < 1.0)) refuse("s_begin must be in [0, 1)");
  const double ds = (1.0 - data.s_begin) / (data.num_points - 1);
  if (!(std::isfinite(data.ds) && std::abs(data.ds - ds) <= 1e-12 * std::max(1.0, ds))) {
    refuse("ds must equal (1 - s_begin) / (N - 1)");
  }
  const int nq = data.numJoints();
  if (nq < 1) refuse("tau_max is empty");
  if (data.tau_min.size() != nq) refuse("tau_min and tau_max must have the same dimension");
  if (!(data.tau_min.allFinite() && data.tau_max.allFinite())) refuse("torque limits must be finite");
  if (!(data.tau_min.array() < data.tau_max.array()).all()) refuse("tau_min must be < tau_max for every joint");
  const int K = data.numIntervals();
  requireShape(data.m_mid, nq, K, "m_mid");
  requireShape(data.c_mid, nq, K, "c_mid");
  requireShape(data.g_mid, nq, K, "g_mid");
  requireShape(data.dq_mid, nq, K, "dq_mid");
  requireShape(data.ddq_mid, nq, K, "ddq_mid");
  requireShape(data.m_grid, nq, K + 1, "m_grid");
  requireShape(data.c_grid, nq, K + 1, "c_grid");
  requireShape(data.g_grid, nq, K + 1, "g_grid");
  requireShape(data.dq_grid, nq, K + 1, "dq_grid");
  requireShape(data.ddq_grid, nq, K + 1, "ddq_grid");
  if (data.dense_samples < 0) refuse("dense_samples must be >= 0");
  if (data.dense_samples > 0) {
    const int columns = data.numDenseSamples();
    requireShape(data.m_dense, nq, columns, "m_dense");
    requireShape(data.c_dense, nq, columns, "c_dense");
    requireShape(data.g_dense, nq, columns, "g_dense");
  }
  for (const auto& constraint : defaultPathConstraints()) {
    if (const std::string reason = constraint->invalidReason(data); !reason.empty()) refuse(reason);
  }
  if (!(std::isfinite(data.b_init) && data.b_init >= 0.0)) refuse("b_init must be a finite number >= 0");
  if (data.b_end && !(std::isfinite(*data.b_end) && *data.b_end >= 0.0)) refuse("b_end must be a finite number >= 0");
  if (data.t_catch && !(std::isfinite(*data.t_catch) && *data.t_catch > 0.0)) {
    refuse("t_catch must be a finite number > 0");
  }
}

}  // namespace catchopt
