// The online shrinking-horizon closed loop (closed_loop.hpp).
#include "catchopt/control/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_verifier.hpp"

namespace catchopt {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
double cpuMsSince(std::clock_t start) { return 1e3 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

// Median, 99th percentile (nearest rank) and maximum of values (not empty).
void percentiles(std::vector<double> values, double& median, double& p99, double& max) {
  std::sort(values.begin(), values.end());
  max = values.back();
  median = values[values.size() / 2];
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(values.size())));
  p99 = values[std::min(values.size() - 1, rank - 1)];
}

// The last good solution, in the current path's s.
struct StoredSolution {
  bool valid = false;
  Eigen::VectorXd s, a, b, dt;
  Eigen::MatrixXd tau_mid;  // nq x (N - 1)
  SolveResult result;       // its primal-dual point, for Solver::setWarmStart

  int intervalAt(double s_now) const {
    const int intervals = static_cast<int>(a.size());
    for (int j = 0; j < intervals; ++j)
      if (s_now < s[j + 1]) return j;
    return intervals - 1;
  }
  // b linearly interpolated in s (clamped to the grid).
  double bAt(double s_query) const {
    if (s_query <= s[0]) return b[0];
    const int j = intervalAt(s_query);
    const double w = std::clamp((s_query - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0);
    return (1.0 - w) * b[j] + w * b[j + 1];
  }
  // The report's reparameterisation onto a path regenerated at s_now.
  void mapOntoRegeneratedPath(double s_now) {
    const double scale = 1.0 - s_now;
    s = ((s.array() - s_now) / scale).matrix();
    b /= scale * scale;
    a /= scale;
  }
};

enum class Mode { kWait, kTrack, kTerminate, kHold };
const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kWait: return "wait";
    case Mode::kTrack: return "track";
    case Mode::kTerminate: return "terminate";
    case Mode::kHold: return "hold";
  }
  return "?";
}

class LoopRunner {
 public:
  LoopRunner(const ClosedLoopSetup& setup, Solver& solver, const ClosedLoopOptions& options)
      : setup_(setup),
        model_(*setup.controller_model),
        data_(model_),
        plant_(*setup.plant),
        solver_(solver),
        options_(options),
        n_(model_.nq) {}

  ClosedLoopResult run();

 private:
  void startPath(const CatchTarget& target, const Eigen::VectorXd& q_from);
  void regenerate(const CatchTarget& target);
  bool solve(double s_now, double b_init, double t, ClosedLoopSample& sample);
  double estimate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double s_old, double b);
  void holdCommand(const Eigen::VectorXd& q_hold);
  void advanceWithCatchCheck(double t);

  const ClosedLoopSetup& setup_;
  const Model& model_;
  Data data_;
  PlantSimulator& plant_;
  Solver& solver_;
  const ClosedLoopOptions& options_;
  const int n_;

  std::shared_ptr<GeometricPath> path_;
  DiscretePath discrete_;
  CatchTarget target_;
  StoredSolution stored_;
  Mode mode_ = Mode::kWait;
  PlantCommand command_;
  std::vector<TerminationStep> termination_;
  std::size_t termination_index_ = 0;
  double s_old_ = 0.0, s_true_old_ = 0.0, b_ref_ = 0.0;
  bool first_solve_ = true;
  int samples_left_ = 0;
  double t_motion_start_ = -1.0, t_hold_ = -1.0, energy_at_hold_ = 0.0;
  bool catch_checked_ = false;
  ClosedLoopResult result_;
  std::vector<double> solve_times_, solve_cpu_times_;
};

void LoopRunner::startPath(const CatchTarget& target, const Eigen::VectorXd& q_from) {
  target_ = target;
  const Eigen::VectorXd chord = target.q_catch - q_from;
  const Eigen::VectorXd dq0 = setup_.dq_start.size() ? setup_.dq_start : chord;
  const Eigen::VectorXd dq1 = setup_.dq_end.size() ? setup_.dq_end : chord;
  path_ = std::make_shared<CubicPath>(q_from, target.q_catch, dq0, dq1);
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete)
    discrete_ = samplePath(*path_, options_.estimator.discrete_samples);
  stored_ = StoredSolution{};
  s_old_ = s_true_old_ = 0.0;
  b_ref_ = 0.0;
  first_solve_ = true;
  samples_left_ = 0;
}

void LoopRunner::regenerate(const CatchTarget& target) {
  const double s_now = std::min(s_old_, 1.0 - 1e-6);
  path_ = std::make_shared<QuarticPath>(QuarticPath::regenerate(*path_, s_now, target.q_catch));
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete)
    discrete_ = samplePath(*path_, options_.estimator.discrete_samples);
  if (stored_.valid) stored_.mapOntoRegeneratedPath(s_now);
  const double scale = 1.0 - s_now;
  b_ref_ /= scale * scale;
  s_true_old_ = std::max(0.0, (s_true_old_ - s_now) / scale);
  s_old_ = 0.0;
  samples_left_ = 0;
  target_ = target;
  ++result_.summary.regenerations;
}

double LoopRunner::estimate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double s_old, double b) {
  if (options_.estimator.kind == PathEstimatorKind::kDiscrete) return estimatePathParameterDiscrete(discrete_, q).s;
  Eigen::VectorXd q_path(n_), dq_path(n_), ddq_path(n_);
  Eigen::VectorXd dq_ds;
  if (b > options_.interpolation.slope_floor_b) {
    dq_ds = qd / std::sqrt(b);
  } else {
    path_->evaluate(s_old, q_path, dq_path, ddq_path);
    dq_ds = dq_path;  // at rest the slope carries no information: take the path's own
  }
  return estimatePathParameter(*path_, q, dq_ds, s_old, options_.estimator).s;
}

bool LoopRunner::solve(double s_now, double b_init, double t, ClosedLoopSample& sample) {
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  PathParameterSettings settings;
  settings.num_points = options_.num_points;
  settings.s_begin = s_now;
  settings.b_init = b_init;
  settings.b_end = 0.0;
  settings.objective = options_.objective;
  settings.gamma = options_.gamma;
  const double remaining = target_.t_catch - t;
  if (options_.time_constraint && remaining > 1e-3) settings.t_catch = remaining;
  sample.grid_points = options_.num_points;

  SolveResult result;
  std::unique_ptr<PathParameterProblem> problem;
  try {
    const PathParameterData data = buildPathParameterData(model_, data_, *path_, settings);
    problem = makePathParameterProblem(data, settings.objectiveSpec(), options_.problem);
    Eigen::VectorXd x0;
    if (options_.warm_start && stored_.valid) {
      // Shift the previous solution onto the new grid: b interpolated in s,
      // the boundary values imposed, a from b' = 2a.
      const int N = data.num_points;
      Eigen::VectorXd b(N), a(N - 1);
      for (int i = 0; i < N; ++i) b[i] = std::max(0.0, stored_.bAt(data.gridPoint(i)));
      b[0] = b_init;
      b[N - 1] = 0.0;
      for (int i = 0; i + 1 < N; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data.ds);
      x0 = problem->pack(a, b);
      // The multipliers of the previous step belong to the same grid
      // indices on a slightly shorter horizon: a good dual start for an
      // interior-point backend (the primal start is the shifted profile).
      if (stored_.result.x.size() == x0.size()) {
        SolveResult warm = stored_.result;
        warm.x = x0;
        solver_.setWarmStart(warm);
      } else {
        solver_.clearWarmStart();
      }
    } else {
      solver_.clearWarmStart();
    }
    result = solver_.solve(*problem, x0);
  } catch (const InputError& error) {
    // A problem that cannot be built here (e.g. an unreachable remaining
    // time) is a failed solve of this step, not of the run.
    result.status = SolveStatus::kInvalidProblem;
    result.message = error.what();
  }
  PathVerification verification;
  if (problem && result.hasSolution()) verification = verifyAndDowngrade(*problem, result);
  sample.solve_ms = msSince(start);
  sample.solve_cpu_ms = cpuMsSince(cpu_start);
  solve_times_.push_back(sample.solve_ms);
  solve_cpu_times_.push_back(sample.solve_cpu_ms);
  if (sample.solve_ms > 1e3 * options_.sample_time) ++result_.summary.solves_over_sample_time;
  ++result_.summary.solves;
  if (!result.isOptimal()) {
    ++result_.summary.failed_solves;
    sample.status = "fallback:" + std::string(toString(result.status));
    return false;
  }
  sample.status = "optimal";
  stored_.valid = true;
  problem->unpack(result.x, stored_.a, stored_.b);
  const int N = problem->data().num_points;
  stored_.s.resize(N);
  for (int i = 0; i < N; ++i) stored_.s[i] = problem->data().gridPoint(i);
  stored_.tau_mid = verification.tau_mid;
  stored_.dt = verification.dt;
  stored_.result = std::move(result);
  return true;
}

void LoopRunner::holdCommand(const Eigen::VectorXd& q_hold) {
  computeGravity(model_, data_, q_hold);
  command_.tau_ff = data_.g;
  command_.q_ref = q_hold;
  command_.qd_ref = Eigen::VectorXd::Zero(n_);
}

void LoopRunner::advanceWithCatchCheck(double t) {
  const double ts = options_.sample_time;
  const double t_catch = target_.t_catch;
  if (!catch_checked_ && mode_ != Mode::kWait && t_catch >= t && t_catch < t + ts) {
    // Split the sample at the ball's arrival to look at the tool there.
    if (t_catch > t) plant_.advance(command_, t_catch - t);
    Data plant_data(plant_.model());
    Eigen::Vector3d p, v;
    toolState(plant_.model(), plant_data, plant_.q(), plant_.qd(), options_.tool_offset, p, v);
    const Eigen::Vector3d ball = setup_.ball ? setup_.ball->position(t_catch) : target_.position;
    auto& summary = result_.summary;
    summary.catch_position_error_m = (p - ball).norm();
    summary.catch_velocity_error = v.norm();
    summary.final_joint_error = (plant_.q() - target_.q_catch).norm();
    summary.caught =
        summary.catch_position_error_m <= options_.catch_radius && summary.catch_velocity_error <= options_.rest_speed;
    catch_checked_ = true;
    if (t + ts - t_catch > 1e-12) plant_.advance(command_, t + ts - t_catch);
    return;
  }
  plant_.advance(command_, ts);
}

ClosedLoopResult LoopRunner::run() {
  const double ts = options_.sample_time;
  plant_.reset(setup_.q_init, Eigen::VectorXd::Zero(n_), 0.0);
  holdCommand(setup_.q_init);
  if (setup_.target) {
    startPath(*setup_.target, setup_.q_init);
    mode_ = Mode::kTrack;
    t_motion_start_ = 0.0;
  }
  double next_camera = 0.0;
  Eigen::VectorXd qm(n_), qdm(n_);
  InterpolatedCommand interpolated;
  double t_end = setup_.target ? setup_.target->t_catch + options_.time_after_catch : 5.0;

  for (long k = 0;; ++k) {
    const double t = k * ts;
    if (t > t_end + 1e-12) break;
    ClosedLoopSample sample;
    sample.t = t;
    sample.q = plant_.q();
    sample.qd = plant_.qd();
    plant_.measure(qm, qdm);
    const auto step_start = Clock::now();

    // Camera frame: a new target estimate.
    if (setup_.provider && t + 1e-12 >= next_camera) {
      next_camera += options_.camera_period;
      if (auto target = setup_.provider(t, qm)) {
        if (mode_ == Mode::kWait) {
          startPath(*target, qm);
          mode_ = Mode::kTrack;
          t_motion_start_ = t;
        } else if (mode_ == Mode::kTrack && (target->position - target_.position).norm() > options_.regeneration_tolerance &&
                   target->t_catch - t > options_.regeneration_min_time) {
          regenerate(*target);
        }
        t_end = target_.t_catch + options_.time_after_catch;
      }
    }

    if (mode_ == Mode::kTrack) {
      const double s_est = estimate(qm, qdm, s_old_, b_ref_);
      sample.s_estimated = s_est;
      const double s_now = std::clamp(s_est, 0.0, 1.0);
      s_old_ = s_now;
      bool solved_now = false;
      if (s_now >= 1.0 - 1e-9) {
        mode_ = Mode::kHold;
      } else if (options_.resolve == ResolvePolicy::kEverySample || samples_left_ <= 0 || !stored_.valid) {
        Eigen::VectorXd q_path(n_), dq_path(n_), ddq_path(n_);
        path_->evaluate(s_now, q_path, dq_path, ddq_path);
        const double speed = std::max(0.0, dq_path.dot(qdm) / std::max(dq_path.squaredNorm(), 1e-12));
        double b_init = speed * speed;
        if (first_solve_ && options_.first_b_init) b_init = *options_.first_b_init;
        first_solve_ = false;
        solved_now = solve(s_now, b_init, t, sample);
        if (solved_now) {
          samples_left_ = std::max(1, static_cast<int>(std::floor(stored_.dt[0] / ts)));
          if (stored_.dt[0] < options_.termination_tolerance * ts) {
            termination_ = planTermination(model_, data_, stored_.tau_mid, stored_.dt, ts, qm, qdm, target_.q_catch,
                                           options_.averaging);
            termination_index_ = 0;
            mode_ = Mode::kTerminate;
            result_.summary.terminated = true;
          }
        }
      }
      if (mode_ == Mode::kTrack) {
        if (stored_.valid) {
          const int j = stored_.intervalAt(s_now);
          const SolutionInterval interval{stored_.s[j], stored_.s[j + 1], stored_.a[j], stored_.b[j], stored_.b[j + 1]};
          interpolateTorque(model_, data_, *path_, interval, s_now, qm, qdm, ts, interpolated, options_.interpolation);
          command_.tau_ff = interpolated.tau;
          command_.q_ref = interpolated.q_ref;
          command_.qd_ref = interpolated.qd_ref;
          b_ref_ = std::max(0.0, stored_.bAt(interpolated.s_ref));
          sample.b_inter = interpolated.b_inter;
          sample.first_interval_dt = stored_.dt[j];
          sample.tau_nlp = stored_.tau_mid.col(j);
          if (!solved_now && sample.status.empty()) sample.status = "interpolate";
        } else {
          holdCommand(qm);  // no solution yet: hold where the arm is
          if (sample.status.empty()) sample.status = "no_solution";
        }
        --samples_left_;
      }
    }
    if (mode_ == Mode::kTerminate) {
      const TerminationStep& step = termination_[termination_index_];
      command_.tau_ff = step.tau;
      command_.q_ref = step.q_ref;
      command_.qd_ref = step.qd_ref;
      if (sample.status.empty()) sample.status = "termination";
      if (++termination_index_ + 1 >= termination_.size()) mode_ = Mode::kHold;
      sample.mode = "terminate";
    } else if (mode_ == Mode::kHold) {
      if (t_hold_ < 0.0) {
        t_hold_ = t;
        energy_at_hold_ = plant_.normalizedEnergy();
        holdCommand(target_.q_catch);
      }
      if (sample.status.empty()) sample.status = "hold";
    } else if (mode_ == Mode::kWait) {
      sample.status = "wait";
    }
    if (sample.mode.empty()) sample.mode = modeName(mode_);
    sample.step_ms = msSince(step_start);
    if (sample.s_estimated == 0.0 && mode_ != Mode::kTrack) sample.s_estimated = s_old_;

    sample.q_ref = command_.q_ref;
    sample.qd_ref = command_.qd_ref;
    sample.tau_ff = command_.tau_ff;
    sample.tau_applied.resize(n_);
    drivesTorque(plant_.model(), plant_.kp(), plant_.kd(), plant_.options().saturate, command_, plant_.q(), plant_.qd(), sample.tau_applied);
    if (mode_ != Mode::kWait && path_) {
      // The true state's path parameter (not used by the controller).
      s_true_old_ = estimate(plant_.q(), plant_.qd(), s_true_old_, b_ref_);
      sample.s_true = s_true_old_;
    }
    if (sample.tau_nlp.size() == 0) sample.tau_nlp = command_.tau_ff;

    advanceWithCatchCheck(t);
    sample.qd_error = plant_.qd() - command_.qd_ref;
    result_.samples.push_back(std::move(sample));
  }

  auto& summary = result_.summary;
  const double t_last = result_.samples.empty() ? 0.0 : result_.samples.back().t + ts;
  summary.duration_s = (t_hold_ >= 0.0 ? t_hold_ : t_last) - std::max(0.0, t_motion_start_);
  summary.energy = t_hold_ >= 0.0 ? energy_at_hold_ : plant_.normalizedEnergy();
  summary.t_catch = target_.t_catch;
  if (!solve_times_.empty()) {
    percentiles(solve_times_, summary.median_solve_ms, summary.p99_solve_ms, summary.max_solve_ms);
    percentiles(solve_cpu_times_, summary.median_solve_cpu_ms, summary.p99_solve_cpu_ms, summary.max_solve_cpu_ms);
  }
  result_.final_target = target_;
  return std::move(result_);
}

}  // namespace

std::string toString(ResolvePolicy policy) {
  return policy == ResolvePolicy::kEverySample ? "every_sample" : "per_interval";
}

ResolvePolicy resolvePolicyFromString(const std::string& name) {
  if (name == "every_sample") return ResolvePolicy::kEverySample;
  if (name == "per_interval") return ResolvePolicy::kPerInterval;
  throw InputError("unknown resolve policy '" + name + "' (expected every_sample or per_interval)");
}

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
  LoopRunner runner(setup, solver, options);
  return runner.run();
}

}  // namespace catchopt
