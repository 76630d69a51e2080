// Plant simulation: energy conservation, model scaling, drives, noise.
#include <gtest/gtest.h>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/plant/plant.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {
namespace {

Model frictionless() {
  ModelScaling scaling;
  scaling.viscous_friction_scale = 0.0;
  scaling.coulomb_friction_scale = 0.0;
  return scaledModel(loadUrdf(defaultRobotPath()), scaling);
}

TEST(Plant, ConservesEnergyWithoutTorqueAndFriction) {
  const Model model = frictionless();
  PlantOptions options;
  options.kp = Eigen::VectorXd::Zero(model.nq);
  options.kd = Eigen::VectorXd::Zero(model.nq);
  options.saturate = false;
  PlantSimulator plant(model, options);
  Eigen::VectorXd q(6), qd(6);
  q << 0.3, 0.2, -0.4, 0.5, 0.6, -0.2;
  qd << 0.8, -0.5, 0.6, 1.5, -1.0, 2.0;
  plant.reset(q, qd);
  const double e0 = plant.mechanicalEnergy();
  PlantCommand zero{Eigen::VectorXd::Zero(6), q, Eigen::VectorXd::Zero(6)};
  for (int k = 0; k < 100; ++k) plant.advance(zero, 4e-3);  // 0.4 s of free swinging
  EXPECT_GT((plant.q() - q).norm(), 0.1);                   // it did move
  EXPECT_NEAR(plant.mechanicalEnergy(), e0, 1e-6 * std::abs(e0) + 1e-7);
}

TEST(Plant, ViscousFrictionDissipates) {
  ModelScaling scaling;
  scaling.coulomb_friction_scale = 0.0;
  const Model model = scaledModel(loadUrdf(defaultRobotPath()), scaling);
  PlantOptions options;
  options.kp = Eigen::VectorXd::Zero(6);
  options.kd = Eigen::VectorXd::Zero(6);
  options.saturate = false;
  PlantSimulator plant(model, options);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), qd = Eigen::VectorXd::Constant(6, 1.0);
  plant.reset(q, qd);
  const double e0 = plant.mechanicalEnergy();
  PlantCommand zero{Eigen::VectorXd::Zero(6), q, Eigen::VectorXd::Zero(6)};
  plant.advance(zero, 0.1);
  EXPECT_LT(plant.mechanicalEnergy(), e0 - 1e-3);
}

TEST(Plant, GravityFeedForwardHoldsTheArm) {
  const Model model = loadUrdf(defaultRobotPath());
  Data data(model);
  Eigen::VectorXd q(6);
  q << 0.1, 0.5, -0.3, 0.2, 0.7, 0.0;
  computeGravity(model, data, q);
  PlantOptions options;
  options.kp = Eigen::VectorXd::Zero(6);
  options.kd = Eigen::VectorXd::Zero(6);
  PlantSimulator plant(model, options);
  plant.reset(q, Eigen::VectorXd::Zero(6));
  plant.advance({data.g, q, Eigen::VectorXd::Zero(6)}, 0.2);
  EXPECT_LT((plant.q() - q).norm(), 1e-9);
  // Without it the arm falls (friction removed: Coulomb friction would hold
  // the joints whose gravity torque is below Fs).
  PlantSimulator free_plant(frictionless(), options);
  free_plant.reset(q, Eigen::VectorXd::Zero(6));
  free_plant.advance({Eigen::VectorXd::Zero(6), q, Eigen::VectorXd::Zero(6)}, 0.2);
  EXPECT_GT((free_plant.q() - q).norm(), 1e-2);
}

TEST(Plant, CoulombFrictionStopsAJointWithoutReversingIt) {
  ModelScaling scaling;
  scaling.viscous_friction_scale = 0.0;
  const Model model = scaledModel(loadUrdf(defaultRobotPath()), scaling);
  Data data(model);
  PlantOptions options;
  options.kp = Eigen::VectorXd::Zero(6);
  options.kd = Eigen::VectorXd::Zero(6);
  PlantSimulator plant(model, options);
  Eigen::VectorXd q(6), qd = Eigen::VectorXd::Zero(6);
  q << 0.0, 0.3, 0.2, 0.0, 0.4, 0.0;
  qd[5] = 0.5;  // the wrist spins; gravity is compensated
  computeGravity(model, data, q);
  plant.reset(q, qd);
  double previous = qd[5];
  for (int k = 0; k < 50; ++k) {
    plant.advance({data.g, q, Eigen::VectorXd::Zero(6)}, 1e-3);
    EXPECT_GE(plant.qd()[5], 0.0);       // never reversed
    EXPECT_LE(plant.qd()[5], previous);  // only slowed down
    previous = plant.qd()[5];
    computeGravity(model, data, plant.q());
  }
  EXPECT_EQ(plant.qd()[5], 0.0);  // Fs / M_66 stops it within milliseconds
}

TEST(Plant, ScaledModelScalesMassesAndRefusesBadScales) {
  const Model model = loadUrdf(defaultRobotPath());
  ModelScaling scaling;
  scaling.mass_scale = 1.5;
  scaling.viscous_friction_scale = 2.0;
  const Model scaled = scaledModel(model, scaling);
  EXPECT_NEAR(scaled.movingMass(), 1.5 * model.movingMass(), 1e-12);
  EXPECT_TRUE(scaled.viscous_friction.isApprox(2.0 * model.viscous_friction));
  scaling.mass_scale = 0.0;
  EXPECT_THROW(scaledModel(model, scaling), InputError);
}

TEST(Plant, DrivesSaturateAndPdActs) {
  const Model model = loadUrdf(defaultRobotPath());
  const Eigen::VectorXd kp = Eigen::VectorXd::Constant(6, 100.0), kd = Eigen::VectorXd::Constant(6, 10.0);
  PlantCommand command{Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, 0.01), Eigen::VectorXd::Zero(6)};
  Eigen::VectorXd tau(6);
  drivesTorque(model, kp, kd, true, command, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), tau);
  EXPECT_TRUE(tau.isApprox(Eigen::VectorXd::Constant(6, 1.0)));
  command.tau_ff = Eigen::VectorXd::Constant(6, 1e4);
  drivesTorque(model, kp, kd, true, command, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), tau);
  EXPECT_TRUE(tau.isApprox(model.effort_limit));
}

TEST(Plant, NoiseIsSeededAndAbsentByDefault) {
  const Model model = loadUrdf(defaultRobotPath());
  PlantOptions options;
  PlantSimulator clean(model, options);
  Eigen::VectorXd q, qd;
  clean.measure(q, qd);
  EXPECT_EQ(q, clean.q());
  options.position_noise_std = 1e-3;
  options.seed = 3;
  PlantSimulator a(model, options), b(model, options);
  Eigen::VectorXd qa, qda, qb, qdb;
  a.measure(qa, qda);
  b.measure(qb, qdb);
  EXPECT_EQ(qa, qb);
  EXPECT_GT(qa.norm(), 0.0);
  EXPECT_LT(qa.cwiseAbs().maxCoeff(), 6e-3);
  options.integration_step = -1.0;
  EXPECT_THROW(PlantSimulator(model, options), InputError);
}

}  // namespace
}  // namespace catchopt
