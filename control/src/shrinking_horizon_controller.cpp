// The shrinking-horizon controller (shrinking_horizon_controller.hpp).
#include "catchopt/control/shrinking_horizon_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <utility>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/solvers/failure_cause.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/sequential_convex.hpp"

namespace catchopt {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

const char* toString(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::kWait: return "wait";
    case ControllerMode::kTrack: return "track";
    case ControllerMode::kTerminate: return "terminate";
    case ControllerMode::kHold: return "hold";
  }
  return "?";
}

int ShrinkingHorizonController::StoredSolution::intervalAt(double s_now) const {
  const int intervals = static_cast<int>(a.size());
  for (int j = 0; j < intervals; ++j)
    if (s_now < s[j + 1]) return j;
  return intervals - 1;
}

double ShrinkingHorizonController::StoredSolution::bAt(double s_query) const {
  if (s_query <= s[0]) return b[0];
  const int j = intervalAt(s_query);
  const double w = std::clamp((s_query - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0);
  return (1.0 - w) * b[j] + w * b[j + 1];
}

void ShrinkingHorizonController::StoredSolution::mapOntoRegeneratedPath(double s_now) {
  // The report's reparameterisation onto a path regenerated at s_now.
  const double scale = 1.0 - s_now;
  s = ((s.array() - s_now) / scale).matrix();
  b /= scale * scale;
  a /= scale;
}

ShrinkingHorizonController::ShrinkingHorizonController(const Model& model, Solver& solver,
                                                       const ClosedLoopOptions& options)
    : model_(model), data_(model_), solver_(solver), options_(options), n_(model_.nq) {
  for (Eigen::VectorXd* v : {&q_path_, &dq_path_, &ddq_path_, &dq_ds_}) v->resize(n_);
}

void ShrinkingHorizonController::startPath(const CatchTarget& target, const Eigen::VectorXd& q_from,
                                           const Eigen::VectorXd& dq_start, const Eigen::VectorXd& dq_end) {
  const Eigen::VectorXd chord = target.q_catch - q_from;
  const Eigen::VectorXd dq0 = dq_start.size() ? dq_start : chord;
  const Eigen::VectorXd dq1 = dq_end.size() ? dq_end : chord;
  startPath(target, std::make_shared<CubicPath>(q_from, target.q_catch, dq0, dq1));
}

void ShrinkingHorizonController::startPath(const CatchTarget& target, std::shared_ptr<const GeometricPath> path) {
  target_ = target;
  path_ = std::move(path);
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete)
    discrete_ = samplePath(*path_, options_.estimator.discrete_samples);
  stored_.valid = false;
  s_old_ = s_true_old_ = 0.0;
  b_ref_ = 0.0;
  first_solve_ = true;
  samples_left_ = 0;
  mode_ = ControllerMode::kTrack;
}

void ShrinkingHorizonController::prepareSession(const Eigen::VectorXd& q_from) {
  // The stand-in: a short cubic with a deadline it meets, so that the
  // problem has the structure of the run's first plan (T_catch included).
  const Eigen::VectorXd q_to = q_from.array() + 0.1;
  path_ = std::make_shared<CubicPath>(q_from, q_to, q_to - q_from, q_to - q_from);
  target_ = CatchTarget{};
  target_.t_catch = 1.0;
  try {
    updateProblem(0.0, 0.0, 0.0);
    session_->clearWarmStart();
    const SolveResult& result = session_->solve();
    if (result.hasSolution() && result.x.size() == problem_->numVariables()) {
      // The verifier's storage too (the first plan verifies its optimum).
      problem_->unpack(result.x, solution_a_, solution_b_);
      verifyPathSolution(problem_->pathConstraints(), problem_->data(), problem_->objectiveSpec(), solution_a_,
                         solution_b_, VerificationTolerances{}, verification_);
    }
  } catch (const InputError&) {
    problem_.reset();  // the first plan sets up instead
    session_.reset();
  }
  path_.reset();
  target_ = CatchTarget{};
}

void ShrinkingHorizonController::regenerate(const CatchTarget& target) {
  const double s_now = std::min(s_old_, 1.0 - 1e-6);
  path_ = std::make_shared<QuarticPath>(options_.regeneration_reference == RegenerationReference::kChord
                                            ? QuarticPath::regenerateTowardsChord(*path_, s_now, target.q_catch)
                                            : QuarticPath::regenerate(*path_, s_now, target.q_catch));
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete)
    discrete_ = samplePath(*path_, options_.estimator.discrete_samples);
  if (stored_.valid) stored_.mapOntoRegeneratedPath(s_now);
  const double scale = 1.0 - s_now;
  b_ref_ /= scale * scale;
  s_true_old_ = std::max(0.0, (s_true_old_ - s_now) / scale);
  s_old_ = 0.0;
  samples_left_ = 0;
  target_ = target;
  ++regenerations_;
}

double ShrinkingHorizonController::estimate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double s_old,
                                            double b) {
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete) return estimatePathParameterDiscrete(discrete_, q).s;
  if (b > options_.interpolation.slope_floor_b) {
    dq_ds_ = qd / std::sqrt(b);
  } else {
    path_->evaluate(s_old, q_path_, dq_path_, ddq_path_);
    dq_ds_ = dq_path_;  // at rest the slope carries no information: take the path's own
  }
  return estimatePathParameter(*path_, q, dq_ds_, s_old, options_.estimator, estimator_workspace_).s;
}

const PlantCommand& ShrinkingHorizonController::hold(const Eigen::VectorXd& q_hold) {
  computeGravity(model_, data_, q_hold);
  command_.tau_ff = data_.g;
  command_.q_ref = q_hold;
  command_.qd_ref.setZero(n_);
  return command_;
}

const PlantCommand& ShrinkingHorizonController::step(double t, const Eigen::VectorXd& q_measured,
                                                      const Eigen::VectorXd& qd_measured, ClosedLoopSample& sample) {
  sample.status.clear();
  sample.mode.clear();
  sample.failure_cause.clear();
  sample.failure_b_init_excess = std::numeric_limits<double>::quiet_NaN();
  sample.s_estimated = sample.b_inter = sample.first_interval_dt = 0.0;
  sample.solve_ms = sample.solve_cpu_ms = sample.b_init = 0.0;
  sample.grid_points = sample.solver_iterations = 0;
  tau_nlp_set_ = false;
  if (mode_ == ControllerMode::kTrack) track(t, q_measured, qd_measured, sample);
  if (mode_ == ControllerMode::kTerminate) {
    const TerminationStep& next = termination_[termination_index_];
    command_.tau_ff = next.tau;
    command_.q_ref = next.q_ref;
    command_.qd_ref = next.qd_ref;
    if (sample.status.empty()) sample.status = "termination";
    if (++termination_index_ + 1 >= termination_.size()) mode_ = ControllerMode::kHold;
    sample.mode = "terminate";
  } else if (mode_ == ControllerMode::kHold) {
    if (!holding_) {
      holding_ = true;
      hold(target_.q_catch);
    }
    if (sample.status.empty()) sample.status = "hold";
  } else if (mode_ == ControllerMode::kWait) {
    sample.status = "wait";
  }
  if (sample.mode.empty()) sample.mode = toString(mode_);
  if (sample.s_estimated == 0.0 && mode_ != ControllerMode::kTrack) sample.s_estimated = s_old_;
  if (!tau_nlp_set_) sample.tau_nlp = command_.tau_ff;
  return command_;
}

void ShrinkingHorizonController::track(double t, const Eigen::VectorXd& qm, const Eigen::VectorXd& qdm,
                                       ClosedLoopSample& sample) {
  const double ts = options_.sample_time;
  const double s_est = estimate(qm, qdm, s_old_, b_ref_);
  sample.s_estimated = s_est;
  const double s_now = std::clamp(s_est, 0.0, 1.0);
  s_old_ = s_now;
  bool solved_now = false;
  if (s_now >= 1.0 - 1e-9) {
    mode_ = ControllerMode::kHold;
  } else if (options_.resolve == ResolvePolicy::kEverySample || samples_left_ <= 0 || !stored_.valid) {
    // b_init = the least-squares s' of qd = q' s', squared (closed_loop.hpp).
    path_->evaluate(s_now, q_path_, dq_path_, ddq_path_);
    const double speed = std::max(0.0, dq_path_.dot(qdm) / std::max(dq_path_.squaredNorm(), 1e-12));
    double b_init = speed * speed;
    if (first_solve_ && options_.first_b_init) b_init = *options_.first_b_init;
    first_solve_ = false;
    sample.b_init = b_init;
    solved_now = solve(s_now, b_init, t, sample);
    if (solved_now) {
      samples_left_ = std::max(1, static_cast<int>(std::floor(stored_.dt[0] / ts)));
      if (stored_.dt[0] < options_.termination_tolerance * ts) {
        termination_ = planTermination(model_, data_, stored_.tau_mid, stored_.dt, ts, qm, qdm, target_.q_catch,
                                       options_.averaging);
        termination_index_ = 0;
        mode_ = ControllerMode::kTerminate;
        terminated_ = true;
      }
    }
  }
  if (mode_ != ControllerMode::kTrack) return;
  if (stored_.valid) {
    interpolate(s_now, qm, qdm, solved_now, sample);
  } else {
    hold(qm);  // no solution yet: hold where the arm is
    if (sample.status.empty()) sample.status = "no_solution";
  }
  --samples_left_;
}

void ShrinkingHorizonController::interpolate(double s_now, const Eigen::VectorXd& qm, const Eigen::VectorXd& qdm,
                                             bool solved_now, ClosedLoopSample& sample) {
  const int j = stored_.intervalAt(s_now);
  const SolutionInterval interval{stored_.s[j], stored_.s[j + 1], stored_.a[j], stored_.b[j], stored_.b[j + 1]};
  // The feedforward in the optimizer's friction model.
  InterpolationOptions interpolation = options_.interpolation;
  interpolation.viscous_friction = options_.friction == Friction::kCoulombViscous;
  interpolateTorque(model_, data_, *path_, interval, s_now, qm, qdm, options_.sample_time, interpolated_,
                    interpolation);
  command_.tau_ff = interpolated_.tau;
  command_.q_ref = interpolated_.q_ref;
  command_.qd_ref = interpolated_.qd_ref;
  b_ref_ = std::max(0.0, stored_.bAt(interpolated_.s_ref));
  sample.b_inter = interpolated_.b_inter;
  sample.first_interval_dt = stored_.dt[j];
  sample.tau_nlp = stored_.tau_mid.col(j);
  tau_nlp_set_ = true;
  if (!solved_now && sample.status.empty()) sample.status = "interpolate";
}

void ShrinkingHorizonController::updateProblem(double s_now, double b_init, double t) {
  settings_.num_points = options_.num_points;
  settings_.s_begin = s_now;
  settings_.b_init = b_init;
  settings_.b_end = 0.0;
  settings_.objective = options_.objective;
  settings_.gamma = options_.gamma;
  settings_.discretization = options_.discretization;
  settings_.friction = options_.friction;
  // The dense samples serve the safe rows' curvature bounds and the
  // verifier's dense torque figure, which the loop does not record: in
  // midpoint mode they would only double the per-sample cost.
  settings_.dense_samples = options_.discretization == Discretization::kSafe ? PathParameterSettings{}.dense_samples : 0;
  settings_.velocity_limits = options_.velocity_limits;
  settings_.b_init_speed_slack = options_.b_init_speed_slack;
  // The deadline, arrival_margin before T_catch (capped at half the time
  // left, closed_loop.hpp).
  const double left = target_.t_catch - t;
  const double remaining = left - std::min(options_.arrival_margin, 0.5 * std::max(left, 0.0));
  settings_.t_catch.reset();
  if (options_.time_constraint && remaining > 1e-3) settings_.t_catch = remaining;
  const PathParameterData& built = builder_.build(model_, data_, *path_, settings_);
  if (built.hasViscousFriction()) linearizeViscousFriction(built);
  const PathParameterData& data = builder_.data();
  if (problem_ && problem_->update(data)) return;
  // First solve, or the structure changed (T_catch dropped): a new problem
  // and a session prepared for it.
  session_.reset();
  problem_.reset();
  problem_ = makePathParameterProblem(data, {options_.objective, options_.gamma}, options_.problem);
  session_ = solver_.prepare(*problem_);
  // The warm start's storage, sized with the problem (the first warm start
  // comes a step later).
  x0_.resize(problem_->numVariables());
  warm_a_.resize(data.num_points - 1);
  warm_b_.resize(data.num_points);
}

void ShrinkingHorizonController::linearizeViscousFriction(const PathParameterData& built) {
  const int N = built.num_points;
  viscous_reference_.resize(N);
  if (stored_.valid) {
    // One linearization per sample: around the previous solution, shifted
    // onto the new grid as the warm start is.
    for (int i = 0; i < N; ++i) viscous_reference_[i] = std::max(0.0, stored_.bAt(built.gridPoint(i)));
  } else {
    // No solution yet: the least-time profile of the Coulomb-only problem
    // (one reachability pass, O(N)) is the first reference, as the offline
    // sequential convex programme starts from the Coulomb-only optimum
    // (docs/formulation.md). One convex solve around any reference is
    // conservative, the trust region (4 b_ref) holds the optima, and the
    // later samples move the reference to the solution, one linearization
    // each. This runs inside the sample of the first plan: re-linearizing the
    // analysis to convergence took four more passes of 0.13 ms each at
    // N = 15. The full offline programme (several cold solves) is the
    // fallback where the analysis finds nothing.
    relaxed_data_ = built;
    relaxed_data_.friction = Friction::kCoulomb;
    const TimeOptimalProfile least_time = computeTimeOptimalProfile(relaxed_data_);
    if (least_time.report.feasible && least_time.b.size() == N) {
      viscous_reference_ = least_time.b;
    } else {
      const SequentialConvexResult programme =
          solveSequentialConvex(built, {options_.objective, options_.gamma}, options_.problem, solver_);
      viscous_reference_.setZero();
      if (programme.result.hasSolution()) {
        Eigen::VectorXd a;
        programme.problem->unpack(programme.result.x, a, viscous_reference_);
      }
    }
  }
  builder_.setViscousReference(viscous_reference_);
}

void ShrinkingHorizonController::prepareWarmStart() {
  use_x0_ = false;
  if (!(options_.warm_start && stored_.valid)) {
    session_->clearWarmStart();
    return;
  }
  // Shift the previous solution onto the new grid: b interpolated in s,
  // the boundary values imposed, a from b' = 2a.
  const PathParameterData& data = problem_->data();
  const int N = data.num_points;
  warm_b_.resize(N);
  warm_a_.resize(N - 1);
  for (int i = 0; i < N; ++i) warm_b_[i] = std::max(0.0, stored_.bAt(data.gridPoint(i)));
  warm_b_[0] = data.b_init;  // b_init, or the speed bound it was lowered to
  warm_b_[N - 1] = 0.0;
  for (int i = 0; i + 1 < N; ++i) warm_a_[i] = (warm_b_[i + 1] - warm_b_[i]) / (2.0 * data.ds);
  x0_.resize(problem_->numVariables());
  problem_->packInto(warm_a_, warm_b_, x0_);
  use_x0_ = true;
  // The multipliers of the previous step belong to the same grid indices on
  // a slightly shorter horizon: a good dual start for an interior-point
  // backend (the primal start is the shifted profile).
  if (stored_.point.x.size() == x0_.size()) {
    session_->setWarmStart(x0_, stored_.point);
  } else {
    session_->clearWarmStart();
  }
}

bool ShrinkingHorizonController::solve(double s_now, double b_init, double t, ClosedLoopSample& sample) {
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  sample.grid_points = options_.num_points;
  const SolveResult* result = nullptr;
  SolveStatus status = SolveStatus::kInvalidProblem;
  try {
    updateProblem(s_now, b_init, t);
    if (late_last_step_ && options_.least_time_fallback && leastTimeIfLate(s_now, t, sample)) {
      sample.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      sample.solve_cpu_ms = 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      if (sample.solve_ms > 1e3 * options_.sample_time) ++solves_over_sample_time_;
      return true;
    }
    prepareWarmStart();
    static const Eigen::VectorXd kProblemsOwnStart;
    result = &session_->solve(use_x0_ ? x0_ : kProblemsOwnStart);
    status = result->status;
    sample.solver_iterations = std::max(result->iterations, 0);
  } catch (const InputError&) {
    // A problem that cannot be built here (e.g. an unreachable remaining
    // time) is a failed solve of this step, not of the run.
    result = nullptr;
    problem_.reset();
    session_.reset();
  }
  // The independent verifier downgrades a claimed optimum that fails
  // (as verifyAndDowngrade, on the controller's own storage).
  bool verified = false;
  if (result != nullptr && result->hasSolution() && result->x.size() == problem_->numVariables()) {
    problem_->unpack(result->x, solution_a_, solution_b_);
    verifyPathSolution(problem_->pathConstraints(), problem_->data(), problem_->objectiveSpec(), solution_a_,
                       solution_b_, VerificationTolerances{}, verification_);
    verified = true;
    if (status == SolveStatus::kOptimal && !verification_.passed) status = SolveStatus::kVerificationFailed;
  }
  sample.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  sample.solve_cpu_ms = 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  ++solves_;
  if (sample.solve_ms > 1e3 * options_.sample_time) ++solves_over_sample_time_;
  late_last_step_ = false;
  if (status != SolveStatus::kOptimal || !verified) {
    ++failed_solves_;
    sample.status = "fallback:" + std::string(toString(status));
    diagnoseFailure(s_now, t, sample);
    late_last_step_ = sample.failure_cause == toString(FailureCause::kTime);
    if (options_.least_time_fallback && problem_ && problem_->data().t_catch && solveLeastTime(sample)) {
      sample.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      sample.solve_cpu_ms = 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      return true;
    }
    return false;
  }
  sample.status = "optimal";
  storeSolution();
  stored_.point.x = result->x;
  stored_.point.multipliers = result->multipliers;
  stored_.point.lower_bound_multipliers = result->lower_bound_multipliers;
  stored_.point.upper_bound_multipliers = result->upper_bound_multipliers;
  return true;
}

void ShrinkingHorizonController::diagnoseFailure(double s_now, double t, ClosedLoopSample& sample) {
  // Before the fallback: the cause is about the problem the backend failed
  // on, whatever replaces its answer. O(N J^2), on failures only.
  // The least-time profile serves both the diagnosis and the fallback.
  FailureDiagnosis diagnosis;
  least_time_a_.resize(0);
  least_time_b_.resize(0);
  if (problem_) {
    const TimeOptimalProfile least_time = computeTimeOptimalProfile(problem_->pathConstraints(), problem_->data());
    diagnosis = diagnoseFailedSolve(least_time, problem_->pathConstraints(), problem_->data(), relaxed_data_);
    if (least_time.report.feasible && std::isfinite(least_time.duration)) {
      least_time_a_ = least_time.a;
      least_time_b_ = least_time.b;
    }
  }
  countFailure(static_cast<std::size_t>(diagnosis.cause), problem_ ? std::string(toString(diagnosis.cause)) : "unposed",
               diagnosis.b_init_excess, s_now, t, sample);
}

void ShrinkingHorizonController::countFailure(std::size_t cause, const std::string& name, double b_init_excess,
                                              double s_now, double t, ClosedLoopSample& sample) {
  sample.failure_cause = name;
  sample.failure_b_init_excess = b_init_excess;
  ++failure_causes_[cause];
  if (first_failure_cause_.empty()) {
    first_failure_t_ = t;
    first_failure_s_ = s_now;
    first_failure_excess_ = b_init_excess;
    first_failure_cause_ = name;
  }
}

void ShrinkingHorizonController::storeSolution() {
  stored_.valid = true;
  stored_.a = solution_a_;
  stored_.b = solution_b_;
  const int N = problem_->data().num_points;
  stored_.s.resize(N);
  for (int i = 0; i < N; ++i) stored_.s[i] = problem_->data().gridPoint(i);
  stored_.tau_mid = verification_.tau_mid;
  stored_.dt = verification_.dt;
}

bool ShrinkingHorizonController::solveLeastTime(ClosedLoopSample& sample) {
  // The least-time profile under the very rows the failed solve had (the
  // reachability analysis is exact on them), checked by the verifier on the
  // same data without T_catch: every torque and speed limit must hold.
  // The profile diagnoseFailure computed on this very problem.
  if (least_time_b_.size() == 0) return false;
  solution_a_ = least_time_a_;
  solution_b_ = least_time_b_;
  return acceptLeastTime(sample);
}

bool ShrinkingHorizonController::leastTimeIfLate(double s_now, double t, ClosedLoopSample& sample) {
  // The reachability analysis is exact on the problem's rows: a least time
  // above T_catch proves the problem infeasible (the same verdict, and the
  // same fallback, a backend's failure would end in), at the cost of the
  // fallback alone. Followed along, the least-time motion usually stays late
  // until the catch; a plan that is on time again is solved as usual.
  const TimeOptimalProfile least_time = computeTimeOptimalProfile(problem_->pathConstraints(), problem_->data());
  if (!least_time.report.feasible || !least_time.optimality_certified || !least_time.exceeds_t_catch) return false;
  solution_a_ = least_time.a;
  solution_b_ = least_time.b;
  // Not the backend's "infeasible": the oracle's proof, without a solve.
  sample.status = "fallback:exceeds_t_catch";
  if (!acceptLeastTime(sample)) {
    sample.status.clear();
    late_last_step_ = false;  // nothing stored: this step and the next solve as usual
    return false;
  }
  ++solves_;
  ++failed_solves_;
  countFailure(static_cast<std::size_t>(FailureCause::kTime), std::string(toString(FailureCause::kTime)),
               std::numeric_limits<double>::quiet_NaN(), s_now, t, sample);
  return true;
}

bool ShrinkingHorizonController::acceptLeastTime(ClosedLoopSample& sample) {
  relaxed_data_ = problem_->data();
  relaxed_data_.t_catch.reset();
  verifyPathSolution(problem_->pathConstraints(), relaxed_data_, problem_->objectiveSpec(), solution_a_, solution_b_,
                     VerificationTolerances{}, verification_);
  if (!verification_.passed) return false;
  ++least_time_fallbacks_;
  sample.status += "+least_time";
  storeSolution();
  // No multipliers belong to this point: the next solve starts from the
  // shifted profile alone (prepareWarmStart).
  stored_.point.x.resize(0);
  return true;
}

}  // namespace catchopt
