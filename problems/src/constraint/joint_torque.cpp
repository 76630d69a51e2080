#include "catchopt/problems/constraint/joint_torque.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/problems/viscous_friction.hpp"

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

// The viscous term's bound on the safe rows of interval i: on the interval
// fv_lo <= fv(s) <= fv_hi and min(b_i, b_{i+1}) <= b(s) <= max(b_i, b_{i+1}),
// so fv(s) sqrt(b(s)) <= fv_hi sqrt(max b) for fv_hi >= 0 and <= fv_hi
// sqrt(min b) for fv_hi < 0 (the lower side likewise with fv_lo). On the
// dynamics, max / min b = (b_i + b_{i+1})/2 +- ds |a|; each piece of the
// linear bound is then offset + slope (b_i + b_{i+1})/2 + gamma |a| with
// gamma of the row side's sign (>= 0 upper, <= 0 lower), which enters the
// rows as sigma gamma a beside the margin's sigma K a (the file comment of
// the header: both signs sigma together hold the |a| form).
struct SafeViscousPiece {
  double offset = 0.0, b = 0.0, gamma = 0.0;
};

std::array<SafeViscousPiece, 2> safeViscousPieces(const PathParameterData& data, int i, int j, bool upper,
                                                  int* count) {
  const double f = upper ? data.fv_interval_max(j, i) : data.fv_interval_min(j, i);
  const double r0 = data.viscous_reference[i], r1 = data.viscous_reference[i + 1];
  // Which end of b the side needs: max b where the tangent applies, min b where the chords do.
  const bool at_max = (f >= 0.0) == upper;
  const double x_ref = at_max ? std::max(r0, r1) : std::min(r0, r1);
  const double x_hi = std::min(data.viscous_trust_upper[i], data.viscous_trust_upper[i + 1]);
  const ViscousBound bound = viscousBound(f, upper, x_ref, at_max ? x_ref : x_hi);
  std::array<SafeViscousPiece, 2> pieces{};
  const double direction = at_max ? 1.0 : -1.0;
  for (int k = 0; k < 2; ++k) {
    const AffinePiece& p = bound.pieces[static_cast<std::size_t>(k)];
    pieces[static_cast<std::size_t>(k)] = {.offset = p.offset, .b = 0.5 * p.slope,
                                           .gamma = p.slope * direction * data.ds};
  }
  *count = bound.count;
  return pieces;
}

// The safe rows of joint j on interval i (rowsPerJoint of them): per end and
// sign sigma one upper and one lower row, and with viscous friction one per
// piece of its bound (a second tangent piece is a row with no finite side).
void safeRows(const PathParameterData& data, int i, int j, std::span<IntervalRow> rows) {
  const MarginCoefficients margin = marginCoefficients(data, i, j);
  const bool viscous = data.hasViscousFriction();
  const int pieces_per_side = viscous ? 2 : 1;
  int upper_count = 1, lower_count = 1;
  std::array<SafeViscousPiece, 2> upper_pieces{}, lower_pieces{};
  if (viscous) {
    upper_pieces = safeViscousPieces(data, i, j, true, &upper_count);
    lower_pieces = safeViscousPieces(data, i, j, false, &lower_count);
  }
  std::size_t r = 0;
  for (int end = 0; end < 2; ++end) {
    const int point = i + end;
    const double m = data.m_grid(j, point), c = data.c_grid(j, point), g = data.g_grid(j, point);
    const double c0 = end == 0 ? c : 0.0, c1 = end == 1 ? c : 0.0;
    for (const double sigma : {1.0, -1.0}) {
      for (int k = 0; k < pieces_per_side; ++k) {
        const SafeViscousPiece& v = upper_pieces[static_cast<std::size_t>(k)];
        rows[r++] = {.a = m + sigma * (margin.k + v.gamma), .b0 = c0 + margin.b + v.b, .b1 = c1 + margin.b + v.b,
                     .offset = g + margin.g + v.offset, .lower = -kInfinity,
                     .upper = k < upper_count ? data.tau_max[j] : kInfinity,
                     .lower_source = {LimitKind::kTorqueMin, j}, .upper_source = {LimitKind::kTorqueMax, j}};
      }
      for (int k = 0; k < pieces_per_side; ++k) {
        const SafeViscousPiece& v = lower_pieces[static_cast<std::size_t>(k)];
        rows[r++] = {.a = m - sigma * margin.k + sigma * v.gamma, .b0 = c0 - margin.b + v.b,
                     .b1 = c1 - margin.b + v.b, .offset = g - margin.g + v.offset,
                     .lower = k < lower_count ? data.tau_min[j] : -kInfinity, .upper = kInfinity,
                     .lower_source = {LimitKind::kTorqueMin, j}, .upper_source = {LimitKind::kTorqueMax, j}};
      }
    }
  }
}

// The midpoint rows of joint j on interval i: one two-sided row, or with
// viscous friction two upper and two lower rows (the pieces of the bound of
// fv_mid sqrt(b_mid), b_mid = (b_i + b_{i+1})/2, around the midpoint
// reference within the midpoint's trust region).
void midpointRows(const PathParameterData& data, int i, int j, std::span<IntervalRow> rows) {
  const double b = 0.5 * data.c_mid(j, i);
  const IntervalRow base = {.a = data.m_mid(j, i), .b0 = b, .b1 = b, .offset = data.g_mid(j, i),
                            .lower = data.tau_min[j], .upper = data.tau_max[j],
                            .lower_source = {LimitKind::kTorqueMin, j}, .upper_source = {LimitKind::kTorqueMax, j}};
  if (!data.hasViscousFriction()) {
    rows[0] = base;
    return;
  }
  const double f = data.fv_mid(j, i);
  const double x_ref = 0.5 * (data.viscous_reference[i] + data.viscous_reference[i + 1]);
  const double x_hi = 0.5 * (data.viscous_trust_upper[i] + data.viscous_trust_upper[i + 1]);
  std::size_t r = 0;
  for (const bool upper : {true, false}) {
    const ViscousBound bound = viscousBound(f, upper, x_ref, x_hi);
    for (int k = 0; k < 2; ++k) {
      const AffinePiece& p = bound.pieces[static_cast<std::size_t>(k)];
      IntervalRow row = base;
      row.b0 += 0.5 * p.slope;
      row.b1 += 0.5 * p.slope;
      row.offset += p.offset;
      const bool active = k < bound.count;
      row.lower = upper || !active ? -kInfinity : data.tau_min[j];
      row.upper = !upper || !active ? kInfinity : data.tau_max[j];
      rows[r++] = row;
    }
  }
}

int rowsPerJoint(const PathParameterData& data) {
  const int factor = data.hasViscousFriction() ? 2 : 1;
  return isSafe(data) ? JointTorqueConstraint::kSafeRowsPerJoint * factor : (factor == 2 ? 4 : 1);
}

// The exact viscous torque's extremes over interval i (safe check): fv in
// [fv_lo, fv_hi], b between its ends.
void safeViscousRange(const PathParameterData& data, int i, int j, double b0, double b1, double* high,
                      double* low) {
  const double root_max = std::sqrt(std::max({b0, b1, 0.0})), root_min = std::sqrt(std::max(std::min(b0, b1), 0.0));
  const double f_hi = data.fv_interval_max(j, i), f_lo = data.fv_interval_min(j, i);
  *high = f_hi >= 0.0 ? f_hi * root_max : f_hi * root_min;
  *low = f_lo >= 0.0 ? f_lo * root_min : f_lo * root_max;
}
}  // namespace

double safeTorqueMargin(const PathParameterData& data, int i, int j, double a, double b0, double b1) {
  const MarginCoefficients margin = marginCoefficients(data, i, j);
  return margin.k * std::abs(a) + margin.b * (b0 + b1) + margin.g;
}

int JointTorqueConstraint::rowsPerInterval(const PathParameterData& data) const {
  return rowsPerJoint(data) * data.numJoints();
}

namespace {
std::string viscousInvalidReason(const PathParameterData& data) {
  const int nq = data.numJoints(), K = data.numIntervals(), N = data.num_points;
  const auto fits = [](const Eigen::MatrixXd& m, int rows, int cols) {
    return m.rows() == rows && m.cols() == cols && m.allFinite();
  };
  if (!fits(data.fv_mid, nq, K) || !fits(data.fv_grid, nq, N) ||
      (data.fv_dense.size() > 0 && !fits(data.fv_dense, nq, data.numDenseSamples())) ||
      (data.numDenseSamples() > 0 && data.fv_dense.size() == 0)) {
    return "viscous friction needs fv_mid nq x (N - 1), fv_grid nq x N and fv_dense beside the dense samples, finite";
  }
  if (isSafe(data) && (!fits(data.fv_interval_max, nq, K) || !fits(data.fv_interval_min, nq, K))) {
    return "viscous friction in the safe discretization needs fv_interval_max/_min, nq x (N - 1), finite";
  }
  if (data.viscous_reference.size() != N || data.viscous_trust_upper.size() != N ||
      !data.viscous_reference.allFinite() || (data.viscous_reference.array() < 0.0).any() ||
      !(data.viscous_trust_upper.array() >= data.viscous_reference.array()).all()) {
    return "viscous friction needs viscous_reference >= 0 and viscous_trust_upper >= it, dim N (setViscousReference)";
  }
  return {};
}
}  // namespace

std::string JointTorqueConstraint::invalidReason(const PathParameterData& data) const {
  if (data.hasViscousFriction()) {
    if (std::string reason = viscousInvalidReason(data); !reason.empty()) return reason;
  }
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
  const auto per_joint = static_cast<std::size_t>(rowsPerJoint(data));
  for (int j = 0; j < data.numJoints(); ++j) {
    const std::span<IntervalRow> joint_rows = rows.subspan(per_joint * static_cast<std::size_t>(j), per_joint);
    if (isSafe(data)) {
      safeRows(data, i, j, joint_rows);
    } else {
      midpointRows(data, i, j, joint_rows);
    }
  }
}

void JointTorqueConstraint::tightenPointBound(const PathParameterData& data, int i, PointBound& bound) const {
  if (!data.hasViscousFriction()) return;
  const double upper = data.viscous_trust_upper[i];
  if (upper < bound.upper) {
    bound.upper = upper;
    bound.upper_source = {LimitKind::kOther, -1, "viscous_trust_region"};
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
      double high = 0.0, low = 0.0;
      if (data.hasViscousFriction()) safeViscousRange(data, i, j, b0, b1, &high, &low);
      excess = std::max(boundViolation(std::max(tau0, tau1) + margin + high, data.tau_min[j], data.tau_max[j]),
                        boundViolation(std::min(tau0, tau1) - margin + low, data.tau_min[j], data.tau_max[j]));
    } else {
      double tau = data.m_mid(j, i) * a + data.c_mid(j, i) * b_mid + data.g_mid(j, i);
      if (data.hasViscousFriction()) tau += viscousTerm(data.fv_mid(j, i), b_mid);  // exact, not the bound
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
