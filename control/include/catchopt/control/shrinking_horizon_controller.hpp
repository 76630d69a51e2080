#pragma once
// ShrinkingHorizonController: the online controller of the closed loop
// (closed_loop.hpp describes the algorithm), one object per run.
//
// It owns the path, the path-parameter problem and the solver session.
// The grid size N is fixed, so the problem's structure does not change
// from one sample to the next: each sample the coefficients are computed
// into the builder's workspace, the problem's numbers are replaced in place
// (PathParameterProblem::update) and the session, prepared once, solves it
// warm-started from the previous solution shifted onto the new grid. With
// the ipm backend a tracking step allocates nothing after the first.
// Where the structure does change (T_catch dropped once it has passed, a
// different backend's session), the problem and session are made afresh.
//
// The plant, the camera and the catch check are not its business: see
// PlantLoop (closed_loop.cpp) and catch_check.hpp.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "catchopt/control/closed_loop.hpp"
#include "catchopt/control/path_estimator.hpp"
#include "catchopt/control/termination.hpp"
#include "catchopt/control/torque_interpolation.hpp"
#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/plant/plant.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/solvers/solver_session.hpp"

namespace catchopt {

enum class ControllerMode { kWait, kTrack, kTerminate, kHold };
/// "wait", "track", "terminate", "hold".
const char* toString(ControllerMode mode);

class ShrinkingHorizonController {
 public:
  /// model: the optimizer's model; solver: any backend with its options set.
  /// Both must outlive the controller. options: valid (ClosedLoopOptions::IsValid).
  ShrinkingHorizonController(const Model& model, Solver& solver, const ClosedLoopOptions& options);

  /// Tracks a new cubic path from q_from (dim nq) to target.q_catch with
  /// slopes dq_start, dq_end (empty: the chord); forgets the stored solution.
  void startPath(const CatchTarget& target, const Eigen::VectorXd& q_from, const Eigen::VectorXd& dq_start,
                 const Eigen::VectorXd& dq_end);
  /// Tracks path (dim nq, not null) towards target (target.q_catch = q(1));
  /// forgets the stored solution.
  void startPath(const CatchTarget& target, std::shared_ptr<const GeometricPath> path);
  /// Makes the problem and session of the loop's structure (N, objective,
  /// constraints, T_catch) on a stand-in path from q_from (dim nq) and
  /// solves it once, so that the first plan only refills them: the set-up
  /// (about 0.5 ms at N = 15) is done before the run, not inside the sample
  /// the first target arrives in. Nothing of it is kept but the storage.
  void prepareSession(const Eigen::VectorXd& q_from);
  /// The path regenerated from the current s towards a moved target (the
  /// report's quartic), the stored solution mapped onto it.
  void regenerate(const CatchTarget& target);

  /// The target's arrival time moved to t_catch (absolute [s]), the path
  /// and its end kept (ClosedLoopOptions::retime_target).
  void retime(double t_catch) { target_.t_catch = t_catch; }

  /// One sample at time t from the measured q, qd (dim nq): estimate s_now,
  /// re-solve when due, and the command to send. Fills the controller's
  /// fields of sample (s_estimated, b_inter, first_interval_dt, solve_ms,
  /// solve_cpu_ms, grid_points, status, mode, tau_nlp); a sample reused from
  /// the previous step keeps its storage.
  const PlantCommand& step(double t, const Eigen::VectorXd& q_measured, const Eigen::VectorXd& qd_measured,
                           ClosedLoopSample& sample);
  /// Gravity compensation at q_hold (dim nq), as the command.
  const PlantCommand& hold(const Eigen::VectorXd& q_hold);

  /// s of state (q, qd) on the path near s_old, with the slope from b
  /// (the estimator of options.estimator).
  double estimate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double s_old, double b);

  ControllerMode mode() const { return mode_; }
  const CatchTarget& target() const { return target_; }
  bool hasPath() const { return path_ != nullptr; }
  const PlantCommand& command() const { return command_; }
  double sEstimated() const { return s_old_; }
  /// b at the reference point of the last command (the slope of estimate()).
  double bReference() const { return b_ref_; }
  /// True state's path parameter, tracked by the loop for its records.
  double& sTrue() { return s_true_old_; }
  bool terminated() const { return terminated_; }
  /// The arm is held at q_catch (from the first hold sample on).
  bool holding() const { return holding_; }
  int regenerations() const { return regenerations_; }
  /// Solves so far, those that failed (kept the last good solution), and
  /// those whose wall time exceeded the sample time.
  int solves() const { return solves_; }
  /// Failed solves replaced by the least-time motion (ClosedLoopOptions::least_time_fallback).
  int leastTimeFallbacks() const { return least_time_fallbacks_; }
  int failedSolves() const { return failed_solves_; }
  /// Failed solves of each cause (index: FailureCause; "unposed" ones under kNone).
  const std::array<int, 5>& failureCauses() const { return failure_causes_; }
  /// Time, s and cause of the first failed solve (NaN, NaN, "" before one).
  double firstFailureTime() const { return first_failure_t_; }
  double firstFailureS() const { return first_failure_s_; }
  const std::string& firstFailureCause() const { return first_failure_cause_; }
  double firstFailureBInitExcess() const { return first_failure_excess_; }
  int solvesOverSampleTime() const { return solves_over_sample_time_; }

 private:
  /// The last good solution, in the current path's s.
  struct StoredSolution {
    bool valid = false;
    Eigen::VectorXd s, a, b, dt;
    Eigen::MatrixXd tau_mid;  ///< nq x (N - 1)
    SolveResult point;        ///< its primal-dual point (x and multipliers only), for the warm start

    int intervalAt(double s_now) const;
    double bAt(double s_query) const;  ///< b linearly interpolated in s (clamped to the grid)
    void mapOntoRegeneratedPath(double s_now);
  };

  void track(double t, const Eigen::VectorXd& qm, const Eigen::VectorXd& qdm, ClosedLoopSample& sample);
  bool solve(double s_now, double b_init, double t, ClosedLoopSample& sample);
  void updateProblem(double s_now, double b_init, double t);
  void prepareWarmStart();
  /// With viscous friction: the bound's reference into the builder's data
  /// (the previous solution shifted; the first time, the offline programme's).
  void linearizeViscousFriction(const PathParameterData& built);
  /// The failed solve's cause into sample.failure_cause and the counts.
  void diagnoseFailure(double s_now, double t, ClosedLoopSample& sample);
  /// A failed solve counted under cause (index: FailureCause; named name).
  void countFailure(std::size_t cause, const std::string& name, double b_init_excess, double s_now, double t,
                    ClosedLoopSample& sample);
  bool acceptSolution(const SolveResult& result, ClosedLoopSample& sample);
  /// The least-time fallback of a solve that cannot meet T_catch.
  bool solveLeastTime(ClosedLoopSample& sample);
  /// After a step whose failure was T_catch: the exact oracle first. If the
  /// least time of the problem exceeds T_catch (then no backend can meet it)
  /// its profile is the step's, without a solve; false: solve as usual.
  bool leastTimeIfLate(double s_now, double t, ClosedLoopSample& sample);
  /// The verified least-time profile (solution_a_, solution_b_ set) stored.
  bool acceptLeastTime(ClosedLoopSample& sample);
  /// Stores (solution_a_, solution_b_) with verification_'s figures.
  void storeSolution();
  void interpolate(double s_now, const Eigen::VectorXd& qm, const Eigen::VectorXd& qdm, bool solved_now,
                   ClosedLoopSample& sample);

  const Model& model_;
  Data data_;
  Solver& solver_;
  const ClosedLoopOptions& options_;
  const int n_;

  std::shared_ptr<const GeometricPath> path_;
  DiscretePath discrete_;
  CatchTarget target_;
  StoredSolution stored_;
  Eigen::VectorXd viscous_reference_;
  ControllerMode mode_ = ControllerMode::kWait;
  PlantCommand command_;
  std::vector<TerminationStep> termination_;
  std::size_t termination_index_ = 0;
  double s_old_ = 0.0, s_true_old_ = 0.0, b_ref_ = 0.0;
  bool first_solve_ = true, terminated_ = false, holding_ = false, tau_nlp_set_ = false, use_x0_ = false;
  bool late_last_step_ = false;  ///< the last solve failed by T_catch (FailureCause::kTime)
  int samples_left_ = 0, regenerations_ = 0;
  int solves_ = 0, failed_solves_ = 0, solves_over_sample_time_ = 0, least_time_fallbacks_ = 0;
  std::array<int, 5> failure_causes_{};
  double first_failure_t_ = std::numeric_limits<double>::quiet_NaN();
  double first_failure_s_ = std::numeric_limits<double>::quiet_NaN();
  double first_failure_excess_ = std::numeric_limits<double>::quiet_NaN();
  std::string first_failure_cause_;
  /// Scratch data: the problem's without T_catch for the fallback's check,
  /// Coulomb-only for the first viscous reference (storage reused).
  PathParameterData relaxed_data_;
  /// The least-time profile of the last failed (or late) problem, which its
  /// diagnosis found and its fallback uses (empty: none).
  Eigen::VectorXd least_time_a_, least_time_b_;

  // The problem and its session, kept from sample to sample.
  PathParameterSettings settings_;
  PathParameterBuilder builder_;
  std::unique_ptr<PathParameterProblem> problem_;
  std::unique_ptr<SolverSession> session_;
  // Workspace of a step, sized by the first.
  Eigen::VectorXd q_path_, dq_path_, ddq_path_, dq_ds_, x0_, warm_a_, warm_b_, solution_a_, solution_b_;
  PathEstimatorWorkspace estimator_workspace_;
  PathVerification verification_;
  InterpolatedCommand interpolated_;
};

}  // namespace catchopt
