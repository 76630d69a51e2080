#pragma once
// The online shrinking-horizon closed loop (the report's "Online Feedback",
// "Shrinking Horizon" and "Termination Operation"), against a simulated
// plant (core/plant/plant.hpp).
//
// Every sample period Ts the controller
//  1. reads the (noisy) measured q, qd;
//  2. estimates s_now on the path (path_estimator.hpp);
//  3. re-solves the path-parameter problem on [s_now, 1] with N points (the
//     shrinking grid ds = (1 - s_now) / (N - 1)), with
//       b_init = max(0, q'(s_now) . qd / |q'(s_now)|^2)^2,
//     the least-squares s' of qd = q' s' (min_{s'} |q' s' - qd|^2), squared
//     because b = s'^2 (never s'); a negative s' (moving backwards) is 0;
//     and T <= T_catch - t; warm-started from the previous solution shifted
//     onto the new grid (b interpolated linearly in s);
//  4. recovers the torque by the report's linear interpolation on the
//     solution's interval containing s_now (torque_interpolation.hpp);
//  5. sends tau, q_ref, qd_ref to the drives.
// A failed solve (any status but optimal after the path verifier) keeps the
// last good solution, whose interval containing s_now is then used: the
// loop never aborts. When the new solution's first interval lasts less than
// termination_tolerance * Ts, the termination operation (termination.hpp)
// takes over and the arm is then held at q_end.
//
// A moving catch point: a target provider is asked at every camera frame;
// when it returns a catch point that moved by more than
// regeneration_tolerance, the path is regenerated as the report's quartic
// from the current s_now (QuarticPath::regenerate), the stored solution is
// mapped onto the new path's s (s_new = (s - s_now) / (1 - s_now),
// b_new = b / (1 - s_now)^2, a_new = a / (1 - s_now)), and the loop goes on
// towards the new q_end and T_catch.
//
// The first path: the report's cubic from q_init to the target's q_catch
// (ClosedLoopSetup::first_path empty), or any GeometricPath the caller made
// (a quartic, a smoothed path, a spline through waypoints, a sampled table)
// from q_init to the target's q_catch. The plant starts at rest at q_init =
// q(0), so the first solve's b_init is 0 unless first_b_init is given. With
// a target provider the arm waits at q(0) for the first estimate and then
// sets off along the first path towards its own end q(1) (the target's tool
// point is the tool at q(1)); that first estimate, like every later one,
// regenerates the report's quartic from the current point of whatever path
// is followed (QuarticPath::regenerate works on any GeometricPath) when its
// catch point lies farther than regeneration_tolerance from the target's.
//
// The pieces: ShrinkingHorizonController (shrinking_horizon_controller.hpp)
// owns the path, the problem and the solver session and turns a measurement
// into a command; CatchCheck (catch_check.hpp) advances the plant and judges
// the catch; runClosedLoop() is the plant loop around them.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "catchopt/control/path_estimator.hpp"
#include "catchopt/control/state_predictor.hpp"
#include "catchopt/control/termination.hpp"
#include "catchopt/control/torque_interpolation.hpp"
#include "catchopt/core/ball/ball_flight.hpp"
#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/plant/plant.hpp"
#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {

enum class ResolvePolicy {
  kEverySample,  ///< re-solve at every sample (the default)
  kPerInterval,  ///< the report's loop: re-solve after floor(dt_0 / Ts) samples of one solution
};
/// Names for toString / parseEnum (core/enum_text.hpp).
constexpr std::array<EnumName<ResolvePolicy>, 2> enumNames(ResolvePolicy) {
  return {{{ResolvePolicy::kEverySample, "every_sample"}, {ResolvePolicy::kPerInterval, "per_interval"}}};
}

/// What a regenerated quartic's free coefficient is fitted to (QuarticPath).
enum class RegenerationReference {
  kOldPath,  ///< the old path's remainder (the report's)
  kChord,    ///< the straight joint-space line to the new catch configuration
};
constexpr std::array<EnumName<RegenerationReference>, 2> enumNames(RegenerationReference) {
  return {{{RegenerationReference::kOldPath, "old_path"}, {RegenerationReference::kChord, "chord"}}};
}

struct ClosedLoopOptions {
  /// Controller sample time Ts [s], > 0 (250 Hz).
  double sample_time = 4e-3;
  /// N, points of the shrinking grid, >= 3.
  int num_points = 15;
  PathObjective objective = PathObjective::kEnergy;
  /// Weight of E in PathObjective::kTimeEnergy, >= 0.
  double gamma = 1.0;
  /// Impose T <= T_catch - t in every solve (dropped once T_catch has passed).
  bool time_constraint = true;
  /// Plan to reach the catch configuration this long before T_catch [s],
  /// >= 0: every solve imposes T <= T_catch - t - min(arrival_margin,
  /// (T_catch - t) / 2) (the cap keeps a positive deadline up to T_catch).
  /// The energy optimum uses all the time it is given, so with 0 it has no
  /// reserve when the next estimate moves the catch point; with a margin the
  /// regenerated path can still be met, and the arm arrives and settles at
  /// rest before the ball. 0: the report's T <= T_catch - t.
  double arrival_margin = 0.0;
  /// Impose the joint speed limits of the model on the whole motion in every
  /// solve (PathParameterSettings::velocity_limits); false: the report's
  /// torque-only problem.
  bool velocity_limits = true;
  /// A measured b_init above the speed bound of the first interval by at most
  /// this fraction (>= 0) is planned from the bound
  /// (PathParameterSettings::b_init_speed_slack): the arm riding its limit
  /// measures a speed just above the bound, which covers the whole interval.
  double b_init_speed_slack = 0.15;
  /// b_init of the very first solve [1/s^2], >= 0; nullopt: from the state
  /// (0 for an arm at rest). The report starts with 2.5 or 3.
  std::optional<double> first_b_init;
  /// Switch to the termination operation when the first interval of a new
  /// solution lasts less than this times Ts (> 0).
  double termination_tolerance = 1.0;
  TerminationAveraging averaging = TerminationAveraging::kCount;
  ResolvePolicy resolve = ResolvePolicy::kEverySample;
  /// A solve that fails while T <= T_catch - t is imposed is replaced by the
  /// least-time motion on the same grid (the reachability analysis, O(N)),
  /// verified against every limit but T_catch: when the remaining time is
  /// too short (a regenerated path, a late estimate) the arm goes as fast as
  /// its limits allow instead of following a stale plan. false: the last
  /// good solution is kept (the report's loop).
  bool least_time_fallback = true;
  /// Warm-start each solve from the previous solution shifted onto the new
  /// grid, with its multipliers where the backend takes a dual warm start
  /// (Solver::setWarmStart: ipopt, ipm).
  bool warm_start = true;
  PathEstimatorOptions estimator;
  InterpolationOptions interpolation;
  PathProblemOptions problem;
  /// Where the torque limits of every solve hold (path_parameter_data.hpp):
  /// kSafe (default) on the whole interval, kMidpoint at the midpoints only
  /// (the report's collocation).
  Discretization discretization = Discretization::kSafe;
  /// The optimizer's friction (PathParameterSettings::friction). With
  /// kCoulombViscous the first solve runs the sequential convex programme
  /// (solvers/sequential_convex.hpp) for its reference, and every later
  /// sample linearizes the viscous term once, around the previous solution
  /// shifted onto the new grid: one solve per sample.
  Friction friction = Friction::kCoulombViscous;
  /// Samples from the measurement a command is computed from to the moment
  /// the drives apply it (state_predictor.hpp), >= 0: on a real robot at
  /// least one (the computation, then the bus). 0: the command acts at the
  /// instant of its measurement.
  int actuation_delay_samples = 1;
  /// How the controller compensates the delay (state_predictor.hpp): kModel
  /// (default) plans from the controller's model integrated over the delay
  /// under the commands already sent; kLinear extrapolates at constant
  /// velocity; kNone plans from the measurement as if it were current.
  StatePredictorKind predictor = StatePredictorKind::kModel;
  /// Simulated time after the (last) T_catch [s], >= 0.
  double time_after_catch = 0.2;
  /// A catch: the tool within catch_radius [m] of the ball at its arrival
  /// time, moving slower than rest_speed [m/s].
  double catch_radius = 0.02;
  double rest_speed = 0.1;
  /// Distance of the tool tip from the flange along tool0's z [m], >= 0.
  double tool_offset = 0.0;
  /// Regenerate the path when the catch point moves by more than this [m], > 0.
  double regeneration_tolerance = 0.01;
  /// No regeneration with less than this time left before T_catch [s], >= 0.
  /// 0.1 s: a path changed later leaves the arm too little time to brake
  /// onto the new catch point (docs/closed_loop.md, "Raising the catch rate";
  /// the report's loop regenerated until 0.05 s before T_catch).
  double regeneration_min_time = 0.1;
  /// The regenerated quartic's fifth coefficient: kOldPath (the report's)
  /// keeps the new path near the old one's remainder, which after an early
  /// estimate far off runs towards a configuration no longer wanted; kChord
  /// keeps it near the straight line to the new q_catch
  /// (QuarticPath::regenerateTowardsChord). Both keep q and the joint
  /// velocity where the arm is. kChord by default: with the first plan made
  /// after three camera frames, the first estimate is centimetres off, and
  /// kOldPath then loses the throws that kChord catches (docs/closed_loop.md).
  RegenerationReference regeneration_reference = RegenerationReference::kChord;
  /// Between regenerations, keep T_catch on the newest estimate: at every
  /// camera frame whose target stays within regeneration_tolerance (or comes
  /// after regeneration_min_time), T_catch becomes the time the new estimated
  /// flight (CatchTarget::flight) passes nearest the catch point the path
  /// already ends at, searched within retime_window of the old T_catch.
  /// Without it T_catch keeps the estimate of the last regeneration, whose
  /// timing error (a few ms at 4 m/s: centimetres along the flight) the
  /// path never learns of. false: the report's loop.
  bool retime_target = true;
  /// Half-width of that search about the old T_catch [s], > 0.
  double retime_window = 0.05;
  /// Camera frame period for the target provider [s], > 0 (100 Hz).
  double camera_period = 0.01;

  bool IsValid(std::string* error) const;
};

/// A catch target: joint configuration, absolute time and ball position.
struct CatchTarget {
  Eigen::VectorXd q_catch;  ///< dim nq
  double t_catch = 0.0;     ///< absolute [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< catch point [m]
  /// The estimated flight the target was planned on, if the provider gives
  /// it: ClosedLoopOptions::retime_target times the committed catch point by it.
  std::optional<BallTrajectory> flight;
};

/// Asked at every camera frame with the time and the measured q: a new
/// estimate of the target, or nullopt (no estimate yet / unchanged).
using TargetProvider = std::function<std::optional<CatchTarget>(double t, const Eigen::VectorXd& q_measured)>;

struct ClosedLoopSetup {
  const Model* controller_model = nullptr;  ///< the optimizer's model
  PlantSimulator* plant = nullptr;          ///< reset to (q_init, 0) at t = 0
  Eigen::VectorXd q_init;                   ///< dim nq
  /// The initial target; nullopt: wait (holding q_init) for the provider's first.
  std::optional<CatchTarget> target;
  /// Path slopes q'(0), q'(1) of the initial cubic; empty: q_catch - q_init
  /// (the straight joint-space line). Not used with a first_path.
  Eigen::VectorXd dq_start, dq_end;
  /// The first path, dim nq, from q(0) = q_init (to 1e-6 rad) to q(1) =
  /// target->q_catch when a target is given; empty: the cubic above.
  std::shared_ptr<const GeometricPath> first_path;
  /// Why the run cannot catch (e.g. the ball never passes the path's end),
  /// copied to the summary's message; the run happens all the same.
  std::string message;
  TargetProvider provider;               ///< may be empty (fixed target)
  std::optional<BallTrajectory> ball;    ///< true flight, for the catch check
};

/// One sample of the loop.
struct ClosedLoopSample {
  double t = 0.0;
  double s_true = 0.0;       ///< projection of the true state on the path
  double s_estimated = 0.0;  ///< the estimator's s_now from the measurement
  Eigen::VectorXd q, qd;     ///< true state at t
  Eigen::VectorXd q_ref, qd_ref, tau_ff, tau_applied;
  Eigen::VectorXd qd_error;  ///< qd(t + Ts) - qd_ref: the velocity tracking error
  double b_inter = 0.0;
  /// The plant's normalized thermal energy from t = 0 to t [s] (the integral
  /// of PlantSimulator::normalizedEnergy), e.g. to compare runs over one window.
  double energy = 0.0;
  double first_interval_dt = 0.0;  ///< dt_0 of the solution in use [s]
  double solve_ms = 0.0;     ///< build + solve of the path-parameter problem, wall time (0: none)
  /// The same in CPU time of the process: on a shared machine the wall time
  /// also counts the time other programs held the core.
  double solve_cpu_ms = 0.0;
  double step_ms = 0.0;      ///< the whole controller step (predict, estimate, update, solve, interpolate), wall time
  double step_cpu_ms = 0.0;  ///< the same in CPU time of the calling thread
  double b_init = 0.0;       ///< b_init this step's solve was posed with (0: no solve) [1/s^2]
  int grid_points = 0;       ///< N of this step's solve (0: none)
  /// The backend's iterations in this step's solve (SolveResult::iterations;
  /// 0: no solve, or a backend that counts none).
  int solver_iterations = 0;
  std::string status;        ///< solve status, or "termination" / "hold" / "wait" / "fallback:<status>"
  std::string mode;          ///< "track", "terminate", "hold", "wait"
  /// A failed solve only ("" otherwise): why its problem had no solution, by
  /// the exact oracle on the problem as posed (solvers/failure_cause.hpp):
  /// "time", "speed", "torque", or "solver" (feasible, the backend failed);
  /// "unposed" when the problem could not be built.
  std::string failure_cause;
  /// With "speed" / "torque": b_init / max K_0 - 1, how far b_init lay above
  /// the feasible set's largest start (FailureDiagnosis::b_init_excess); NaN otherwise.
  double failure_b_init_excess = std::numeric_limits<double>::quiet_NaN();
  /// The NLP's own torque at s_now (tau_mid of the interval in use) for the comparison plot.
  Eigen::VectorXd tau_nlp;
};

struct ClosedLoopSummary {
  bool caught = false;
  /// Whether the throw can be caught at all (control/catchability.hpp),
  /// filled by simulateCatch; nullopt for a loop run without a ball check.
  std::optional<bool> catchable;
  std::string catchability;  ///< its stage ("catchable", "infeasible", ...), with catchable
  double catch_position_error_m = 0.0;
  double catch_velocity_error = 0.0;  ///< tool speed at the ball's arrival [m/s]
  double duration_s = 0.0;            ///< start of motion to the hold at q_end
  double energy = 0.0;                ///< integral of sum (tau_applied / tau_max)^2 over the motion [s]
  double max_solve_ms = 0.0, p99_solve_ms = 0.0, median_solve_ms = 0.0;  ///< wall time per solve
  double max_solve_cpu_ms = 0.0, p99_solve_cpu_ms = 0.0, median_solve_cpu_ms = 0.0;  ///< CPU time per solve
  /// The backend's iterations per solve (ClosedLoopSample::solver_iterations):
  /// median, 99th percentile, maximum.
  double median_solver_iterations = 0.0, p99_solver_iterations = 0.0, max_solver_iterations = 0.0;
  /// Solves whose wall time exceeded the sample time Ts (missed deadlines).
  int solves_over_sample_time = 0;
  /// CPU time per controller step [ms] (every sample of the run, solve or
  /// not): median, 99.9th percentile (nearest rank), maximum; and the steps
  /// whose CPU time exceeded Ts: the real-time figure of a step, which a
  /// shared machine's wall time would blur.
  double median_step_cpu_ms = 0.0, p999_step_cpu_ms = 0.0, max_step_cpu_ms = 0.0;
  int steps_over_sample_time = 0;
  int solves = 0;
  int failed_solves = 0;
  /// Camera estimates (moving catch point) whose catch point had no inverse
  /// kinematics solution: each left the target as it was (filled by
  /// simulateCatch; in the JSON summary only when non-zero).
  int estimates_without_ik = 0;
  /// Failed solves replaced by the least-time motion (least_time_fallback).
  int least_time_fallbacks = 0;
  /// Failed solves by cause (ClosedLoopSample::failure_cause), zero counts left out.
  std::map<std::string, int> failure_causes;
  /// The first failed solve: the time it was posed for [s] (the instant its
  /// command acts: the sample's time plus the actuation delay when the
  /// predictor compensates it), the estimated s it was posed from (on the
  /// path then followed) and its cause; NaN and "" without one.
  double first_failure_t = std::numeric_limits<double>::quiet_NaN();
  double first_failure_s = std::numeric_limits<double>::quiet_NaN();
  std::string first_failure_cause;
  double first_failure_b_init_excess = std::numeric_limits<double>::quiet_NaN();  ///< its b_init excess
  int regenerations = 0;
  double t_catch = 0.0;               ///< the final target's arrival time [s]
  double final_joint_error = 0.0;     ///< |q(t_catch) - q_catch| [rad]
  bool terminated = false;            ///< the termination operation ran
  std::string message;                ///< why the run could not catch ("" : nothing to say)
};

struct ClosedLoopResult {
  std::vector<ClosedLoopSample> samples;
  ClosedLoopSummary summary;
  CatchTarget final_target;
};

/// Runs the loop until the last T_catch + time_after_catch. solver: any
/// backend (its options as set by the caller). Throws InputError for invalid
/// options or setup (missing model/plant, wrong sizes); solver failures are
/// counted, never thrown.
ClosedLoopResult runClosedLoop(const ClosedLoopSetup& setup, Solver& solver, const ClosedLoopOptions& options);

/// Tool tip position [m] and linear velocity [m/s] for (q, qd).
void toolState(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
               double tool_offset, Eigen::Vector3d& position, Eigen::Vector3d& velocity);

}  // namespace catchopt
