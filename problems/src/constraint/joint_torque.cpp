#include "catchopt/problems/constraint/joint_torque.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/problems/path_verifier.hpp"

namespace catchopt {

namespace {
bool isSafe(const PathParameterData& data) { return data.discretization == Discretization::kSafe; }

// The margin's coefficients (the header): mu = K |a| + B' (b_i + b_{i+1}) + G'.
struct MarginCoefficients {
  double k = 0.0, b = 0.0, g = 0.0;
};

MarginCoefficients marginCoefficients(const PathParameterData& data, int i, int j) {
  const double ds = data.ds, w = ds * ds / 8.0;
  const double curvature_b = data.torque_curvature_b(j, i);
  return {.k = w * (data.torque_curvature_a(j, i) + curvature_b * ds),
          .b = 0.5 * w * curvature_b,
          .g = w * data.torque_curvature_g(j, i) + data.torque_jump(j, i)};
}

double limitScale(const PathParameterData& data, int j) {
  return std::max(std::abs(data.tau_min[j]), std::abs(data.tau_max[j]));
}

// The safe rows of joint j on interval i (kSafeRowsPerJoint of them).
void safeRows(const PathParameterData& data, int i, int j, std::span<IntervalRow> rows) {
  const MarginCoefficients margin = marginCoefficients(data, i, j);
  std::size_t r = 0;
  for (int end = 0; end < 2; ++end) {
    const int point = i + end;
    const double m = data.m_grid(j, point), c = data.c_grid(j, point), g = data.g_grid(j, point);
    const double c0 = end == 0 ? c : 0.0, c1 = end == 1 ? c : 0.0;
    for (const double sigma : {1.0, -1.0}) {
      rows[r++] = {.a = m + sigma * margin.k, .b0 = c0 + margin.b, .b1 = c1 + margin.b, .offset = g + margin.g,
                   .lower = -kInfinity, .upper = data.tau_max[j], .lower_source = {LimitKind::kTorqueMin, j},
                   .upper_source = {LimitKind::kTorqueMax, j}};
      rows[r++] = {.a = m - sigma * margin.k, .b0 = c0 - margin.b, .b1 = c1 - margin.b, .offset = g - margin.g,
                   .lower = data.tau_min[j], .upper = kInfinity, .lower_source = {LimitKind::kTorqueMin, j},
                   .upper_source = {LimitKind::kTorqueMax, j}};
    }
  }
}
}  // namespace

double safeTorqueMargin(const PathParameterData& data, int i, int j, double a, double b0, double b1) {
  const MarginCoefficients margin = marginCoefficients(data, i, j);
  return margin.k * std::abs(a) + margin.b * (b0 + b1) + margin.g;
}

int JointTorqueConstraint::rowsPerInterval(const PathParameterData& data) const {
  return isSafe(data) ? kSafeRowsPerJoint * data.numJoints() : data.numJoints();
}

std::string JointTorqueConstraint::invalidReason(const PathParameterData& data) const {
  if (!isSafe(data)) return {};
  const int nq = data.numJoints(), K = data.numIntervals();
  for (const Eigen::MatrixXd* bound : {&data.torque_curvature_a, &data.torque_curvature_b, &data.torque_curvature_g,
                                       &data.torque_jump}) {
    if (bound->rows() != nq || bound->cols() != K || !bound->allFinite() || (bound->array() < 0.0).any()) {
      return "the safe discretization needs torque_curvature_a/_b/_g and torque_jump, nq x (N - 1), finite, >= 0";
    }
  }
  return {};
}

void JointTorqueConstraint::intervalRows(const PathParameterData& data, int i, std::span<IntervalRow> rows) const {
  if (isSafe(data)) {
    for (int j = 0; j < data.numJoints(); ++j) {
      safeRows(data, i, j, rows.subspan(static_cast<std::size_t>(kSafeRowsPerJoint * j), kSafeRowsPerJoint));
    }
    return;
  }
  for (int j = 0; j < data.numJoints(); ++j) {
    const double b = 0.5 * data.c_mid(j, i);
    rows[static_cast<std::size_t>(j)] = {.a = data.m_mid(j, i), .b0 = b, .b1 = b, .offset = data.g_mid(j, i),
                                         .lower = data.tau_min[j], .upper = data.tau_max[j],
                                         .lower_source = {LimitKind::kTorqueMin, j},
                                         .upper_source = {LimitKind::kTorqueMax, j}};
  }
}

ConstraintViolation JointTorqueConstraint::intervalViolation(const PathParameterData& data, int i, double a,
                                                             double b0, double b1) const {
  const double b_mid = 0.5 * (b0 + b1);
  ConstraintViolation worst;
  for (int j = 0; j < data.numJoints(); ++j) {
    double excess = 0.0;
    if (isSafe(data)) {
      // The end torques widened by the margin: the bound on the whole interval.
      const double margin = safeTorqueMargin(data, i, j, a, b0, b1);
      const double tau0 = data.m_grid(j, i) * a + data.c_grid(j, i) * b0 + data.g_grid(j, i);
      const double tau1 = data.m_grid(j, i + 1) * a + data.c_grid(j, i + 1) * b1 + data.g_grid(j, i + 1);
      excess = std::max(boundViolation(std::max(tau0, tau1) + margin, data.tau_min[j], data.tau_max[j]),
                        boundViolation(std::min(tau0, tau1) - margin, data.tau_min[j], data.tau_max[j]));
    } else {
      const double tau = data.m_mid(j, i) * a + data.c_mid(j, i) * b_mid + data.g_mid(j, i);
      excess = boundViolation(tau, data.tau_min[j], data.tau_max[j]);
    }
    worst.absolute = std::max(worst.absolute, excess);
    worst.relative = std::max(worst.relative, excess / limitScale(data, j));
  }
  return worst;
}

double JointTorqueConstraint::verificationTolerance(const VerificationTolerances& tolerances) const {
  return tolerances.torque_relative;
}

std::string JointTorqueConstraint::failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                                                  double /*duration*/) const {
  const char* where = isSafe(data) ? "on an interval (safe bound)" : "at a midpoint";
  return std::string("torque limit violated ") + where + " by " + std::to_string(worst.absolute) + " Nm";
}

}  // namespace catchopt
