#pragma once
// PathConstraint: the base class of the path constraints (as TOPP-RA's
// constraint.hpp), implementations in constraint/. A constraint kind turns
// the numbers of PathParameterData into canonical rows in the physical
// unknowns of the midpoint collocation (path_parameter_data.hpp):
//
//   interval rows (stage i = 0..N-2, unknowns a_i, b_i, b_{i+1}):
//     lower <= A_a a_i + A_b0 b_i + A_b1 b_{i+1} + offset <= upper
//   point bounds (grid point i = 0..N-1):
//     lower <= b_i <= upper
//   a total-time limit:
//     T = sum_i 2 ds / (sqrt(b_i) + sqrt(b_{i+1})) <= limit
//
// The NLP (its rows, Jacobian and Hessian), the verifier and the
// reachability analysis read only these numbers, so adding a kind is one
// class (docs/extending.md). A constraint keeps no numbers of its own: it
// reads them from the data on every call, so one object serves every
// problem and every update() of one.
//
// Structure vs numbers: rowsPerInterval() and boundsPoints() must depend only
// on which limits the data has (their sizes), never on their values; a
// problem's update() compares them to decide whether the structure is the
// same.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

struct VerificationTolerances;

/// Which limit a row or a bound comes from (diagnostics of the reachability
/// analysis and of the verifier).
enum class LimitKind {
  kTorqueMax,        ///< tau_ij <= tau_max_j
  kTorqueMin,        ///< tau_ij >= tau_min_j
  kAccelerationMax,  ///< qdd_ij <= acc_max_j
  kAccelerationMin,  ///< qdd_ij >= -acc_max_j
  kVelocity,         ///< max over the intervals next to i of q'_j^2 times b_i <= qd_max_j^2
  kNonNegative,      ///< b_i >= 0
  kBoundary,         ///< b_0 = b_init or b_{N-1} = b_end
  kNeighbourSet,     ///< the reachable / controllable set carried from the neighbouring point
  kOther,            ///< a kind without a name of its own here: LimitRef::name says which
};

/// The names of LimitKind in diagnostics (enum_text.hpp: toString).
constexpr std::array<EnumName<LimitKind>, 9> enumNames(LimitKind) {
  using enum LimitKind;
  return {{{kTorqueMax, "torque_max"}, {kTorqueMin, "torque_min"}, {kAccelerationMax, "acceleration_max"},
           {kAccelerationMin, "acceleration_min"}, {kVelocity, "velocity"}, {kNonNegative, "non_negative"},
           {kBoundary, "boundary"}, {kNeighbourSet, "neighbour_set"}, {kOther, "other"}}};
}

struct LimitRef {
  LimitKind kind = LimitKind::kNonNegative;
  int joint = -1;  ///< 0-based joint index; -1 for limits of no joint
  /// With kOther: the PathConstraint::name() of the kind (a static string).
  std::string_view name = {};
};

/// lower <= a * a_i + b0 * b_i + b1 * b_{i+1} + offset <= upper on interval i.
/// A side at or beyond +-kInfinity is absent.
struct IntervalRow {
  double a = 0.0, b0 = 0.0, b1 = 0.0, offset = 0.0;
  double lower = -kInfinity, upper = kInfinity;
  LimitRef lower_source, upper_source;
};

/// lower <= b_i <= upper at grid point i, each end tagged with its limit.
struct PointBound {
  double lower = 0.0;
  double upper = kInfinity;
  LimitRef lower_source{LimitKind::kNonNegative, -1};
  LimitRef upper_source{LimitKind::kNonNegative, -1};
};

/// The violation of a constraint kind at one interval or point: absolute in
/// the kind's own units, relative to its limit.
struct ConstraintViolation {
  double absolute = 0.0;
  double relative = 0.0;
};

class PathConstraint {
 public:
  virtual ~PathConstraint() = default;

  /// A short name, e.g. "torque": the verifier reports it as
  /// max_relative_<name>_violation (and max_<name>_violation).
  virtual std::string_view name() const = 0;

  // ---- Structure (depends on which limits data has, not on their values) ----

  /// Interval rows per interval (0: none, e.g. the limits are absent).
  virtual int rowsPerInterval(const PathParameterData& /*data*/) const { return 0; }
  /// True if this kind bounds b_i at some grid point.
  virtual bool boundsPoints(const PathParameterData& /*data*/) const { return false; }
  /// True if this kind imposes a total-time limit.
  virtual bool limitsTotalTime(const PathParameterData& /*data*/) const { return false; }

  /// Why data's limits for this kind are malformed (wrong size, not finite,
  /// not positive), or empty if they are fine. Callers prefix their context.
  virtual std::string invalidReason(const PathParameterData& /*data*/) const { return {}; }

  // ---- Numbers ----

  /// Writes the rows of interval i: rows has dim rowsPerInterval(data).
  /// Allocates nothing.
  virtual void intervalRows(const PathParameterData& /*data*/, int /*i*/, std::span<IntervalRow> /*rows*/) const {}
  /// Tightens bound to this kind's bounds on b_i (a tighter end replaces the
  /// old one and its source; a looser one is ignored). Allocates nothing.
  virtual void tightenPointBound(const PathParameterData& /*data*/, int /*i*/, PointBound& /*bound*/) const {}
  /// The total-time limit (only where limitsTotalTime(data)).
  virtual double totalTimeLimit(const PathParameterData& /*data*/) const { return kInfinity; }

  // ---- Verification (from the returned a, b; see path_verifier.hpp) ----

  /// The worst violation of interval i's rows at (a_i, b_i, b_{i+1}). The
  /// default evaluates the canonical rows; a kind may recompute its physical
  /// quantity (torque, acceleration) in the form its model states.
  virtual ConstraintViolation intervalViolation(const PathParameterData& data, int i, double a, double b0,
                                                double b1) const;
  /// The worst violation of point i's bounds at b_i (the default reads
  /// tightenPointBound; b >= 0 is the verifier's own check).
  virtual ConstraintViolation pointViolation(const PathParameterData& data, int i, double b) const;
  /// The violation of the total-time limit at T (absolute in s, relative to
  /// the limit).
  virtual ConstraintViolation totalTimeViolation(const PathParameterData& data, double duration) const;
  /// The relative tolerance the verifier allows this kind.
  virtual double verificationTolerance(const VerificationTolerances& tolerances) const;
  /// The one-line failure of a violation beyond the tolerance.
  virtual std::string failureMessage(const PathParameterData& data, const ConstraintViolation& worst,
                                     double duration) const;
  /// True if the verifier reports max_<name>_violation (absolute) besides
  /// the relative figure.
  virtual bool reportsAbsoluteViolation() const { return false; }
};

/// The constraints of one problem, in row order. Shared: the objects hold no
/// numbers, so copies of a set are cheap and alike.
using PathConstraintSet = std::vector<std::shared_ptr<const PathConstraint>>;

/// The kinds that PathParameterData describes, in the NLP's row order:
/// joint torque, joint velocity, joint acceleration, T_catch. Each is
/// present in every set and emits nothing where its limits are absent.
const PathConstraintSet& defaultPathConstraints();

/// The set's total-time limit (the least of its kinds'), nullopt if none.
std::optional<double> totalTimeLimit(const PathConstraintSet& constraints, const PathParameterData& data);

/// b_i's bounds from every kind of the set, starting at 0 <= b_i (without
/// the boundary values b_init, b_end). Allocates nothing.
PointBound pointBound(const PathConstraintSet& constraints, const PathParameterData& data, int i);

/// Rows per interval over the whole set.
int rowsPerInterval(const PathConstraintSet& constraints, const PathParameterData& data);

/// Violation of lower <= value <= upper (0 inside).
double boundViolation(double value, double lower, double upper);

}  // namespace catchopt
