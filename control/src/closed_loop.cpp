// The online shrinking-horizon closed loop (closed_loop.hpp): the plant loop
// around the controller (shrinking_horizon_controller.hpp) and the catch
// check (catch_check.hpp).
#include "catchopt/control/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>

#include "catchopt/control/catch_check.hpp"
#include "catchopt/control/shrinking_horizon_controller.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/solvers/failure_cause.hpp"

namespace catchopt {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the calling thread [ms]: what a step costs, whatever else the
// machine runs.
double threadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

// The value of nearest rank q (in (0, 1]) of sorted values (not empty).
double nearestRank(const std::vector<double>& sorted, double q) {
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, std::max<std::size_t>(rank, 1) - 1)];
}

// Median, 99th percentile (nearest rank) and maximum of values (not empty).
void percentiles(std::vector<double> values, double& median, double& p99, double& max) {
  std::sort(values.begin(), values.end());
  max = values.back();
  median = values[values.size() / 2];
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(values.size())));
  p99 = values[std::min(values.size() - 1, rank - 1)];
}

// q(s) of path.
Eigen::VectorXd pathPoint(const GeometricPath& path, double s) {
  Eigen::VectorXd q(path.dof()), dq(path.dof()), ddq(path.dof());
  path.evaluate(s, q, dq, ddq);
  return q;
}

// The time in [lo, hi] at which flight passes nearest point, by golden-section
// search (the distance is unimodal over the short window about a catch).
double nearestPassage(const BallTrajectory& flight, const Eigen::Vector3d& point, double lo, double hi) {
  constexpr double kInvPhi = 0.6180339887498949;
  const auto distance = [&](double t) { return (flight.position(t) - point).squaredNorm(); };
  double a = hi - kInvPhi * (hi - lo), b = lo + kInvPhi * (hi - lo);
  double fa = distance(a), fb = distance(b);
  while (hi - lo > 1e-7) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - kInvPhi * (hi - lo);
      fa = distance(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + kInvPhi * (hi - lo);
      fb = distance(b);
    }
  }
  return 0.5 * (lo + hi);
}

// The plant loop: time, camera frames, the controller's command applied to
// the plant, the records of every sample, and the run's summary.
class PlantLoop {
 public:
  PlantLoop(const ClosedLoopSetup& setup, Solver& solver, const ClosedLoopOptions& options)
      : setup_(setup),
        plant_(*setup.plant),
        options_(options),
        n_(setup.controller_model->nq),
        controller_(*setup.controller_model, solver, options),
        catch_check_(options, setup.ball),
        predictor_(*setup.controller_model, options.predictor, plant_.kp(), plant_.kd(), plant_.options().saturate,
                   options.sample_time) {}

  ClosedLoopResult run();

 private:
  void onCameraFrame(double t, const Eigen::VectorXd& qm);
  void retime(double t, const CatchTarget& estimate);
  CatchTarget pathEndTarget(double t_catch) const;
  void record(ClosedLoopSample& sample, const PlantCommand& command);
  void summarize();

  const ClosedLoopSetup& setup_;
  PlantSimulator& plant_;
  const ClosedLoopOptions& options_;
  const int n_;
  ShrinkingHorizonController controller_;
  CatchCheck catch_check_;
  StatePredictor predictor_;
  PendingCommands pending_;
  Eigen::VectorXd q_plan_, qd_plan_;  ///< the state the controller plans from
  double next_camera_ = 0.0, t_end_ = 5.0;
  double t_motion_start_ = -1.0, t_hold_ = -1.0, energy_at_hold_ = 0.0;
  ClosedLoopResult result_;
  std::vector<double> solve_times_, solve_cpu_times_, step_cpu_times_;
  std::vector<double> solver_iterations_;  ///< per solve, as the times
};

// A new target estimate: the first starts the motion, a moved one
// regenerates the path (closed_loop.hpp).
void PlantLoop::onCameraFrame(double t, const Eigen::VectorXd& qm) {
  next_camera_ += options_.camera_period;
  const std::optional<CatchTarget> target = setup_.provider(t, qm);
  if (!target) return;
  const ControllerMode mode = controller_.mode();
  const auto moved = [&] {
    return (target->position - controller_.target().position).norm() > options_.regeneration_tolerance &&
           target->t_catch - t > options_.regeneration_min_time;
  };
  if (mode == ControllerMode::kWait && !setup_.first_path) {
    controller_.startPath(*target, qm, setup_.dq_start, setup_.dq_end);
    t_motion_start_ = t;
  } else if (mode == ControllerMode::kWait) {
    // The given path towards its own end, timed by the estimate; an estimate
    // elsewhere regenerates at once (closed_loop.hpp).
    controller_.startPath(pathEndTarget(target->t_catch), setup_.first_path);
    t_motion_start_ = t;
    if (moved()) controller_.regenerate(*target);
  } else if (mode == ControllerMode::kTrack && moved()) {
    controller_.regenerate(*target);
  } else if (options_.retime_target) {
    retime(t, *target);
  }
  t_end_ = controller_.target().t_catch + options_.time_after_catch;
}

// T_catch on the newest estimate (ClosedLoopOptions::retime_target): when
// its flight passes nearest the catch point the path ends at. Not within a
// sample of the catch, which the catch check may be judging.
void PlantLoop::retime(double t, const CatchTarget& estimate) {
  const double ts = options_.sample_time;
  const double t_catch = controller_.target().t_catch;
  if (!estimate.flight || t_catch <= t + 2.0 * ts) return;
  const double lo = std::max(t + 2.0 * ts, t_catch - options_.retime_window);
  const double hi = t_catch + options_.retime_window;
  controller_.retime(nearestPassage(*estimate.flight, controller_.target().position, lo, hi));
}

// The first path's end as a target: q(1), the tool there, at t_catch.
CatchTarget PlantLoop::pathEndTarget(double t_catch) const {
  CatchTarget target;
  target.q_catch = pathPoint(*setup_.first_path, 1.0);
  target.t_catch = t_catch;
  Data data(*setup_.controller_model);
  Eigen::Vector3d velocity;
  toolState(*setup_.controller_model, data, target.q_catch, Eigen::VectorXd::Zero(n_), options_.tool_offset,
            target.position, velocity);
  return target;
}

// The command as sent, the drives' torque, and the true state's path
// parameter (not used by the controller).
void PlantLoop::record(ClosedLoopSample& sample, const PlantCommand& command) {
  sample.q_ref = command.q_ref;
  sample.qd_ref = command.qd_ref;
  sample.tau_ff = command.tau_ff;
  sample.tau_applied.resize(n_);
  drivesTorque(plant_.torqueLimit(), plant_.kp(), plant_.kd(), plant_.options().saturate, command, plant_.q(), plant_.qd(),
               sample.tau_applied);
  if (controller_.mode() != ControllerMode::kWait && controller_.hasPath()) {
    double& s_true = controller_.sTrue();
    s_true = controller_.estimate(plant_.q(), plant_.qd(), s_true, controller_.bReference());
    sample.s_true = s_true;
  }
}

ClosedLoopResult PlantLoop::run() {
  const double ts = options_.sample_time;
  plant_.reset(setup_.q_init, Eigen::VectorXd::Zero(n_), 0.0);
  controller_.hold(setup_.q_init);
  controller_.prepareSession(setup_.q_init);  // set-up before the run, not in a sample
  if (setup_.target) {
    if (setup_.first_path) {
      controller_.startPath(*setup_.target, setup_.first_path);
    } else {
      controller_.startPath(*setup_.target, setup_.q_init, setup_.dq_start, setup_.dq_end);
    }
    t_motion_start_ = 0.0;
    t_end_ = setup_.target->t_catch + options_.time_after_catch;
  }
  // Before the first computed command arrives the drives hold q_init.
  pending_.reset(options_.actuation_delay_samples, controller_.command());
  const bool compensate = options_.predictor != StatePredictorKind::kNone;
  const double delay = options_.actuation_delay_samples * ts;
  Eigen::VectorXd qm(n_), qdm(n_);
  for (long k = 0;; ++k) {
    const double t = k * ts;
    if (t > t_end_ + 1e-12) break;
    ClosedLoopSample sample;
    sample.t = t;
    sample.q = plant_.q();
    sample.qd = plant_.qd();
    sample.energy = plant_.normalizedEnergy();
    plant_.measure(qm, qdm);
    const auto step_start = Clock::now();
    const double step_cpu_start = threadCpuMs();
    if (setup_.provider && t + 1e-12 >= next_camera_) onCameraFrame(t, qm);
    // With a delay the command acts from t + delay: planned from the state
    // predicted there (state_predictor.hpp), or, uncompensated, from the
    // measurement as if it were current.
    predictor_.predict(qm, qdm, pending_, q_plan_, qd_plan_);
    const PlantCommand& computed = controller_.step(compensate ? t + delay : t, q_plan_, qd_plan_, sample);
    const PlantCommand& command = pending_.exchange(computed);
    if (controller_.holding() && t_hold_ < 0.0) {
      t_hold_ = t;
      energy_at_hold_ = plant_.normalizedEnergy();
    }
    sample.step_ms = msSince(step_start);
    sample.step_cpu_ms = threadCpuMs() - step_cpu_start;
    step_cpu_times_.push_back(sample.step_cpu_ms);
    if (sample.grid_points > 0) {
      solve_times_.push_back(sample.solve_ms);
      solve_cpu_times_.push_back(sample.solve_cpu_ms);
      solver_iterations_.push_back(sample.solver_iterations);
    }
    record(sample, command);
    catch_check_.advance(plant_, command, t, controller_.mode() != ControllerMode::kWait, controller_.target());
    sample.qd_error = plant_.qd() - command.qd_ref;
    result_.samples.push_back(std::move(sample));
  }
  summarize();
  return std::move(result_);
}

void PlantLoop::summarize() {
  const double ts = options_.sample_time;
  auto& summary = result_.summary;
  catch_check_.report(summary);
  const double t_last = result_.samples.empty() ? 0.0 : result_.samples.back().t + ts;
  summary.duration_s = (t_hold_ >= 0.0 ? t_hold_ : t_last) - std::max(0.0, t_motion_start_);
  summary.energy = t_hold_ >= 0.0 ? energy_at_hold_ : plant_.normalizedEnergy();
  summary.t_catch = controller_.target().t_catch;
  summary.solves = controller_.solves();
  summary.failed_solves = controller_.failedSolves();
  summary.least_time_fallbacks = controller_.leastTimeFallbacks();
  for (std::size_t c = 0; c < controller_.failureCauses().size(); ++c) {
    const int count = controller_.failureCauses()[c];
    // Index kNone holds the problems that could not be built.
    const auto cause = static_cast<FailureCause>(c);
    const std::string name = cause == FailureCause::kNone ? "unposed" : std::string(toString(cause));
    if (count > 0) summary.failure_causes[name] = count;
  }
  summary.first_failure_t = controller_.firstFailureTime();
  summary.first_failure_s = controller_.firstFailureS();
  summary.first_failure_cause = controller_.firstFailureCause();
  summary.first_failure_b_init_excess = controller_.firstFailureBInitExcess();
  summary.solves_over_sample_time = controller_.solvesOverSampleTime();
  summary.regenerations = controller_.regenerations();
  summary.terminated = controller_.terminated();
  if (!solve_times_.empty()) {
    percentiles(solve_times_, summary.median_solve_ms, summary.p99_solve_ms, summary.max_solve_ms);
    percentiles(solve_cpu_times_, summary.median_solve_cpu_ms, summary.p99_solve_cpu_ms, summary.max_solve_cpu_ms);
    percentiles(solver_iterations_, summary.median_solver_iterations, summary.p99_solver_iterations,
                summary.max_solver_iterations);
  }
  if (!step_cpu_times_.empty()) {
    std::vector<double> sorted = step_cpu_times_;
    std::sort(sorted.begin(), sorted.end());
    summary.median_step_cpu_ms = nearestRank(sorted, 0.5);
    summary.p999_step_cpu_ms = nearestRank(sorted, 0.999);
    summary.max_step_cpu_ms = sorted.back();
    summary.steps_over_sample_time = static_cast<int>(
        std::count_if(sorted.begin(), sorted.end(), [&](double ms) { return ms > 1e3 * ts; }));
  }
  result_.final_target = controller_.target();
  summary.message = setup_.message;
}

// The plant starts at rest at q_init: the path must start there (and end at
// a given target's q_catch), or the first solve would plan from elsewhere.
void checkFirstPath(const ClosedLoopSetup& setup, int n) {
  constexpr double kTolerance = 1e-6;  // rad
  const GeometricPath& path = *setup.first_path;
  if (path.dof() != n) throw InputError("closed loop: the first path has " + std::to_string(path.dof()) +
                                        " joints, the model " + std::to_string(n));
  if ((pathPoint(path, 0.0) - setup.q_init).lpNorm<Eigen::Infinity>() > kTolerance)
    throw InputError("closed loop: the first path must start at q_init");
  if (setup.target && (pathPoint(path, 1.0) - setup.target->q_catch).lpNorm<Eigen::Infinity>() > kTolerance)
    throw InputError("closed loop: the first path must end at the target's q_catch");
}

}  // namespace

void toolState(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
               double tool_offset, Eigen::Vector3d& position, Eigen::Vector3d& velocity) {
  Eigen::MatrixXd J(6, model.nq);
  computeJacobian(model, data, q, model.nq, J);
  const Eigen::Isometry3d& flange = flangePlacement(model, data);
  // tool0's z axis is the flange's x axis (catch_point.hpp).
  const Eigen::Vector3d offset = tool_offset * flange.rotation().col(0);
  position = flange.translation() + offset;
  const Eigen::Vector3d omega = J.bottomRows<3>() * qd;
  velocity = J.topRows<3>() * qd + omega.cross(offset);
}

ClosedLoopResult runClosedLoop(const ClosedLoopSetup& setup, Solver& solver, const ClosedLoopOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("closed loop: " + error);
  if (!setup.controller_model || !setup.plant) throw InputError("closed loop: controller model and plant are required");
  const int n = setup.controller_model->nq;
  if (setup.plant->model().nq != n) throw InputError("closed loop: plant and controller models differ in joints");
  if (setup.q_init.size() != n || !setup.q_init.allFinite())
    throw InputError("closed loop: q_init must be finite, dim " + std::to_string(n));
  if (setup.target && (setup.target->q_catch.size() != n || !setup.target->q_catch.allFinite() ||
                       !(setup.target->t_catch > 0.0)))
    throw InputError("closed loop: target q_catch must be finite, dim " + std::to_string(n) + ", t_catch > 0");
  if (!setup.target && !setup.provider) throw InputError("closed loop: neither a target nor a target provider");
  if ((setup.dq_start.size() != 0 && setup.dq_start.size() != n) || (setup.dq_end.size() != 0 && setup.dq_end.size() != n))
    throw InputError("closed loop: dq_start and dq_end must be empty or dim " + std::to_string(n));
  if (setup.first_path) checkFirstPath(setup, n);
  PlantLoop loop(setup, solver, options);
  return loop.run();
}

}  // namespace catchopt
