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

TEST(Plant, LinkMassScaleScalesOneLinksMassAndInertiaOnly) {
  const Model model = loadUrdf(defaultRobotPath());
  ModelScaling scaling;
  scaling.link_mass_scale = Eigen::VectorXd::Ones(6);
  scaling.link_mass_scale[1] = 1.1;  // link 2
  const Model scaled = scaledModel(model, scaling);
  for (std::size_t body = 1; body < model.inertias.size(); ++body) {
    const double factor = body == 2 ? 1.1 : 1.0;
    EXPECT_DOUBLE_EQ(scaled.inertias[body].mass, factor * model.inertias[body].mass) << body;
    EXPECT_TRUE(scaled.inertias[body].inertia.isApprox(factor * model.inertias[body].inertia)) << body;
  }
  // A heavier link 2 needs more holding torque at joint 2 (arm stretched out).
  Data data(model), scaled_data(scaled);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = 0.8;
  computeGravity(model, data, q);
  computeGravity(scaled, scaled_data, q);
  EXPECT_GT(std::abs(scaled_data.g[1]), std::abs(data.g[1]) * (1.0 + 1e-3));
  // All ones is the model itself, bit for bit.
  scaling.link_mass_scale = Eigen::VectorXd::Ones(6);
  const Model same = scaledModel(model, scaling);
  for (std::size_t body = 1; body < model.inertias.size(); ++body) EXPECT_EQ(same.inertias[body].mass, model.inertias[body].mass);
  scaling.link_mass_scale = Eigen::VectorXd::Ones(5);
  EXPECT_THROW(scaledModel(model, scaling), InputError);
  scaling.link_mass_scale = Eigen::VectorXd::Ones(6);
  scaling.link_mass_scale[3] = 0.0;
  std::string error;
  EXPECT_FALSE(scaling.IsValid(&error));
  EXPECT_NE(error.find("link_mass_scale"), std::string::npos) << error;
}

TEST(Plant, TorqueLimitScaleClipsTheDrivesButNotTheEnergyNormalisation) {
  const Model model = loadUrdf(defaultRobotPath());
  PlantOptions options;
  options.torque_limit_scale = Eigen::VectorXd::Constant(6, 0.5);
  PlantSimulator plant(model, options);
  EXPECT_TRUE(plant.torqueLimit().isApprox(0.5 * model.effort_limit));
  plant.reset(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  // A command far beyond every limit: each drive clips at half its limit in
  // every stage, so E = sum_j (0.5 tau_max,j / tau_max,j)^2 t = 1.5 t.
  const PlantCommand command{Eigen::VectorXd::Constant(6, 1e6), Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
  plant.advance(command, 0.01);
  EXPECT_TRUE(plant.lastAppliedTorque().isApprox(0.5 * model.effort_limit));
  EXPECT_NEAR(plant.normalizedEnergy(), 6 * 0.25 * 0.01, 1e-12);
  PlantOptions bad;
  bad.torque_limit_scale = Eigen::VectorXd::Constant(6, -1.0);
  EXPECT_FALSE(bad.IsValid(nullptr));
  bad.torque_limit_scale = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(PlantSimulator(model, bad), InputError);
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
