#pragma once
// The path-parameter NLPs: time-optimal, energy-optimal and time-energy
// (Verscheure et al., IEEE TAC 2009; the report's discretized problem), on the
// grid of PathParameterData (see path_parameter_data.hpp and
// docs/formulation.md).
//
// The time of interval i is dt_i = 2 ds / (sqrt(b_i) + sqrt(b_{i+1})), whose
// derivatives are unbounded at b = 0 -- and b_{N-1} = b_end = 0 is the
// default (the arm stops at the catch point). Two devices handle it:
//
//  * SqrtDevice::kSpeedVariables (default): speed variables e_i >= 0 with the
//    convex constraint e_i^2 <= b_i and dt_i = 2 ds / (e_i + e_{i+1}).
//    T, E and the T_catch constraint all decrease in e, so the relaxation is
//    exact at the optimum (e_i = sqrt(b_i)); every function is smooth where
//    e_i + e_{i+1} > 0, which holds at any point of finite T. The problem
//    stays convex (tau^2 / y and 1 / y are jointly convex for y > 0).
//  * SqrtDevice::kFloor: dt_i = 2 ds / (sqrt(b_i + eps) + sqrt(b_{i+1} + eps)),
//    eps = floor_epsilon. Every dt_i comes out short by O(sqrt(eps)) near
//    b = 0, so an active T_catch is overrun and the energy optimum moves by
//    about 4 sqrt(eps) relative (measured in tests/solvers/ipopt); the time optimum
//    does not move (its b is the largest profile the limits allow).
//
// Variable layouts (x):
//   default:                 [a_0..a_{N-2}, b_0..b_{N-1}, (e_0..e_{N-1})]
//   eliminate_acceleration:  [b_0..b_{N-1}, (e_0..e_{N-1})],
//                            a_i = (b_{i+1} - b_i) / (2 ds) substituted.
// (e only with kSpeedVariables.) b_0 = b_init and b_{N-1} = b_end are fixed
// variable bounds (lower == upper), and joint speed limits
// Q_kj b_i <= qd_max_j^2 (k = i - 1, i; constraint/joint_velocity.hpp) are
// upper bounds on b_i, so with
// eliminate_acceleration every equality of the problem is a fixed-variable
// bound and the constraints are inequalities only.
//
// Constraint rows, in this order:
//   dynamics   b_{i+1} - b_i - 2 ds a_i = 0        N - 1 rows (default layout only)
//   path constraints, one block per kind of the problem's PathConstraintSet
//   (constraint.hpp), in the set's order; within a block interval-major:
//   row (i, r) for the kind's r-th canonical row of interval i,
//     lower <= A_a a_i + A_b0 b_i + A_b1 b_{i+1} + offset <= upper
//   (eliminated layout: a_i substituted). The default set gives
//     torque   tau_min <= m a_i + c (b_i + b_{i+1})/2 + g <= tau_max, row (i, j)
//                                                    (N - 1) nq rows
//     accel.   |q' a_i + q'' (b_i + b_{i+1})/2| <= acc_max   (N - 1) nq rows, if data has limits
//   speed      e_i^2 - b_i <= 0 for every free b_i   (kSpeedVariables; fixed b_i give e_i <= sqrt(b_i))
//   time       T(x) <= T_catch                       1 row, if a kind limits T (data.t_catch)
// The kinds' point bounds (joint speed: b_i <= qd_max_j^2 / Q_kj, k = i - 1, i)
// are variable bounds on b_i (and e_i <= sqrt of the upper one).
//
// Every objective is a sum of squares, f = 2 * 1/2 sum_k r_k^2 with
// r = sqrt(dt_i) (time part) and sqrt(w dt_i) tau_ij / tau_max_j (energy
// part, w = 1 or gamma), so the residual form is offered for all of them
// (residualScale() == 2).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "catchopt/core/enum_text.hpp"
#include "catchopt/problems/path_parameter_problem.hpp"

namespace catchopt {

enum class SqrtDevice {
  kSpeedVariables,  ///< e_i >= 0, e_i^2 <= b_i, dt_i = 2 ds / (e_i + e_{i+1})
  kFloor,           ///< dt_i = 2 ds / (sqrt(b_i + eps) + sqrt(b_{i+1} + eps))
};

/// The names of SqrtDevice in files and flags (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<SqrtDevice>, 2> enumNames(SqrtDevice) {
  return {{{SqrtDevice::kSpeedVariables, "speed_variables"}, {SqrtDevice::kFloor, "floor"}}};
}
/// Inverse of toString; nullopt for an unknown name.
inline std::optional<SqrtDevice> sqrtDeviceFromString(std::string_view name) { return parseEnum<SqrtDevice>(name); }

struct PathProblemOptions {
  /// How sqrt(b) is made smooth at b = 0 (see the file comment).
  SqrtDevice device = SqrtDevice::kSpeedVariables;
  /// eps of SqrtDevice::kFloor, in the units of b (1/s^2). Measured on a
  /// 3-joint energy case with T_catch active: 1e-6 moves E by 4e-3 relative
  /// and overruns T_catch by 3e-3 s; 1e-8 by 4e-4 and 3e-4 s.
  double floor_epsilon = 1e-6;
  /// Variables b (and e) only, a substituted: for inequality-only backends
  /// (NLopt MMA/CCSAQ).
  bool eliminate_acceleration = false;

  bool IsValid(std::string* error) const;
};

/// Throws InputError with one line if data is malformed: N < 2, s_begin
/// outside [0, 1), ds inconsistent, coefficient matrices of the wrong size or
/// not finite, tau_min >= tau_max, negative b_init / b_end, non-positive
/// t_catch or limits of the wrong size or not positive.
void validatePathParameterData(const PathParameterData& data);

/// The problem min objective over data's grid, with the constraint kinds of
/// defaultPathConstraints(). Validates data, objective and options
/// (InputError); a b_init or b_end above its speed bound makes a problem
/// whose knownInfeasibility() says why (every solve: kInfeasible).
/// name(): "path_parameter/<objective>/<device>[/eliminated]",
/// e.g. "path_parameter/time/speed_variables", "path_parameter/energy/floor".
std::unique_ptr<PathParameterProblem> makePathParameterProblem(const PathParameterData& data,
                                                               const PathObjectiveSpec& objective,
                                                               const PathProblemOptions& options = {});

/// The same with the given constraint kinds (e.g. the default set plus a
/// kind of one's own; see docs/extending.md).
std::unique_ptr<PathParameterProblem> makePathParameterProblem(const PathParameterData& data,
                                                               const PathObjectiveSpec& objective,
                                                               PathConstraintSet constraints,
                                                               const PathProblemOptions& options = {});

}  // namespace catchopt
