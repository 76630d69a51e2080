// Closed-form and numerical inverse kinematics, checked by the core's
// forward kinematics on the model read from the shipped URDF.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/kinematics/numerical_inverse_kinematics.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {
namespace {

class InverseKinematicsTest : public ::testing::Test {
 protected:
  InverseKinematicsTest() : model(loadUrdf(defaultRobotPath())), data(model) {}
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) {
    forwardKinematics(model, data, q);
    return flangePlacement(model, data);
  }
  Eigen::VectorXd randomConfiguration(std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) {
      q(j) = model.position_lower(j) + unit(random) * (model.position_upper(j) - model.position_lower(j));
    }
    return q;
  }
  Model model;
  Data data;
};

TEST_F(InverseKinematicsTest, GeometryIsReadFromTheUrdf) {
  const Irb120InverseKinematics ik(model);
  EXPECT_NEAR(ik.shoulderHeight(), 0.29, 1e-12);
  EXPECT_NEAR(ik.wristOffset(), 0.072, 1e-12);
  EXPECT_EQ(makeInverseKinematics(model)->name(), "irb120-closed-form");
}

TEST_F(InverseKinematicsTest, EverySolutionReproducesRandomPoses) {
  const Irb120InverseKinematics ik(model);
  std::mt19937_64 random(2024);
  int total_solutions = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(random);
    const Eigen::Isometry3d target = fk(q);
    const IkResult result = ik.solve(target, Eigen::VectorXd::Zero(6));
    ASSERT_TRUE(result.success) << result.reason;
    EXPECT_LT(result.max_position_error, 1e-9);
    EXPECT_LT(result.max_orientation_error, 1e-9);
    double nearest = 1e9;
    for (const auto& solution : result.solutions) {
      nearest = std::min(nearest, (solution - q).norm());
      EXPECT_TRUE((solution.array() >= model.position_lower.array()).all());
      EXPECT_TRUE((solution.array() <= model.position_upper.array()).all());
    }
    EXPECT_LT(nearest, 1e-7) << "original configuration not among the " << result.solutions.size() << " solutions";
    total_solutions += static_cast<int>(result.solutions.size());
  }
  // Generic poses have several branches (up to 2 x 2 x 2 x 2-3 for q6).
  EXPECT_GT(total_solutions, 4 * 500);
}

TEST_F(InverseKinematicsTest, NearestSolutionToTheCurrentConfigurationIsChosen) {
  const Irb120InverseKinematics ik(model);
  Eigen::VectorXd q(6);
  q << 0.3, 0.2, -0.4, 0.5, 0.7, 0.1;
  const IkResult result = ik.solve(fk(q), q + Eigen::VectorXd::Constant(6, 0.01));
  ASSERT_TRUE(result.success);
  EXPECT_LT((result.q - q).norm(), 1e-9);
  // q6 appears with its 2 pi multiples inside +-400 deg.
  int q6_multiples = 0;
  for (const auto& solution : result.solutions) {
    if ((solution.head<5>() - q.head<5>()).norm() < 1e-9) ++q6_multiples;
  }
  EXPECT_EQ(q6_multiples, 3);  // 0.1, 0.1 + 2 pi, 0.1 - 2 pi all lie within 6.98 rad
}

TEST_F(InverseKinematicsTest, WristSingularityKeepsTheCurrentQ4) {
  const Irb120InverseKinematics ik(model);
  Eigen::VectorXd q(6);
  q << 0.2, 0.1, 0.2, 0.4, 0.0, 0.3;
  Eigen::VectorXd current = q;
  current(3) = 0.5;
  const IkResult result = ik.solve(fk(q), current);
  ASSERT_TRUE(result.success) << result.reason;
  EXPECT_LT(result.max_position_error, 1e-9);
  EXPECT_NEAR(result.q(3), 0.5, 1e-12);
  EXPECT_NEAR(result.q(3) + result.q(5), 0.7, 1e-9);
}

TEST_F(InverseKinematicsTest, UnreachableAndOutOfLimitPosesAreResults) {
  const Irb120InverseKinematics ik(model);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.0, 0.0, 0.3);
  const IkResult unreachable = ik.solve(far, Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(unreachable.success);
  EXPECT_NE(unreachable.reason.find("outside the reachable shell"), std::string::npos) << unreachable.reason;
  // Inside the shell but only with q3 beyond its +70 deg limit (arm folded
  // down onto itself) and q2 beyond 110 deg: wrist centre below the base.
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.translation() = Eigen::Vector3d(0.0, 0.0, -0.2);
  const IkResult limits = ik.solve(below, Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(limits.success);
  EXPECT_FALSE(limits.reason.empty());
}

TEST_F(InverseKinematicsTest, BadInputThrows) {
  const Irb120InverseKinematics ik(model);
  Eigen::Isometry3d target = fk(Eigen::VectorXd::Zero(6));
  EXPECT_THROW(ik.solve(target, Eigen::VectorXd::Zero(5)), InputError);
  Eigen::VectorXd q_nan = Eigen::VectorXd::Zero(6);
  q_nan(2) = std::nan("");
  EXPECT_THROW(ik.solve(target, q_nan), InputError);
  target.translation().x() = std::nan("");
  EXPECT_THROW(ik.solve(target, Eigen::VectorXd::Zero(6)), InputError);
  Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
  skew.linear()(0, 1) = 0.5;
  EXPECT_THROW(ik.solve(skew, Eigen::VectorXd::Zero(6)), InputError);
}

TEST_F(InverseKinematicsTest, NumericalSolverAgreesWithTheClosedForm) {
  const Irb120InverseKinematics closed(model);
  const NumericalInverseKinematics numerical(model);
  std::mt19937_64 random(77);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(random);
    const Eigen::Isometry3d target = fk(q);
    const IkResult result = numerical.solve(target, q + Eigen::VectorXd::Constant(6, 0.05));
    ASSERT_TRUE(result.success) << result.reason;
    EXPECT_LT(result.max_position_error, 1e-9);
    EXPECT_LT(result.max_orientation_error, 1e-9);
    // Every numerical solution is one of the closed form's.
    const IkResult exact = closed.solve(target, q);
    for (const auto& solution : result.solutions) {
      double nearest = 1e9;
      for (const auto& known : exact.solutions) nearest = std::min(nearest, (known - solution).norm());
      EXPECT_LT(nearest, 1e-6);
    }
  }
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.0, 0.0, 0.3);
  EXPECT_FALSE(numerical.solve(far, Eigen::VectorXd::Zero(6)).success);
}

}  // namespace
}  // namespace catchopt
