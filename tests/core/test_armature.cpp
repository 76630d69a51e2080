// Rotor (armature) inertia: the identities it must satisfy in every dynamics
// routine, and an independent Newton-Euler implementation of the planar
// example arm (robots/planar3) written here from first principles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/core/robot_description.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

const Eigen::Vector3d kArmature(0.05, 0.032, 0.0125);  // kg m^2, robots/planar3/planar3.yaml

RobotDescription planar3(bool with_armature) {
  RobotDescription robot;
  robot.name = "planar3";
  robot.urdf_path = std::string(CATCHOPT_SOURCE_DIR) + "/robots/planar3/planar3.urdf";
  if (with_armature) robot.armature = Eigen::VectorXd(kArmature);
  return robot;
}

// --- The independent implementation -----------------------------------------
// planar3 moves in the x-z plane, every joint about +y. With theta_i =
// q_1 + ... + q_i, link i points along u(theta_i) = (cos, -sin) in (x, z)
// (a rotation by theta about +y takes x to (cos theta, 0, -sin theta)).
// Forward pass: joint and centre-of-mass accelerations; backward pass: the
// force and the y moment each link passes to its parent (Craig, "Introduction
// to Robotics", 3rd ed., sec. 6.5, specialised to the plane); the rotor adds
// armature_i * qdd_i to joint i's torque.
struct PlanarLink {
  double length, com, mass, inertia_y;
};
constexpr PlanarLink kLinks[3] = {{0.4, 0.2, 3.0, 0.040625}, {0.3, 0.15, 2.0, 0.0154167}, {0.2, 0.1, 1.0, 0.00354167}};

double crossY(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {  // (a x b)_y for a = (a_x, 0, a_z)
  return a.y() * b.x() - a.x() * b.y();
}

Eigen::Vector3d planarNewtonEuler(const Eigen::Vector3d& q, const Eigen::Vector3d& qd, const Eigen::Vector3d& qdd,
                                  const Eigen::Vector3d& armature, double gravity) {
  Eigen::Vector2d joint_acceleration(0.0, gravity);  // the base accelerates up by g (fictitious)
  double theta = 0.0, omega = 0.0, alpha = 0.0;
  Eigen::Vector2d along[3], com_acceleration[3];
  double alphas[3];
  for (int i = 0; i < 3; ++i) {
    theta += q[i];
    omega += qd[i];
    alpha += qdd[i];
    const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
    const Eigen::Vector2d du(-std::sin(theta), -std::cos(theta));
    const Eigen::Vector2d rate = alpha * du - omega * omega * u;  // d2/dt2 of u per unit length
    along[i] = u;
    alphas[i] = alpha;
    com_acceleration[i] = joint_acceleration + kLinks[i].com * rate;
    joint_acceleration += kLinks[i].length * rate;
  }
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // exerted by link i on link i + 1
  double moment = 0.0;
  Eigen::Vector3d tau;
  for (int i = 2; i >= 0; --i) {
    const Eigen::Vector2d inertial_force = kLinks[i].mass * com_acceleration[i];
    moment = kLinks[i].inertia_y * alphas[i] + crossY(kLinks[i].com * along[i], inertial_force) + moment +
             crossY(kLinks[i].length * along[i], force);
    force = inertial_force + force;
    tau[i] = moment + armature[i] * qdd[i];
  }
  return tau;
}

class ArmatureTest : public ::testing::Test {
 protected:
  ArmatureTest() : bare(planar3(false).loadModel()), geared(planar3(true).loadModel()), bare_data(bare), data(geared) {}
  Model bare, geared;
  Data bare_data, data;
  std::mt19937 rng{20240515};
};

TEST_F(ArmatureTest, RobotDescriptionAppliesItToTheModel) {
  EXPECT_TRUE(bare.armature.isZero());
  EXPECT_EQ(geared.armature, Eigen::VectorXd(kArmature));
}

TEST_F(ArmatureTest, MassMatrixGainsExactlyDiagArmature) {
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(geared, rng);
    crba(bare, bare_data, q);
    crba(geared, data, q);
    const Eigen::MatrixXd difference = data.M - bare_data.M;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i == j) {
          EXPECT_NEAR(difference(i, j), kArmature[i], 1e-15);
        } else {
          EXPECT_EQ(difference(i, j), 0.0);
        }
      }
    }
  }
}

TEST_F(ArmatureTest, RneaAccelerationPartIsTheMassMatrix) {
  for (int trial = 0; trial < 20; ++trial) {
    const test::RandomState state = test::randomState(geared, rng, 3.0, 20.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
    rnea(geared, data, state.q, zero, state.qdd);
    const Eigen::VectorXd with_acceleration = data.tau;
    rnea(geared, data, state.q, zero, zero);
    const Eigen::VectorXd gravity_only = data.tau;
    crba(geared, data, state.q);
    EXPECT_LT((with_acceleration - gravity_only - data.M * state.qdd).norm(), 1e-12);
  }
}

// tau = d/dt(M qd) - dT/dq + dV/dq (Lagrange) with dM/dt and dT/dq by
// central differences of crba and kineticEnergy: RNEA, CRBA and the
// Coriolis matrix describe one system, the rotor included.
TEST_F(ArmatureTest, RneaMatchesLagrangeByFiniteDifferences) {
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const test::RandomState state = test::randomState(geared, rng, 3.0, 20.0);
    crba(geared, data, state.q + h * state.qd);
    const Eigen::MatrixXd M_plus = data.M;
    crba(geared, data, state.q - h * state.qd);
    const Eigen::MatrixXd M_dot = (M_plus - data.M) / (2.0 * h);
    Eigen::VectorXd dT_dq(3);
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd step = Eigen::VectorXd::Zero(3);
      step[k] = h;
      dT_dq[k] = (kineticEnergy(geared, data, state.q + step, state.qd) -
                  kineticEnergy(geared, data, state.q - step, state.qd)) / (2.0 * h);
    }
    computeGravity(geared, data, state.q);
    const Eigen::VectorXd gravity = data.g;
    crba(geared, data, state.q);
    const Eigen::VectorXd lagrange = data.M * state.qdd + M_dot * state.qd - dT_dq + gravity;
    rnea(geared, data, state.q, state.qd, state.qdd);
    EXPECT_LT((data.tau - lagrange).norm(), 1e-7 * (1.0 + lagrange.norm()));
    // And C qd = rnea(q, qd, 0) - G with dM/dt = C + C^T.
    computeCoriolisMatrix(geared, data, state.q, state.qd);
    EXPECT_LT((M_dot - data.C - data.C.transpose()).norm(), 1e-7);
    const Eigen::VectorXd coriolis = data.C * state.qd;
    rnea(geared, data, state.q, state.qd, Eigen::VectorXd::Zero(3));
    EXPECT_LT((data.tau - gravity - coriolis).norm(), 1e-12);
  }
}

TEST_F(ArmatureTest, AgreesWithAnIndependentPlanarNewtonEuler) {
  for (int trial = 0; trial < 50; ++trial) {
    const test::RandomState state = test::randomState(geared, rng, 4.0, 30.0);
    rnea(geared, data, state.q, state.qd, state.qdd);
    const Eigen::Vector3d independent = planarNewtonEuler(state.q, state.qd, state.qdd, kArmature, 9.81);
    // The URDF's inertias are written to 6 digits, the same numbers as kLinks.
    EXPECT_LT((data.tau - independent).norm(), 1e-10) << data.tau.transpose() << " vs " << independent.transpose();
    rnea(bare, bare_data, state.q, state.qd, state.qdd);
    const Eigen::Vector3d without = planarNewtonEuler(state.q, state.qd, state.qdd, Eigen::Vector3d::Zero(), 9.81);
    EXPECT_LT((bare_data.tau - without).norm(), 1e-10);
  }
}

TEST_F(ArmatureTest, ForwardDynamicsInvertsRneaWithArmature) {
  const test::RandomState state = test::randomState(geared, rng, 3.0, 20.0);
  rnea(geared, data, state.q, state.qd, state.qdd);
  const Eigen::VectorXd tau = data.tau;
  forwardDynamics(geared, data, state.q, state.qd, tau);
  EXPECT_LT((data.qdd - state.qdd).norm(), 1e-10);
}

TEST_F(ArmatureTest, PathCoefficientMIncludesArmature) {
  const CubicPath path(Eigen::Vector3d(0.3, -0.5, 0.2), Eigen::Vector3d(-0.6, 0.8, 0.9),
                       Eigen::Vector3d(-0.45, 0.65, 0.35), Eigen::Vector3d(-1.35, 1.95, 1.05));
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(7, 0.0, 1.0);
  PathDynamicsCoefficients with, without;
  computePathDynamics(geared, data, path, s, with);
  computePathDynamics(bare, bare_data, path, s, without);
  for (int k = 0; k < s.size(); ++k) {
    crba(geared, data, with.q.col(k));
    EXPECT_LT((with.m.col(k) - data.M * with.dq.col(k)).norm(), 1e-12);  // m = M q'
    EXPECT_LT((with.m.col(k) - without.m.col(k) - kArmature.cwiseProduct(Eigen::Vector3d(with.dq.col(k)))).norm(),
              1e-12);
    // The rotor adds armature q'' to c, nothing to g.
    EXPECT_LT((with.c.col(k) - without.c.col(k) - kArmature.cwiseProduct(Eigen::Vector3d(with.ddq.col(k)))).norm(),
              1e-12);
    EXPECT_LT((with.g.col(k) - without.g.col(k)).norm(), 1e-12);
  }
}

TEST(ArmatureDescription, WrongCountAndBadValuesAreRefusedNamingTheKey) {
  RobotDescription robot = planar3(false);
  robot.armature = Eigen::VectorXd::Constant(2, 0.01);
  try {
    (void)robot.loadModel();
    ADD_FAILURE() << "a 2-entry armature on a 3-joint robot was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "robot 'planar3': armature has 2 entries, its URDF 3 joints");
  }
  for (double bad : {-0.01, std::nan("")}) {
    robot.armature = Eigen::Vector3d(0.01, bad, 0.01);
    try {
      (void)robot.loadModel();
      ADD_FAILURE() << "armature " << bad << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("armature"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace catchopt
