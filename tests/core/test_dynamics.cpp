// Identities between the dynamics algorithms, checked on the IRB 120 at
// random states in its joint limits (Pinocchio's unittest/rnea.cpp style).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace catchopt {
namespace {

constexpr int kSamples = 50;

/// The IRB 120 and a workspace for it, fresh for each test.
class Dynamics : public ::testing::Test {
 protected:
  const Model& model = test::irb120();
  Data data{model};
};

TEST_F(Dynamics, RneaAtRestIsGravity) {
  std::mt19937 rng(1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq);
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    rnea(model, data, q, zero, zero);
    computeGravity(model, data, q);
    EXPECT_LT((data.tau - data.g).norm(), 1e-12);
  }
  // At q = 0 the arm is upright: joint 2 carries the forearm's and wrist's
  // overhang (positive x), joint 1 (vertical axis) no gravity torque.
  computeGravity(model, data, zero);
  EXPECT_NEAR(data.g[0], 0.0, 1e-12);
  EXPECT_GT(std::abs(data.g[1]), 1.0);
}

TEST_F(Dynamics, GravityEnvelopeMatchesTheReferenceFigures) {
  // irb120.md [DER]: max |g| over the joint ranges without payload is
  // 23.48 Nm (J2), 6.47 Nm (J3), 0.09 Nm (J4), 0.08 Nm (J5); J1 and J6 carry none.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq), envelope = Eigen::VectorXd::Zero(model.nq);
  const auto at = [&](int joint, int k, int n) {
    return model.position_lower[joint] + (model.position_upper[joint] - model.position_lower[joint]) * k / n;
  };
  for (int a = 0; a <= 40; ++a) {
    for (int b = 0; b <= 40; ++b) {
      for (int c = 0; c <= 8; ++c) {
        for (double q4 : {0.0, M_PI / 2}) {
          q << 0.3, at(1, a, 40), at(2, b, 40), q4, at(4, c, 8), 0.0;
          computeGravity(model, data, q);
          envelope = envelope.cwiseMax(data.g.cwiseAbs());
        }
      }
    }
  }
  EXPECT_LT(envelope[0], 1e-12);
  EXPECT_NEAR(envelope[1], 23.48, 0.05);
  EXPECT_NEAR(envelope[2], 6.47, 0.03);
  EXPECT_NEAR(envelope[3], 0.09, 0.01);
  EXPECT_NEAR(envelope[4], 0.08, 0.01);
}

TEST_F(Dynamics, RneaEqualsMassMatrixCoriolisGravity) {
  std::mt19937 rng(2);
  for (int k = 0; k < kSamples; ++k) {
    const auto [q, qd, qdd] = test::randomState(model, rng, 3.0, 20.0);
    crba(model, data, q);
    computeCoriolisMatrix(model, data, q, qd);
    computeGravity(model, data, q);
    const Eigen::VectorXd expected = data.M * qdd + data.C * qd + data.g;
    rnea(model, data, q, qd, qdd);
    EXPECT_LT((data.tau - expected).norm(), 1e-10 * (1.0 + expected.norm()));
  }
}

TEST_F(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(3);
  for (int k = 0; k < kSamples; ++k) {
    crba(model, data, test::randomConfiguration(model, rng));
    EXPECT_LT((data.M - data.M.transpose()).norm(), 1e-14);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(data.M);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_F(Dynamics, MassMatrixColumnsAreRneaWithoutGravity) {
  // An independent route to M: column j = ID(q, 0, e_j) without gravity.
  std::mt19937 rng(4);
  const Eigen::VectorXd q = test::randomConfiguration(model, rng);
  crba(model, data, q);
  const Eigen::MatrixXd M = data.M;
  for (int j = 0; j < model.nq; ++j) {
    rneaNoGravity(model, data, q, Eigen::VectorXd::Zero(model.nq), Eigen::VectorXd::Unit(model.nq, j));
    EXPECT_LT((data.tau - M.col(j)).norm(), 1e-12);
  }
}

TEST_F(Dynamics, MassMatrixDerivativeIsCoriolisPlusTranspose) {
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    const Eigen::VectorXd qd = test::randomVector(model.nq, 3.0, rng);
    crba(model, data, q + h * qd);
    const Eigen::MatrixXd plus = data.M;
    crba(model, data, q - h * qd);
    const Eigen::MatrixXd dM = (plus - data.M) / (2.0 * h);
    computeCoriolisMatrix(model, data, q, qd);
    EXPECT_LT((dM - data.C - data.C.transpose()).norm(), 1e-7 * (1.0 + dM.norm()));
  }
}

TEST_F(Dynamics, GravityIsGradientOfPotentialEnergy) {
  std::mt19937 rng(6);
  const double h = 1e-6;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::VectorXd q = test::randomConfiguration(model, rng);
    Eigen::VectorXd gradient(model.nq);
    for (int j = 0; j < model.nq; ++j) {
      const Eigen::VectorXd step = h * Eigen::VectorXd::Unit(model.nq, j);
      gradient[j] = (potentialEnergy(model, data, q + step) - potentialEnergy(model, data, q - step)) / (2.0 * h);
    }
    computeGravity(model, data, q);
    EXPECT_LT((gradient - data.g).norm(), 1e-7);
  }
}

TEST_F(Dynamics, ForwardDynamicsInvertsRnea) {
  std::mt19937 rng(7);
  for (int k = 0; k < kSamples; ++k) {
    const auto [q, qd, qdd] = test::randomState(model, rng, 3.0, 20.0);
    rnea(model, data, q, qd, qdd);
    const Eigen::VectorXd tau = data.tau;
    forwardDynamics(model, data, q, qd, tau);
    EXPECT_LT((data.qdd - qdd).norm(), 1e-8 * (1.0 + qdd.norm()));
  }
}

TEST_F(Dynamics, ArmatureAddsToTheDiagonalAndToRnea) {
  Model with_armature = test::irb120();
  with_armature.armature = Eigen::VectorXd::LinSpaced(model.nq, 0.1, 0.6);
  Data armature_data(with_armature);
  std::mt19937 rng(8);
  const auto [q, qd, qdd] = test::randomState(model, rng, 2.0, 10.0);
  crba(model, data, q);
  crba(with_armature, armature_data, q);
  EXPECT_LT((armature_data.M - data.M - Eigen::MatrixXd(with_armature.armature.asDiagonal())).norm(), 1e-14);
  rnea(model, data, q, qd, qdd);
  rnea(with_armature, armature_data, q, qd, qdd);
  EXPECT_LT((armature_data.tau - data.tau - with_armature.armature.cwiseProduct(qdd)).norm(), 1e-12);
}

TEST_F(Dynamics, FrictionIsViscousPlusCoulombWithZeroSign) {
  Eigen::VectorXd qd(6);
  qd << 1.0, -2.0, 0.0, 0.5, -0.1, 0.0;
  computeFriction(model, data, qd);
  for (int i = 0; i < 6; ++i) {
    const double sign = qd[i] > 0 ? 1.0 : (qd[i] < 0 ? -1.0 : 0.0);
    EXPECT_DOUBLE_EQ(data.friction[i], model.viscous_friction[i] * qd[i] + model.coulomb_friction[i] * sign);
  }
  EXPECT_EQ(data.friction[2], 0.0);
}

TEST_F(Dynamics, KineticEnergyMatchesBodySum) {
  // 1/2 qd^T M qd against the sum over bodies of 1/2 m |v_c|^2 + 1/2 w^T I w,
  // with body velocities from the Jacobians.
  std::mt19937 rng(9);
  const Eigen::VectorXd q = test::randomConfiguration(model, rng);
  const Eigen::VectorXd qd = test::randomVector(model.nq, 2.0, rng);
  double expected = 0.0;
  Eigen::MatrixXd J(6, model.nq);
  for (int link = 1; link <= model.nq; ++link) {
    computeJacobian(model, data, q, link, J);
    const Eigen::Isometry3d& pose = linkPlacement(data, link);
    const Eigen::Vector3d w = J.bottomRows<3>() * qd;
    const Eigen::Vector3d r = pose.linear() * model.inertias[static_cast<std::size_t>(link)].com;
    const Eigen::Vector3d vc = J.topRows<3>() * qd + w.cross(r);
    const Eigen::Matrix3d I =
        pose.linear() * model.inertias[static_cast<std::size_t>(link)].inertia * pose.linear().transpose();
    expected += 0.5 * model.inertias[static_cast<std::size_t>(link)].mass * vc.squaredNorm() + 0.5 * w.dot(I * w);
  }
  EXPECT_NEAR(kineticEnergy(model, data, q, qd), expected, 1e-12 * (1.0 + expected));
}

// State derivative of the frictionless arm under zero torque.
void derivative(const Model& model, Data& data, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
  const int n = model.nq;
  forwardDynamics(model, data, x.head(n), x.tail(n), Eigen::VectorXd::Zero(n));
  dx.head(n) = x.tail(n);
  dx.tail(n) = data.qdd;
}

TEST_F(Dynamics, ZeroTorqueMotionConservesEnergy) {
  std::mt19937 rng(10);
  const int n = model.nq;
  Eigen::VectorXd x(2 * n);
  x.head(n) = test::randomConfiguration(model, rng);
  x.tail(n) = test::randomVector(n, 1.0, rng);
  const auto energy = [&](const Eigen::VectorXd& state) {
    return kineticEnergy(model, data, state.head(n), state.tail(n)) + potentialEnergy(model, data, state.head(n));
  };
  const double initial = energy(x);
  const double dt = 1e-3;  // RK4 at 1 kHz for 1 s
  Eigen::VectorXd k1(2 * n), k2(2 * n), k3(2 * n), k4(2 * n);
  double drift = 0.0;
  for (int step = 0; step < 1000; ++step) {
    derivative(model, data, x, k1);
    derivative(model, data, x + 0.5 * dt * k1, k2);
    derivative(model, data, x + 0.5 * dt * k2, k3);
    derivative(model, data, x + dt * k3, k4);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    drift = std::max(drift, std::abs(energy(x) - initial));
  }
  // The motion is not trivial: the arm has fallen and sped up.
  EXPECT_GT(x.tail(n).norm(), 1.0);
  EXPECT_LT(drift / std::abs(initial), 1e-6) << "initial energy " << initial;
}

TEST_F(Dynamics, WrongSizesAreRefused) {
  const Eigen::VectorXd good = Eigen::VectorXd::Zero(6), bad = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(rnea(model, data, bad, good, good), std::invalid_argument);
  EXPECT_THROW(rnea(model, data, good, good, bad), std::invalid_argument);
  EXPECT_THROW(crba(model, data, bad), std::invalid_argument);
  EXPECT_THROW(computeCoriolisMatrix(model, data, good, bad), std::invalid_argument);
  EXPECT_THROW(forwardDynamics(model, data, good, good, bad), std::invalid_argument);
  Eigen::MatrixXd J(6, 5);
  EXPECT_THROW(computeJacobian(model, data, good, 6, J), std::invalid_argument);
  Eigen::MatrixXd J6(6, 6);
  EXPECT_THROW(computeJacobian(model, data, good, 7, J6), std::invalid_argument);
}

}  // namespace
}  // namespace catchopt
