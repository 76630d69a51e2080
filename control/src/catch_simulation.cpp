// A configured ball-catching run (catch_simulation.hpp).
#include "catchopt/control/catch_simulation.hpp"

#include <algorithm>
#include <cstdio>

#include "catchopt/control/catchability.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/enum_text.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {

namespace {

// The path's end as the target of a fixed catch point (see simulateCatch),
// with a message when the ball passes beyond the catch radius.
CatchTarget pathEndTarget(const Model& model, const GeometricPath& path, const BallTrajectory& truth,
                          const CatchSimulationConfig& config, std::string& message) {
  const int n = model.nq;
  Eigen::VectorXd q_end(n), dq(n), ddq(n);
  path.evaluate(1.0, q_end, dq, ddq);
  CatchPointOptions options = config.catch_point;
  options.tool_offset = config.loop.tool_offset;
  PathEndCatch end = pathEndCatch(model, q_end, truth, options);
  const double t_nearest = end.target.t_catch;
  // T_catch > 0 for the loop; a pass at t = 0 cannot be reached anyway.
  end.target.t_catch = std::max(t_nearest, config.loop.sample_time);
  if (end.distance > config.loop.catch_radius) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "not catchable on this path: the ball passes %.4g m from the tool point at the path's end "
                  "(nearest at t = %.4g s), beyond catch_radius %.4g m",
                  end.distance, t_nearest, config.loop.catch_radius);
    message = text;
  }
  return end.target;
}

}  // namespace

NearestApproach nearestApproach(const BallTrajectory& flight, const Eigen::Vector3d& point,
                                const CatchPointOptions& options) {
  const auto distance = [&](double t) { return (flight.position(t) - point).norm(); };
  NearestApproach best{0.0, distance(0.0)};
  const double step = options.search_step;
  double t_last = 0.0;
  for (double t = step; t <= options.horizon + 1e-12; t += step) {
    if (flight.position(t).z() < options.ground_height) break;  // the flight ends on the floor
    t_last = t;
    const double d = distance(t);
    if (d < best.distance) best = {t, d};
  }
  // Golden-section search about the best sample (the distance is unimodal
  // over two steps of a smooth flight).
  double lo = std::max(0.0, best.t - step), hi = std::min(t_last, best.t + step);
  constexpr double kInvPhi = 0.6180339887498949;
  while (hi - lo > 1e-9) {
    const double a = hi - kInvPhi * (hi - lo), b = lo + kInvPhi * (hi - lo);
    if (distance(a) < distance(b)) hi = b; else lo = a;
  }
  const double t = 0.5 * (lo + hi);
  if (distance(t) < best.distance) best = {t, distance(t)};
  return best;
}

PathEndCatch pathEndCatch(const Model& model, const Eigen::VectorXd& q_end, const BallTrajectory& flight,
                          const CatchPointOptions& options) {
  if (q_end.size() != model.nq || !q_end.allFinite())
    throw InputError("path end: expected " + std::to_string(model.nq) + " finite joint values");
  PathEndCatch end;
  end.target.q_catch = q_end;
  Data data(model);
  Eigen::Vector3d velocity;
  toolState(model, data, q_end, Eigen::VectorXd::Zero(model.nq), options.tool_offset, end.target.position, velocity);
  const NearestApproach nearest = nearestApproach(flight, end.target.position, options);
  end.target.t_catch = nearest.t;
  end.distance = nearest.distance;
  return end;
}

namespace {
// A ball out of reach is a result (caught: false, with the reason), not an
// error: the input was well formed, the throw just cannot be caught.
ClosedLoopResult runCatch(const CatchSimulationConfig& config, Solver* solver);

ClosedLoopResult uncatchable(const std::string& reason, CatchabilityStage stage) {
  ClosedLoopResult result;
  result.summary.caught = false;
  result.summary.catchable = false;
  result.summary.catchability = std::string(toString(stage));
  result.summary.message = "the ball cannot be caught: " + reason;
  return result;
}
}  // namespace

ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, Solver* solver) {
  // The reader found no catch on the true flight: classify it for its stage.
  return simulateCatch(config, classifyCatchability(config), solver);
}

ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, const Catchability& catchability, Solver* solver) {
  // A path that fixes its own end is run even when the ball passes it by
  // (pathEndTarget says how far): the run is what the caller asked for.
  const bool fixed_path_end = config.first_path && config.path_fixes_end && !config.moving;
  if (!fixed_path_end && (catchability.stage == CatchabilityStage::kNoCatchPoint ||
                          catchability.stage == CatchabilityStage::kNoInverseKinematics))
    return uncatchable(catchability.reason, catchability.stage);
  if (!config.uncatchable_reason.empty()) return uncatchable(config.uncatchable_reason, CatchabilityStage::kNoCatchPoint);
  ClosedLoopResult result = runCatch(config, solver);
  result.summary.catchable = catchability.catchable;
  result.summary.catchability = std::string(toString(catchability.stage));
  if (!catchability.catchable && result.summary.message.empty()) result.summary.message = catchability.reason;
  return result;
}

namespace {
ClosedLoopResult runCatch(const CatchSimulationConfig& config, Solver* solver) {
  const Model model = config.robot.urdf_path.empty() ? loadUrdf(defaultRobotPath()) : config.robot.loadModel();
  if (config.q_init.size() != model.nq)
    throw InputError("q_init has " + std::to_string(config.q_init.size()) + " entries, the robot " +
                     std::to_string(model.nq) + " joints");
  const Model plant_model = scaledModel(model, config.plant_scaling);
  PlantSimulator plant(plant_model, config.plant);
  const auto ik = makeInverseKinematics(model);
  const BallTrajectory truth(config.ball, config.ball_parameters);

  std::unique_ptr<Solver> owned;
  if (!solver) {
    owned = makeSolver(config.solver);
    for (const auto& [key, value] : config.solver_options) owned->setOption(key, value);
    solver = owned.get();
  }

  ClosedLoopSetup setup;
  setup.controller_model = &model;
  setup.plant = &plant;
  setup.q_init = config.q_init;
  setup.dq_start = config.dq_start;
  setup.dq_end = config.dq_end;
  setup.first_path = config.first_path;
  setup.ball = truth;
  Data data(model);

  // The catch point heuristic and the IK branch refer to the start
  // configuration throughout, so that the target moves only with the ball
  // estimate, not with the arm's own motion towards it.
  auto toTarget = [&](const CatchPlan& plan) {
    CatchTarget target;
    target.q_catch = plan.q_catch;
    target.t_catch = plan.point.t_catch;
    target.position = plan.point.catch_point;
    return target;
  };

  std::unique_ptr<BallObservationGenerator> camera;
  std::unique_ptr<BallTrajectoryEstimator> estimator;
  int estimates_without_ik = 0;
  if (!config.moving && config.first_path && config.path_fixes_end) {
    setup.target = pathEndTarget(model, *config.first_path, truth, config, setup.message);
  } else if (!config.moving) {
    const CatchPlan plan = planCatch(model, data, *ik, truth, 0.0, config.q_init, config.catch_point);
    if (!plan.catchable) return uncatchable(plan.reason, CatchabilityStage::kNoCatchPoint);
    setup.target = toTarget(plan);
  } else {
    BallEstimatorOptions estimator_options = config.ball_estimator;
    estimator_options.ball = config.ball_parameters;
    camera = std::make_unique<BallObservationGenerator>(truth, config.observations);
    estimator = std::make_unique<BallTrajectoryEstimator>(estimator_options);
    setup.provider = [&](double t, const Eigen::VectorXd&) -> std::optional<CatchTarget> {
      // An estimate with a catch point but no IK solution there (ik.reason set
      // by planCatch) is counted: a miss without a plan is then put down to IK.
      for (const BallObservation& obs : camera->until(t)) estimator->addObservation(obs);
      if (estimator->numObservations() < config.min_observations) return std::nullopt;
      const BallEstimate estimate = estimator->estimate();
      if (!estimate.valid) return std::nullopt;
      const CatchPlan plan = planCatch(model, data, *ik, estimate.trajectory, t, config.q_init, config.catch_point);
      if (!plan.catchable) {
        if (plan.point.catchable) ++estimates_without_ik;
        return std::nullopt;
      }
      CatchTarget target = toTarget(plan);
      target.flight = estimate.trajectory;
      return target;
    };
  }
  ClosedLoopResult result = runClosedLoop(setup, *solver, config.loop);
  result.summary.estimates_without_ik = estimates_without_ik;
  return result;
}
}  // namespace

}  // namespace catchopt
