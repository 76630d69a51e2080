// The independent verifier: recomputes everything from (a, b) with the exact
// sqrt(b), whichever device or backend produced them.
#include "catchopt/problems/path_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace catchopt {

bool VerificationTolerances::IsValid(std::string* error) const {
  for (double value : {torque_relative, dynamics, negative_b, limit_relative}) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      if (error != nullptr) *error = "verification tolerances must be finite and >= 0";
      return false;
    }
  }
  return true;
}

std::map<std::string, double> PathVerification::figures() const {
  return {
      {"max_torque_violation", max_torque_violation},
      {"max_relative_torque_violation", max_relative_torque_violation},
      {"max_grid_torque_violation", max_grid_torque_violation},
      {"max_relative_grid_torque_violation", max_relative_grid_torque_violation},
      {"min_b", min_b},
      {"max_dynamics_residual", max_dynamics_residual},
      {"boundary_residual", boundary_residual},
      {"max_relative_velocity_violation", max_relative_velocity_violation},
      {"max_relative_acceleration_violation", max_relative_acceleration_violation},
      {"duration_s", duration},
      {"energy", energy},
      {"objective", objective},
      {"t_catch_violation", t_catch_violation},
      {"passed", passed ? 1.0 : 0.0},
  };
}

namespace {
/// Violation of lo <= value <= hi (0 inside).
double violation(double value, double lo, double hi) { return std::max({0.0, lo - value, value - hi}); }
}  // namespace

PathVerification verifyPathSolution(const PathParameterData& data, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                    const VerificationTolerances& tolerances) {
  PathVerification v;
  verifyPathSolution(data, a, b, tolerances, v);
  return v;
}

void verifyPathSolution(const PathParameterData& data, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const VerificationTolerances& tolerances, PathVerification& v) {
  const int N = data.num_points;
  const int K = data.numIntervals();
  const int nq = data.numJoints();
  if (a.size() != K || b.size() != N) {
    throw std::invalid_argument("verifyPathSolution: a must have dim N - 1 = " + std::to_string(K) + " and b dim N = " +
                                std::to_string(N));
  }
  // Every figure back to its initial value; the matrices keep their storage.
  v.max_torque_violation = v.max_relative_torque_violation = 0.0;
  v.max_grid_torque_violation = v.max_relative_grid_torque_violation = 0.0;
  v.max_dynamics_residual = v.boundary_residual = 0.0;
  v.max_relative_velocity_violation = v.max_relative_acceleration_violation = 0.0;
  v.min_b = v.duration = v.energy = v.objective = std::numeric_limits<double>::quiet_NaN();
  v.t_catch_violation = 0.0;
  v.passed = false;
  v.failure.clear();
  // The first failed check, one line (a message is built only on failure).
  auto fail = [&](const std::string& text) {
    if (v.failure.empty()) v.failure = text;
  };
  if (!a.allFinite() || !b.allFinite()) {
    v.tau_mid.resize(0, 0);
    v.tau_grid.resize(0, 0);
    v.dt.resize(0);
    v.failure = "the solution is not finite";
    return;
  }
  // max(|tau_min_j|, |tau_max_j|), the scale of joint j's relative violations.
  auto limitScale = [&](int j) { return std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j])); };

  v.tau_mid.resize(nq, K);
  v.tau_grid.resize(nq, N);
  v.dt.resize(K);
  v.min_b = b.minCoeff();
  v.duration = 0.0;
  v.energy = 0.0;
  for (int i = 0; i < K; ++i) {
    const double b_mid = 0.5 * (b[i] + b[i + 1]);
    v.tau_mid.col(i) = data.m_mid.col(i) * a[i] + data.c_mid.col(i) * b_mid + data.g_mid.col(i);
    v.max_dynamics_residual = std::max(v.max_dynamics_residual, std::abs(b[i + 1] - b[i] - 2.0 * a[i] * data.ds));
    // With a constant on the interval, s' is linear in t and this is exact.
    const double speed_sum = std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b[i + 1], 0.0));
    v.dt[i] = speed_sum > 0.0 ? 2.0 * data.ds / speed_sum : std::numeric_limits<double>::infinity();
    v.duration += v.dt[i];
    v.energy += (v.tau_mid.col(i).array() / data.tau_max.array()).square().sum() * v.dt[i];
    for (int j = 0; j < nq; ++j) {
      const double excess = violation(v.tau_mid(j, i), data.tau_min[j], data.tau_max[j]);
      v.max_torque_violation = std::max(v.max_torque_violation, excess);
      v.max_relative_torque_violation = std::max(v.max_relative_torque_violation, excess / limitScale(j));
    }
    if (data.acceleration_limit.size() == nq) {
      for (int j = 0; j < nq; ++j) {
        const double qdd = data.dq_mid(j, i) * a[i] + data.ddq_mid(j, i) * b_mid;
        const double limit = data.acceleration_limit[j];
        v.max_relative_acceleration_violation =
            std::max(v.max_relative_acceleration_violation, violation(qdd, -limit, limit) / limit);
      }
    }
  }
  // Grid points: both one-sided accelerations (a jumps there).
  for (int i = 0; i < N; ++i) {
    for (int side = 0; side < 2; ++side) {
      const int interval = side == 0 ? std::min(i, K - 1) : std::max(i - 1, 0);
      for (int j = 0; j < nq; ++j) {
        const double tau = data.m_grid(j, i) * a[interval] + data.c_grid(j, i) * b[i] + data.g_grid(j, i);
        if (side == 0) v.tau_grid(j, i) = tau;
        const double excess = violation(tau, data.tau_min[j], data.tau_max[j]);
        v.max_grid_torque_violation = std::max(v.max_grid_torque_violation, excess);
        v.max_relative_grid_torque_violation = std::max(v.max_relative_grid_torque_violation, excess / limitScale(j));
      }
    }
    if (data.velocity_limit.size() == nq) {
      for (int j = 0; j < nq; ++j) {
        const double qd = std::abs(data.dq_grid(j, i)) * std::sqrt(std::max(b[i], 0.0));
        v.max_relative_velocity_violation =
            std::max(v.max_relative_velocity_violation, std::max(0.0, qd - data.velocity_limit[j]) / data.velocity_limit[j]);
      }
    }
  }
  v.boundary_residual = std::abs(b[0] - data.b_init);
  if (data.b_end) v.boundary_residual = std::max(v.boundary_residual, std::abs(b[N - 1] - *data.b_end));
  if (data.t_catch) v.t_catch_violation = std::max(0.0, v.duration - *data.t_catch);
  switch (data.objective) {
    case PathObjective::kTime:
      v.objective = v.duration;
      break;
    case PathObjective::kEnergy:
      v.objective = v.energy;
      break;
    case PathObjective::kTimeEnergy:
      v.objective = v.duration + data.gamma * v.energy;
      break;
  }

  if (v.max_relative_torque_violation > tolerances.torque_relative) {
    fail("torque limit violated at a midpoint by " + std::to_string(v.max_torque_violation) + " Nm");
  }
  if (v.min_b < -tolerances.negative_b) fail("b < 0 (min b = " + std::to_string(v.min_b) + ")");
  if (v.max_dynamics_residual > tolerances.dynamics) {
    fail("dynamics residual " + std::to_string(v.max_dynamics_residual) + " exceeds the tolerance");
  }
  if (v.boundary_residual > tolerances.dynamics) {
    fail("boundary condition missed by " + std::to_string(v.boundary_residual));
  }
  if (v.max_relative_velocity_violation > tolerances.limit_relative) fail("joint velocity limit violated");
  if (v.max_relative_acceleration_violation > tolerances.limit_relative) fail("joint acceleration limit violated");
  if (!std::isfinite(v.duration)) fail("the motion never ends (b_i = b_{i+1} = 0 on an interval)");
  if (data.t_catch && v.t_catch_violation > tolerances.limit_relative * *data.t_catch) {
    fail("T = " + std::to_string(v.duration) + " s exceeds T_catch = " + std::to_string(*data.t_catch) + " s");
  }
  v.passed = v.failure.empty();
}

PathVerification verifyAndDowngrade(const PathParameterProblem& problem, SolveResult& result,
                                    const VerificationTolerances& tolerances) {
  if (!result.hasSolution() || result.x.size() != problem.numVariables()) return {};
  Eigen::VectorXd a, b;
  problem.unpack(result.x, a, b);
  PathVerification verification = verifyPathSolution(problem.data(), a, b, tolerances);
  for (const auto& [key, value] : verification.figures()) result.diagnostics["verify." + key] = value;
  result.objective_value = verification.objective;
  if (result.status == SolveStatus::kOptimal && !verification.passed) {
    result.status = SolveStatus::kVerificationFailed;
    result.message = "verifier: " + verification.failure;
  }
  return verification;
}

}  // namespace catchopt
