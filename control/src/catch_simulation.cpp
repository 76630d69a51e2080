// A configured ball-catching run (catch_simulation.hpp).
#include "catchopt/control/catch_simulation.hpp"

#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {

ClosedLoopResult simulateCatch(const CatchSimulationConfig& config, Solver* solver) {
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
  if (!config.moving) {
    const CatchPlan plan = planCatch(model, data, *ik, truth, 0.0, config.q_init, config.catch_point);
    if (!plan.catchable) throw InputError("the ball cannot be caught: " + plan.reason);
    setup.target = toTarget(plan);
  } else {
    BallEstimatorOptions estimator_options = config.ball_estimator;
    estimator_options.ball = config.ball_parameters;
    camera = std::make_unique<BallObservationGenerator>(truth, config.observations);
    estimator = std::make_unique<BallTrajectoryEstimator>(estimator_options);
    // Catchability is checked once on the true flight, so that a config whose
    // ball never comes within reach is refused instead of idling.
    const CatchPlan check = planCatch(model, data, *ik, truth, 0.0, config.q_init, config.catch_point);
    if (!check.catchable) throw InputError("the ball cannot be caught: " + check.reason);
    setup.provider = [&](double t, const Eigen::VectorXd&) -> std::optional<CatchTarget> {
      for (const BallObservation& obs : camera->until(t)) estimator->addObservation(obs);
      if (estimator->numObservations() < config.min_observations) return std::nullopt;
      const BallEstimate estimate = estimator->estimate();
      if (!estimate.valid) return std::nullopt;
      const CatchPlan plan = planCatch(model, data, *ik, estimate.trajectory, t, config.q_init, config.catch_point);
      if (!plan.catchable) return std::nullopt;
      return toTarget(plan);
    };
  }
  return runClosedLoop(setup, *solver, config.loop);
}

}  // namespace catchopt
