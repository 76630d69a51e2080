// The catchability classification on hand-made throws, and the actuation
// delay with its predictors against cases with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/catchability.hpp"
#include "catchopt/control/state_predictor.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"

namespace catchopt {
namespace {

CatchSimulationConfig throwConfig(const std::string& position, const std::string& velocity,
                                  const std::string& loop = "{}") {
  return parseCatchSimulationConfig("path: {q_init: [0, 0, 0, 0, 0.5, 0], tangent_factors: [1, 1]}\n"
                                    "ball: {position: " + position + ", velocity: " + velocity + "}\n"
                                    "loop: " + loop + "\nproblem: {N: 15}\nsolver: conic\n",
                                    "throw.yaml");
}

TEST(Catchability, TheReportsThrowIsCatchable) {
  const Catchability c = classifyCatchability(throwConfig("[2, 0, 0]", "[-3.15, 0, 2.86]"));
  EXPECT_TRUE(c.catchable) << c.reason;
  EXPECT_EQ(c.stage, CatchabilityStage::kCatchable);
  EXPECT_LE(c.t_min, c.t_catch);
  EXPECT_GT(c.t_min, 0.05);
}

TEST(Catchability, ABallThatLandsShortHasNoCatchPoint) {
  // 2 m/s from 2 m away: on the floor 0.5 m from its launch point.
  const Catchability c = classifyCatchability(throwConfig("[2, 0, 0]", "[-1.4, 0, 1.4]"));
  EXPECT_FALSE(c.catchable);
  EXPECT_EQ(c.stage, CatchabilityStage::kNoCatchPoint);
  EXPECT_FALSE(c.reason.empty());
}

TEST(Catchability, ABallPassingBesideTheRobotIsOutOfReach) {
  // Parallel to the robot's x axis, 1.5 m to its side: never in the workspace.
  const Catchability c = classifyCatchability(throwConfig("[2, 1.5, 0]", "[-3.15, 0, 2.86]"));
  EXPECT_FALSE(c.catchable);
  EXPECT_EQ(c.stage, CatchabilityStage::kNoCatchPoint);
}

TEST(Catchability, ABallArrivingTooSoonIsInfeasibleForTheRobotsLimits) {
  // Shot from 0.8 m at 12 m/s: in the workspace after a few tens of
  // milliseconds, long before the arm can reach the catch pose.
  const Catchability c = classifyCatchability(throwConfig("[0.9, 0, 0.4]", "[-12, 0, 0.5]"));
  EXPECT_FALSE(c.catchable) << c.reason;
  EXPECT_EQ(c.stage, CatchabilityStage::kInfeasible) << c.reason;
  EXPECT_GT(c.t_min, c.t_catch);
}

TEST(Catchability, SimulateReturnsAnUncatchableThrowAsAResult) {
  const ClosedLoopResult result = simulateCatch(throwConfig("[2, 0, 0]", "[-1.4, 0, 1.4]"));
  EXPECT_FALSE(result.summary.caught);
  ASSERT_TRUE(result.summary.catchable.has_value());
  EXPECT_FALSE(*result.summary.catchable);
  EXPECT_EQ(result.summary.catchability, "no_catch_point");
  EXPECT_EQ(result.summary.solves, 0);
}

TEST(Catchability, AGivenClassificationIsTheRunsAndNotMadeAgain) {
  // A catch study classifies each throw once: the run takes its verdict.
  // The report's throw, told "no catch point", is returned as that result
  // without a loop; told "infeasible" it runs, and says so, where its own
  // classification says catchable.
  const CatchSimulationConfig config = throwConfig("[2, 0, 0]", "[-3.15, 0, 2.86]");
  Catchability told = classifyCatchability(config);
  ASSERT_TRUE(told.catchable);
  told.catchable = false;
  told.stage = CatchabilityStage::kNoCatchPoint;
  told.reason = "as told";
  const ClosedLoopResult skipped = simulateCatch(config, told);
  EXPECT_EQ(skipped.summary.catchability, "no_catch_point");
  EXPECT_EQ(skipped.summary.solves, 0);
  EXPECT_NE(skipped.summary.message.find("as told"), std::string::npos) << skipped.summary.message;
  told.stage = CatchabilityStage::kInfeasible;
  const ClosedLoopResult ran = simulateCatch(config, told);
  EXPECT_EQ(ran.summary.catchability, "infeasible");
  ASSERT_TRUE(ran.summary.catchable.has_value());
  EXPECT_FALSE(*ran.summary.catchable);
  EXPECT_GT(ran.summary.solves, 0);
  const ClosedLoopResult own = simulateCatch(config);
  EXPECT_EQ(own.summary.catchability, "catchable");
  EXPECT_EQ(own.summary.solves, ran.summary.solves);  // the same loop either way
}

PlantCommand holdCommand(const Model& model, const Eigen::VectorXd& q) {
  Data data(model);
  computeGravity(model, data, q);
  return {data.g, q, Eigen::VectorXd::Zero(model.nq)};
}

TEST(Delay, PendingCommandsComeOutInOrderAfterTheDelay) {
  const Model model = loadUrdf(defaultRobotPath());
  PlantCommand initial = holdCommand(model, Eigen::VectorXd::Zero(6));
  PendingCommands pending;
  pending.reset(2, initial);
  PlantCommand c1 = initial, c2 = initial, c3 = initial;
  c1.tau_ff.setConstant(1.0);
  c2.tau_ff.setConstant(2.0);
  c3.tau_ff.setConstant(3.0);
  EXPECT_EQ(pending.exchange(c1).tau_ff, initial.tau_ff);
  EXPECT_EQ(pending.exchange(c2).tau_ff, initial.tau_ff);
  EXPECT_EQ(pending.exchange(c3).tau_ff, c1.tau_ff);
  EXPECT_EQ(pending[0].tau_ff, c2.tau_ff);
  EXPECT_EQ(pending[1].tau_ff, c3.tau_ff);
  PendingCommands none;
  none.reset(0, initial);
  EXPECT_EQ(&none.exchange(c1), &c1);
}

TEST(Delay, TheLinearPredictorIsExactAtConstantVelocity) {
  const Model model = loadUrdf(defaultRobotPath());
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -0.3, 0.4), qd = Eigen::VectorXd::LinSpaced(6, 1.0, -0.5);
  PendingCommands pending;
  pending.reset(3, holdCommand(model, q));
  StatePredictor linear(model, StatePredictorKind::kLinear, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), true,
                        4e-3);
  Eigen::VectorXd q_hat, qd_hat;
  linear.predict(q, qd, pending, q_hat, qd_hat);
  // q(t + d) = q + qd d for the constant velocity qd, d = 3 * 4 ms.
  EXPECT_LT((q_hat - (q + 0.012 * qd)).norm(), 1e-15);
  EXPECT_EQ(qd_hat, qd);
}

TEST(Delay, TheModelPredictorForeseesAPlantOfItsOwnModel) {
  // A plant that is the controller's model, measured without noise: the
  // model predictor must give its state after the pending commands exactly.
  const Model model = loadUrdf(defaultRobotPath());
  PlantSimulator plant(model, PlantOptions{});
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -0.2, 0.3), qd = Eigen::VectorXd::Constant(6, 0.4);
  plant.reset(q, qd);
  PendingCommands pending;
  PlantCommand push = holdCommand(model, q);
  push.qd_ref.setConstant(1.0);
  pending.reset(2, push);
  StatePredictor predictor(model, StatePredictorKind::kModel, plant.kp(), plant.kd(), true, 4e-3);
  Eigen::VectorXd q_hat, qd_hat;
  predictor.predict(q, qd, pending, q_hat, qd_hat);
  plant.advance(pending[0], 4e-3);
  plant.advance(pending[1], 4e-3);
  EXPECT_LT((q_hat - plant.q()).norm(), 1e-12);
  EXPECT_LT((qd_hat - plant.qd()).norm(), 1e-10);
  EXPECT_GT((qd_hat - qd).norm(), 1e-2);  // the state did change over the delay
}

// The largest velocity tracking error |qd - qd_ref| of a run.
double largestTrackingError(const ClosedLoopResult& result) {
  double largest = 0.0;
  for (const ClosedLoopSample& s : result.samples)
    if (s.mode == "track") largest = std::max(largest, s.qd_error.lpNorm<Eigen::Infinity>());
  return largest;
}

TEST(Delay, ThePredictorCompensatesTheDelayInTheLoop) {
  const std::string ball = "[2, 0, 0]", velocity = "[-3.15, 0, 2.86]";
  const ClosedLoopResult no_delay =
      simulateCatch(throwConfig(ball, velocity, "{actuation_delay_samples: 0, predictor: none}"));
  const ClosedLoopResult delayed =
      simulateCatch(throwConfig(ball, velocity, "{actuation_delay_samples: 2, predictor: none}"));
  const ClosedLoopResult predicted =
      simulateCatch(throwConfig(ball, velocity, "{actuation_delay_samples: 2, predictor: model}"));
  // Without compensation the arm follows commands meant for 8 ms earlier.
  const double e0 = largestTrackingError(no_delay), e_delay = largestTrackingError(delayed),
               e_predicted = largestTrackingError(predicted);
  EXPECT_GT(e_delay, 1.5 * e0);
  EXPECT_LT(e_predicted, e_delay);
  EXPECT_TRUE(no_delay.summary.caught);
  EXPECT_TRUE(predicted.summary.caught);
  // With no delay a predictor has nothing to do: the same run.
  const ClosedLoopResult no_delay_model =
      simulateCatch(throwConfig(ball, velocity, "{actuation_delay_samples: 0, predictor: model}"));
  ASSERT_EQ(no_delay_model.samples.size(), no_delay.samples.size());
  EXPECT_EQ(no_delay_model.samples.back().q, no_delay.samples.back().q);
}

}  // namespace
}  // namespace catchopt
