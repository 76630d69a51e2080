// A controller step of the shrinking-horizon loop with the ipm backend
// allocates nothing once the first step has prepared the problem and the
// session: every heap allocation of this test program is counted
// (catchopt/test_support/allocation_counter.hpp) around each later step.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "catchopt/control/shrinking_horizon_controller.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/allocation_counter.hpp"
#include "catchopt/test_support/irb120_robot.hpp"

namespace catchopt {
namespace {

// The report's catch: IRB 120 at rest, the ball from (2, 0, 0) m at
// (-3.15, 0, 2.86) m/s, the catch point from its flight.
struct Scene {
  Model model = loadUrdf(defaultRobotPath());
  Eigen::VectorXd q_init = (Eigen::VectorXd(6) << 0.0, 0.0, 0.0, 0.0, 0.5, 0.0).finished();
  CatchTarget target;

  Scene() {
    Data data(model);
    const auto ik = makeInverseKinematics(model);
    BallState ball;
    ball.position = Eigen::Vector3d(2.0, 0.0, 0.0);
    ball.velocity = Eigen::Vector3d(-3.15, 0.0, 2.86);
    const CatchPlan plan = planCatch(model, data, *ik, BallTrajectory(ball, BallParameters{}), 0.0, q_init,
                                     catchopt::testing::irb120CatchPointOptions());
    target.q_catch = plan.q_catch;
    target.t_catch = plan.point.t_catch;
    target.position = plan.point.catch_point;
  }
};

// Each later step (the arm on the previous step's reference, so that every
// step re-solves from a new state) counts no allocation, and re-solves.
void expectAllocationFreeSteps(int num_points, PathObjective objective) {
  const Scene scene;
  const auto solver = makeSolver("ipm");
  ClosedLoopOptions options;
  options.num_points = num_points;
  options.objective = objective;
  ShrinkingHorizonController controller(scene.model, *solver, options);
  controller.startPath(scene.target, scene.q_init, Eigen::VectorXd(), Eigen::VectorXd());
  Eigen::VectorXd q = scene.q_init, qd = Eigen::VectorXd::Zero(6);
  ClosedLoopSample sample;
  // Up to the termination operation (planned once, allocating), which
  // comes after about 20 samples here.
  int steps = 0;
  for (int k = 0; k < 40; ++k, ++steps) {
    const long before = test::allocationCount();
    const PlantCommand& command = controller.step(k * options.sample_time, q, qd, sample);
    const long allocations = test::allocationCount() - before;
    if (controller.mode() != ControllerMode::kTrack) break;
    EXPECT_EQ(sample.status, "optimal") << "step " << k;
    EXPECT_EQ(sample.grid_points, num_points);
    if (k > 0) {
      EXPECT_EQ(allocations, 0) << "step " << k;
    }
    q = command.q_ref;
    qd = command.qd_ref;
  }
  EXPECT_GE(steps, 8);
  EXPECT_EQ(controller.failedSolves(), 0);
}

TEST(ControllerNoAllocation, EnergyOptimalStepsAtN15) { expectAllocationFreeSteps(15, PathObjective::kEnergy); }

TEST(ControllerNoAllocation, TimeEnergyStepsAtN50) { expectAllocationFreeSteps(50, PathObjective::kTimeEnergy); }

// The counter works: the first step prepares the problem and the session,
// which allocates.
TEST(ControllerNoAllocation, TheFirstStepAllocates) {
  const Scene scene;
  const auto solver = makeSolver("ipm");
  ClosedLoopOptions options;
  ShrinkingHorizonController controller(scene.model, *solver, options);
  controller.startPath(scene.target, scene.q_init, Eigen::VectorXd(), Eigen::VectorXd());
  ClosedLoopSample sample;
  const long before = test::allocationCount();
  controller.step(0.0, scene.q_init, Eigen::VectorXd::Zero(6), sample);
  EXPECT_GT(test::allocationCount(), before);
  EXPECT_EQ(sample.status, "optimal");
}

}  // namespace
}  // namespace catchopt
