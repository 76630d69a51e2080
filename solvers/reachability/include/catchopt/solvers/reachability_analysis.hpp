#pragma once
// Exact reachability analysis of the discretized path-parameter problem
// (the idea of TOPP-RA: Pham and Pham, "A New Approach to Time-Optimal Path
// Parameterization Based on Reachability Analysis", IEEE T-RO 34(3), 2018),
// applied to catchopt's own midpoint collocation (path_parameter_data.hpp):
//
//   stage i (interval i, i = 0..N-2), unknowns (x, y) = (b_i, b_{i+1}),
//   a_i = (y - x) / (2 ds): every canonical interval row of the constraint
//   objects (constraint.hpp), lower <= A_a a_i + A_b0 x + A_b1 y + offset <= upper;
//   with the default kinds
//     tau_min <= m_{i+1/2} a_i + c_{i+1/2} (x + y)/2 + g_{i+1/2} <= tau_max
//     |q'_{i+1/2} a_i + q''_{i+1/2} (x + y)/2| <= acc_max       (if limits)
//   point i: 0 <= b_i and the kinds' point bounds (Q_kj b_i <= qd_max_j^2,
//            k = i - 1, i, if limits: the speed on both intervals), b_0 = b_init, b_{N-1} = b_end (if fixed).
//
// Every stage constraint is a half-plane in (x, y), so the stage set S_i is a
// convex polygon. Unlike TOPP-RA, which collocates the constraints at grid
// points with the control constant on [s_i, s_{i+1}], these sets are exact
// for the very NLP the other backends solve.
//
//   controllable sets (backward):  K_{N-1} = own bounds of point N-1,
//       K_i = { x in own_i : exists y in K_{i+1}, (x, y) in S_i }
//   reachable sets (forward):      R_0 = {b_init} (within own_0),
//       R_{i+1} = { y in own_{i+1} : exists x in R_i, (x, y) in S_i }
//
// Each set is an interval (the projection of a convex polygon onto one axis).
// The problem is feasible for b_init exactly when b_init lies in K_0; the
// first stage whose reachable set is empty locates an infeasibility.
//
// Each projection is computed by Fourier-Motzkin elimination of the other
// variable (interval_projection.hpp), O(J^2) per stage for J joints, so a
// whole analysis is O(N J^2) with no LP library: the half-planes number
// 2 J (4 J with acceleration limits) and a generic LP would cost more in
// set-up than the whole elimination.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

struct ReachabilityOptions {
  /// Two interval ends closer than this (relative to max(1, |end|), in b =
  /// s'^2) count as touching: lower > upper by less is collapsed to a point
  /// rather than declared empty. Also the slack of the feasibility verdict
  /// b_init in K_0. 1e-9 moves a torque by ~1e-9 |m| / ds, far below the
  /// verifier's 1e-6 relative tolerance.
  double interval_tolerance = 1e-9;
  /// A half-plane coefficient (after scaling the row so that its largest
  /// coefficient is 1) of magnitude below this counts as zero, so a joint
  /// with m_j ~ 0 or c_j ~ 0 gives a one-variable bound instead of a division
  /// by a round-off residue. The perturbation is at most this times |b|.
  double zero_coefficient_tolerance = 1e-12;

  bool IsValid(std::string* error) const;
};

/// A closed interval [lower, upper] of b; empty when lower > upper. upper
/// may be +infinity (no limit bounds b from above).
struct BInterval {
  double lower = 0.0;
  double upper = std::numeric_limits<double>::infinity();
  bool empty() const { return !(lower <= upper); }
  bool contains(double b, double tolerance = 0.0) const { return b >= lower - tolerance && b <= upper + tolerance; }
};

// LimitKind and LimitRef (which limit a half-plane or a bound comes from)
// are declared with the constraints, in catchopt/problems/constraint.hpp.

struct ReachabilityReport {
  /// K_0..K_{N-1} (dim N). Where the backward pass empties at stage k, K_k
  /// and every earlier set are empty.
  std::vector<BInterval> controllable;
  /// R_0..R_{N-1} from data.b_init (dim N), own bounds only (not intersected
  /// with K). Empty from the first empty one on.
  std::vector<BInterval> reachable;

  /// b_init in K_0 (within interval_tolerance). Ignores T_catch: see
  /// TimeOptimalProfile for the time constraint.
  bool feasible = false;
  /// K_0: every b_init for which the torque / velocity / acceleration
  /// constrained problem on this grid is feasible (empty: none).
  BInterval b_init_interval;

  /// Infeasible only: the interval i (0..N-2) at which no b_{i+1} can be
  /// reached from R_i (the forward pass empties), or 0 when b_init itself
  /// breaks a limit of point 0; -1 if feasible.
  int first_empty_stage = -1;
  /// The joint whose torque limit (else acceleration, else velocity limit)
  /// is among the limits that empty that stage; -1 if none (or feasible).
  int limiting_joint = -1;
  /// Every limit involved in that emptiness (the Fourier-Motzkin rows that
  /// give the crossing interval ends).
  std::vector<LimitRef> limiting_limits;
  /// One line: why feasible or not.
  std::string message;
};

/// Backward controllable and forward reachable sets of the stage
/// constraints of every kind in constraints (the objective and the total-time
/// limit are not used). data: validated sizes (m_mid, c_mid, g_mid: nq x
/// (N-1); dq_mid, ddq_mid as well if acceleration limits; dq_squared_max and
/// dq_dense if velocity limits: the speed bounds on each b_i hold on the
/// whole intervals next to it, constraint/joint_velocity.hpp). Throws InputError on malformed data or options.
ReachabilityReport analyzeReachability(const PathConstraintSet& constraints, const PathParameterData& data,
                                       const ReachabilityOptions& options = {});
/// The same with defaultPathConstraints().
ReachabilityReport analyzeReachability(const PathParameterData& data, const ReachabilityOptions& options = {});

/// The greedy forward pass on top of the sets: b_0 = b_init and
/// b_{i+1} = max (reachable-from-b_i  intersect  K_{i+1}).
struct TimeOptimalProfile {
  ReachabilityReport report;
  bool feasible = false;  ///< report.feasible and a finite T within t_catch
  Eigen::VectorXd a;      ///< dim N-1 (empty if infeasible)
  Eigen::VectorXd b;      ///< dim N (empty if infeasible)
  /// T = sum_i 2 ds / (sqrt(b_i) + sqrt(b_{i+1})) [s]; +inf if two
  /// consecutive b are 0 or if infeasible.
  double duration = std::numeric_limits<double>::infinity();
  /// The greedy profile is the greatest element of the feasible set (so it
  /// minimizes T, which decreases in every b_i): true when every half-plane
  /// whose b_i and b_{i+1} coefficients have the same sign is redundant on
  /// the box of feasible values (see docs/reachability.md for the proof).
  bool optimality_certified = false;
  /// The first interval where the certificate fails (-1 if certified).
  int uncertified_stage = -1;
  /// T exceeds the total-time limit, data.t_catch (the profile is still returned: T is the least
  /// duration this grid allows, when certified).
  bool exceeds_t_catch = false;
  /// Viscous friction (computeRelinearizedTimeOptimalProfile): the torque
  /// rows' linearizations of Fv q' sqrt(b) until the profile stopped moving
  /// (0 for Coulomb data), and whether it did.
  int viscous_linearizations = 0;
  bool viscous_converged = false;
  std::string message;  ///< one line
};

/// The time-optimal profile of the discrete problem on data's grid under
/// constraints. Throws InputError on malformed data or options.
TimeOptimalProfile computeTimeOptimalProfile(const PathConstraintSet& constraints, const PathParameterData& data,
                                             const ReachabilityOptions& options = {});
/// The same with defaultPathConstraints().
TimeOptimalProfile computeTimeOptimalProfile(const PathParameterData& data, const ReachabilityOptions& options = {});

/// The same for data with viscous friction (Friction::kCoulombViscous),
/// whose torque rows bound Fv q' sqrt(b) linearly around a reference profile
/// (problems/viscous_friction.hpp): the greedy profile without the viscous
/// term is the first reference, then the analysis is repeated at its own
/// greedy profile until b moves by at most b_tolerance max(1, max b), at most
/// max_linearizations times. Each linearization bounds the exact torque on
/// the side each limit needs, so a feasible verdict is proven for the exact
/// problem; an infeasible one, and the b_init interval's ends, are
/// conservative (the exact sets may be larger). Coulomb data: exactly
/// computeTimeOptimalProfile(data, options).
TimeOptimalProfile computeRelinearizedTimeOptimalProfile(const PathParameterData& data,
                                                         const ReachabilityOptions& options = {},
                                                         int max_linearizations = 30, double b_tolerance = 1e-9);

/// T of a profile b (dim N) on data's grid: sum_i 2 ds / (sqrt(b_i) +
/// sqrt(b_{i+1})), +inf where b_i = b_{i+1} = 0.
double profileDuration(const PathParameterData& data, const Eigen::VectorXd& b);

}  // namespace catchopt
