// PathConstraint's defaults (from the canonical rows) and the set helpers.
#include "catchopt/problems/constraint.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "catchopt/problems/constraint/catch_time.hpp"
#include "catchopt/problems/constraint/joint_acceleration.hpp"
#include "catchopt/problems/constraint/joint_torque.hpp"
#include "catchopt/problems/constraint/joint_velocity.hpp"
#include "catchopt/problems/path_verifier.hpp"

namespace catchopt {

double boundViolation(double value, double lower, double upper) {
  return std::max({0.0, lower - value, value - upper});
}

namespace {
// The relative scale of a two-sided limit: its larger finite end (1 if none is).
double limitScale(double lower, double upper) {
  double scale = 0.0;
  if (lower > -kInfinity) scale = std::max(scale, std::abs(lower));
  if (upper < kInfinity) scale = std::max(scale, std::abs(upper));
  return scale > 0.0 ? scale : 1.0;
}

// Rows of one interval for the default violation: a kind with more rows than
// this overrides intervalViolation (the built-in kinds have one per joint).
constexpr int kMaxDefaultRows = 64;
}  // namespace

ConstraintViolation PathConstraint::intervalViolation(const PathParameterData& data, int i, double a, double b0,
                                                      double b1) const {
  std::array<IntervalRow, kMaxDefaultRows> rows;
  const int count = std::min(rowsPerInterval(data), kMaxDefaultRows);
  intervalRows(data, i, std::span<IntervalRow>(rows.data(), static_cast<std::size_t>(count)));
  ConstraintViolation worst;
  for (int r = 0; r < count; ++r) {
    const IntervalRow& row = rows[static_cast<std::size_t>(r)];
    const double value = row.a * a + row.b0 * b0 + row.b1 * b1 + row.offset;
    const double excess = boundViolation(value, row.lower, row.upper);
    worst.absolute = std::max(worst.absolute, excess);
    worst.relative = std::max(worst.relative, excess / limitScale(row.lower, row.upper));
  }
  return worst;
}

ConstraintViolation PathConstraint::pointViolation(const PathParameterData& data, int i, double b) const {
  PointBound bound;
  bound.lower = -kInfinity;  // b >= 0 is checked by the verifier itself
  tightenPointBound(data, i, bound);
  const double excess = boundViolation(b, bound.lower, bound.upper);
  return {excess, excess / limitScale(bound.lower, bound.upper)};
}

ConstraintViolation PathConstraint::totalTimeViolation(const PathParameterData& data, double duration) const {
  if (!limitsTotalTime(data)) return {};
  const double limit = totalTimeLimit(data);
  const double excess = std::max(0.0, duration - limit);
  return {excess, excess / limit};
}

double PathConstraint::verificationTolerance(const VerificationTolerances& tolerances) const {
  return tolerances.limit_relative;
}

std::string PathConstraint::failureMessage(const PathParameterData& /*data*/, const ConstraintViolation& worst,
                                           double /*duration*/) const {
  return std::string(name()) + " constraint violated by " + std::to_string(worst.relative) + " (relative)";
}

const PathConstraintSet& defaultPathConstraints() {
  static const PathConstraintSet set = {
      std::make_shared<JointTorqueConstraint>(),
      std::make_shared<JointVelocityConstraint>(),
      std::make_shared<JointAccelerationConstraint>(),
      std::make_shared<CatchTimeConstraint>(),
  };
  return set;
}

std::optional<double> totalTimeLimit(const PathConstraintSet& constraints, const PathParameterData& data) {
  std::optional<double> limit;
  for (const auto& constraint : constraints) {
    if (!constraint->limitsTotalTime(data)) continue;
    const double value = constraint->totalTimeLimit(data);
    limit = limit ? std::min(*limit, value) : value;
  }
  return limit;
}

PointBound pointBound(const PathConstraintSet& constraints, const PathParameterData& data, int i) {
  PointBound bound;
  for (const auto& constraint : constraints) constraint->tightenPointBound(data, i, bound);
  return bound;
}

int rowsPerInterval(const PathConstraintSet& constraints, const PathParameterData& data) {
  int rows = 0;
  for (const auto& constraint : constraints) rows += constraint->rowsPerInterval(data);
  return rows;
}

}  // namespace catchopt
