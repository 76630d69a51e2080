// The independent verifier: recomputes everything from (a, b) with the exact
// sqrt(b), whichever device or backend produced them.
#include "catchopt/problems/path_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "catchopt/problems/viscous_friction.hpp"

namespace catchopt {

bool VerificationTolerances::IsValid(std::string* error) const {
  for (double value : {torque_relative, dynamics, negative_b, limit_relative, torque_dense_relative}) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      if (error != nullptr) *error = "verification tolerances must be finite and >= 0";
      return false;
    }
  }
  return true;
}

std::map<std::string, double> PathVerification::figures() const {
  std::map<std::string, double> figures = {
      {"max_torque_violation", max_torque_violation},
      {"max_relative_torque_violation", max_relative_torque_violation},
      {"max_grid_torque_violation", max_grid_torque_violation},
      {"max_relative_grid_torque_violation", max_relative_grid_torque_violation},
      {"max_torque_violation_dense", max_torque_violation_dense},
      {"min_b", min_b},
      {"max_dynamics_residual", max_dynamics_residual},
      {"boundary_residual", boundary_residual},
      {"max_relative_velocity_violation", max_relative_velocity_violation},
      {"max_velocity_violation_dense", max_velocity_violation_dense},
      {"max_relative_acceleration_violation", max_relative_acceleration_violation},
      {"duration_s", duration},
      {"energy", energy},
      {"objective", objective},
      {"t_catch_violation", t_catch_violation},
      {"passed", passed ? 1.0 : 0.0},
  };
  for (const ConstraintCheck& check : constraint_checks) {
    if (check.report_absolute) figures.emplace("max_" + check.name + "_violation", check.max_violation);
    figures.emplace("max_relative_" + check.name + "_violation", check.max_relative_violation);
  }
  return figures;
}

namespace {

// T, E and the torques from (a, b) with the exact sqrt(b); the grid torques
// are a diagnostic of the collocation (the file comment).
void measureMotion(const PathParameterData& data, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   PathVerification& v) {
  const int N = data.num_points;
  const int K = data.numIntervals();
  const int nq = data.numJoints();
  // max(|tau_min_j|, |tau_max_j|), the scale of joint j's relative violations.
  auto limitScale = [&data](int j) { return std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j])); };
  v.tau_mid.resize(nq, K);
  v.tau_grid.resize(nq, N);
  v.dt.resize(K);
  v.min_b = b.minCoeff();
  v.duration = 0.0;
  v.energy = 0.0;
  for (int i = 0; i < K; ++i) {
    const double b_mid = 0.5 * (b[i] + b[i + 1]);
    v.tau_mid.col(i) = data.m_mid.col(i) * a[i] + data.c_mid.col(i) * b_mid + data.g_mid.col(i);
    // The exact viscous torque, not the optimizer's linear bound.
    if (data.hasViscousFriction()) v.tau_mid.col(i) += data.fv_mid.col(i) * std::sqrt(std::max(b_mid, 0.0));
    v.max_dynamics_residual = std::max(v.max_dynamics_residual, std::abs(b[i + 1] - b[i] - 2.0 * a[i] * data.ds));
    // With a constant on the interval, s' is linear in t and this is exact.
    const double speed_sum = std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b[i + 1], 0.0));
    v.dt[i] = speed_sum > 0.0 ? 2.0 * data.ds / speed_sum : std::numeric_limits<double>::infinity();
    v.duration += v.dt[i];
    v.energy += (v.tau_mid.col(i).array() / data.tau_max.array()).square().sum() * v.dt[i];
  }
  // Grid points: both one-sided accelerations (a jumps there).
  for (int i = 0; i < N; ++i) {
    for (int side = 0; side < 2; ++side) {
      const int interval = side == 0 ? std::min(i, K - 1) : std::max(i - 1, 0);
      for (int j = 0; j < nq; ++j) {
        double tau = data.m_grid(j, i) * a[interval] + data.c_grid(j, i) * b[i] + data.g_grid(j, i);
        if (data.hasViscousFriction()) tau += viscousTerm(data.fv_grid(j, i), b[i]);
        if (side == 0) v.tau_grid(j, i) = tau;
        const double excess = boundViolation(tau, data.tau_min[j], data.tau_max[j]);
        v.max_grid_torque_violation = std::max(v.max_grid_torque_violation, excess);
        v.max_relative_grid_torque_violation = std::max(v.max_relative_grid_torque_violation, excess / limitScale(j));
      }
    }
  }
  v.boundary_residual = std::abs(b[0] - data.b_init);
  if (data.b_end) v.boundary_residual = std::max(v.boundary_residual, std::abs(b[N - 1] - *data.b_end));
}

// The torque on the dense resampling: on interval i, at s = s_i + k ds / S,
// b = b_i + (b_{i+1} - b_i) k / S (b linear in s) and a = a_i.
void measureDenseTorque(const PathParameterData& data, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        PathVerification& v) {
  const int S = data.dense_samples;
  if (S <= 0 || data.m_dense.cols() != data.numDenseSamples()) return;
  v.max_torque_violation_dense = 0.0;
  v.s_torque_violation_dense = data.s_begin;
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int k = 0; k <= S; ++k) {
      const int p = i * S + k;
      const double fraction = static_cast<double>(k) / S;
      const double b_s = b[i] + (b[i + 1] - b[i]) * fraction;
      for (int j = 0; j < data.numJoints(); ++j) {
        double tau = data.m_dense(j, p) * a[i] + data.c_dense(j, p) * b_s + data.g_dense(j, p);
        if (data.hasViscousFriction()) tau += viscousTerm(data.fv_dense(j, p), b_s);
        const double scale = std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j]));
        const double excess = boundViolation(tau, data.tau_min[j], data.tau_max[j]) / scale;
        if (excess > v.max_torque_violation_dense) {
          v.max_torque_violation_dense = excess;
          v.s_torque_violation_dense = data.gridPoint(i) + fraction * data.ds;
        }
      }
    }
  }
}

// The joint speeds on the dense samples of data.dq_dense, b linear in s on
// each interval (b' = 2a, a constant): relative to the limit.
double denseSpeedViolation(const PathParameterData& data, const Eigen::VectorXd& b) {
  const int M = data.speed_samples_per_interval;
  if (data.velocity_limit.size() == 0 || M < 1) return 0.0;
  double worst = 0.0;
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int k = 0; k <= M; ++k) {
      const double fraction = static_cast<double>(k) / M;
      const double speed = std::sqrt(std::max((1.0 - fraction) * b[i] + fraction * b[i + 1], 0.0));
      for (int j = 0; j < data.numJoints(); ++j) {
        const double qd = std::abs(data.dq_dense(j, i * M + k)) * speed;
        worst = std::max(worst, (qd - data.velocity_limit[j]) / data.velocity_limit[j]);
      }
    }
  }
  return worst;
}

// The worst violation of one kind's interval rows and point bounds.
ConstraintCheck checkKind(const PathConstraint& constraint, const PathParameterData& data, const Eigen::VectorXd& a,
                          const Eigen::VectorXd& b) {
  ConstraintCheck check;
  check.name = std::string(constraint.name());
  check.report_absolute = constraint.reportsAbsoluteViolation();
  auto take = [&check](const ConstraintViolation& violation) {
    check.max_violation = std::max(check.max_violation, violation.absolute);
    check.max_relative_violation = std::max(check.max_relative_violation, violation.relative);
  };
  if (constraint.rowsPerInterval(data) > 0) {
    for (int i = 0; i < data.numIntervals(); ++i) take(constraint.intervalViolation(data, i, a[i], b[i], b[i + 1]));
  }
  if (constraint.boundsPoints(data)) {
    for (int i = 0; i < data.num_points; ++i) take(constraint.pointViolation(data, i, b[i]));
  }
  return check;
}

// The named figures of the built-in kinds (kept for result records).
void fillNamedFigures(const ConstraintCheck& check, PathVerification& v) {
  if (check.name == "torque") {
    v.max_torque_violation = check.max_violation;
    v.max_relative_torque_violation = check.max_relative_violation;
  } else if (check.name == "velocity") {
    v.max_relative_velocity_violation = check.max_relative_violation;
  } else if (check.name == "acceleration") {
    v.max_relative_acceleration_violation = check.max_relative_violation;
  }
}

}  // namespace

PathVerification verifyPathSolution(const PathConstraintSet& constraints, const PathParameterData& data,
                                    const PathObjectiveSpec& objective, const Eigen::VectorXd& a,
                                    const Eigen::VectorXd& b, const VerificationTolerances& tolerances) {
  PathVerification v;
  verifyPathSolution(constraints, data, objective, a, b, tolerances, v);
  return v;
}

namespace {
// Every figure of v back to its initial value; matrices and the check list
// keep their storage, so a verifier called every sample allocates nothing.
void resetVerification(PathVerification& v) {
  v.max_torque_violation = v.max_relative_torque_violation = 0.0;
  v.max_grid_torque_violation = v.max_relative_grid_torque_violation = 0.0;
  v.max_dynamics_residual = v.boundary_residual = 0.0;
  v.max_relative_velocity_violation = v.max_relative_acceleration_violation = 0.0;
  v.max_velocity_violation_dense = 0.0;
  v.min_b = v.duration = v.energy = v.objective = std::numeric_limits<double>::quiet_NaN();
  v.t_catch_violation = 0.0;
  v.max_torque_violation_dense = v.s_torque_violation_dense = std::numeric_limits<double>::quiet_NaN();
  v.constraint_checks.clear();
  v.passed = false;
  v.failure.clear();
}
}  // namespace

void verifyPathSolution(const PathConstraintSet& constraints, const PathParameterData& data,
                        const PathObjectiveSpec& objective, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const VerificationTolerances& tolerances, PathVerification& v) {
  const int N = data.num_points;
  const int K = data.numIntervals();
  if (a.size() != K || b.size() != N) {
    throw std::invalid_argument("verifyPathSolution: a must have dim N - 1 = " + std::to_string(K) + " and b dim N = " +
                                std::to_string(N));
  }
  resetVerification(v);
  if (!a.allFinite() || !b.allFinite()) {
    v.failure = "the solution is not finite";
    return;
  }
  measureMotion(data, a, b, v);
  measureDenseTorque(data, a, b, v);
  v.max_velocity_violation_dense = denseSpeedViolation(data, b);
  v.objective = objective.value(v.duration, v.energy);

  // The first failed check, one line (a message is built only on failure).
  auto fail = [&v](const std::string& text) {
    if (v.failure.empty()) v.failure = text;
  };
  for (const auto& constraint : constraints) {
    if (constraint->rowsPerInterval(data) > 0 || constraint->boundsPoints(data)) {
      const ConstraintCheck check = checkKind(*constraint, data, a, b);
      if (check.max_relative_violation > constraint->verificationTolerance(tolerances)) {
        fail(constraint->failureMessage(data, {check.max_violation, check.max_relative_violation}, v.duration));
      }
      fillNamedFigures(check, v);
      v.constraint_checks.push_back(check);
    }
  }
  if (data.discretization == Discretization::kSafe && !(v.max_torque_violation_dense <= tolerances.torque_dense_relative)) {
    fail(std::isnan(v.max_torque_violation_dense)
             ? std::string("the safe discretization's torque limits are unchecked: the data has no dense samples")
             : "torque limit exceeded between grid points by " + std::to_string(v.max_torque_violation_dense) +
                   " (relative, dense resampling at s = " + std::to_string(v.s_torque_violation_dense) + ")");
  }
  if (v.max_velocity_violation_dense > tolerances.limit_relative) {
    fail("joint speed above its limit between the grid points by " + std::to_string(v.max_velocity_violation_dense) +
         " (relative, dense resampling)");
  }
  if (v.min_b < -tolerances.negative_b) fail("b < 0 (min b = " + std::to_string(v.min_b) + ")");
  if (v.max_dynamics_residual > tolerances.dynamics) {
    fail("dynamics residual " + std::to_string(v.max_dynamics_residual) + " exceeds the tolerance");
  }
  if (v.boundary_residual > tolerances.dynamics) {
    fail("boundary condition missed by " + std::to_string(v.boundary_residual));
  }
  if (!std::isfinite(v.duration)) fail("the motion never ends (b_i = b_{i+1} = 0 on an interval)");
  for (const auto& constraint : constraints) {
    if (!constraint->limitsTotalTime(data)) continue;
    const ConstraintViolation violation = constraint->totalTimeViolation(data, v.duration);
    v.t_catch_violation = std::max(v.t_catch_violation, violation.absolute);
    if (violation.relative > constraint->verificationTolerance(tolerances)) {
      fail(constraint->failureMessage(data, violation, v.duration));
    }
  }
  v.passed = v.failure.empty();
}

PathVerification verifyPathSolution(const PathParameterData& data, const PathObjectiveSpec& objective,
                                    const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                    const VerificationTolerances& tolerances) {
  return verifyPathSolution(defaultPathConstraints(), data, objective, a, b, tolerances);
}

PathVerification verifyAndDowngrade(const PathParameterProblem& problem, SolveResult& result,
                                    const VerificationTolerances& tolerances) {
  if (!result.hasSolution() || result.x.size() != problem.numVariables()) return {};
  Eigen::VectorXd a, b;
  problem.unpack(result.x, a, b);
  PathVerification verification =
      verifyPathSolution(problem.pathConstraints(), problem.data(), problem.objectiveSpec(), a, b, tolerances);
  for (const auto& [key, value] : verification.figures()) result.diagnostics["verify." + key] = value;
  result.objective_value = verification.objective;
  if (result.status == SolveStatus::kOptimal && !verification.passed) {
    result.status = SolveStatus::kVerificationFailed;
    result.message = "verifier: " + verification.failure;
  }
  return verification;
}

}  // namespace catchopt
