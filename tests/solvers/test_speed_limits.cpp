// Joint speed limits on the whole motion, through the backends: every
// time-optimal result over random IRB 120 paths keeps every joint within its
// URDF speed limit on a dense resampling of the motion (b linear in s on each
// interval, the path evaluated between the grid points); a b_init above the
// speed limit is an infeasible result from every backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace catchopt {
namespace {

// max_j max_s (|q'_j(s)| sqrt(b(s)) - v_j) / v_j over `samples` points per
// interval, from the path itself (not from the data the problem was built on).
double denseSpeedExcess(const GeometricPath& path, const PathParameterData& data, const Eigen::VectorXd& velocity_limit,
                        const Eigen::VectorXd& b, int samples, double* peak_ratio) {
  const int nq = path.dof();
  Eigen::VectorXd q(nq), dq(nq), ddq(nq);
  double worst = -1.0;
  for (int i = 0; i < data.numIntervals(); ++i) {
    for (int k = 0; k <= samples; ++k) {
      const double f = static_cast<double>(k) / samples;
      path.evaluate(std::min(data.gridPoint(i) + f * data.ds, 1.0), q, dq, ddq);
      const double speed = std::sqrt(std::max((1.0 - f) * b[i] + f * b[i + 1], 0.0));
      worst = std::max(worst, ((dq.cwiseAbs() * speed).array() / velocity_limit.array() - 1.0).maxCoeff());
    }
  }
  *peak_ratio = worst + 1.0;
  return worst;
}

CubicPath randomPath(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2), factor(0.2, 1.8);
  Eigen::VectorXd q0(6), q1(6), t0(6), t1(6);
  for (int j = 0; j < 6; ++j) {
    q0[j] = 0.5 * u(rng);
    q1[j] = u(rng);
    t0[j] = factor(rng) * (q1[j] - q0[j]) + 0.3 * u(rng);
    t1[j] = factor(rng) * (q1[j] - q0[j]) + 0.3 * u(rng);
  }
  return CubicPath(q0, q1, t0, t1);
}

TEST(SpeedLimits, HoldOnADenseResamplingOfEveryTimeOptimalResult) {
  testing::Irb120Reference robot;
  std::mt19937 rng(14);
  int checked = 0, speed_limited = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const CubicPath path = randomPath(rng);
    for (int N : {8, 20, 50}) {
      PathParameterSettings settings;
      settings.num_points = N;
      settings.velocity_limits = true;
      settings.objective = PathObjective::kTime;
      // One direct solve: the Coulomb model (viscous friction needs the
      // sequential convex steps; test_viscous_friction.cpp).
      settings.friction = Friction::kCoulomb;
      const PathParameterData data = buildPathParameterData(robot.model, robot.data, path, settings);
      const auto problem = makePathParameterProblem(data, settings.objectiveSpec());
      for (const std::string backend : {"reachability", "ipopt", "ipm"}) {
        const auto solver = makeSolver(backend);
        SolveResult result = solver->solve(*problem);
        const PathVerification verification = verifyAndDowngrade(*problem, result);
        const std::string label = backend + " trial " + std::to_string(trial) + " N " + std::to_string(N);
        ASSERT_EQ(result.status, SolveStatus::kOptimal) << label << ": " << result.message;
        EXPECT_LE(verification.max_velocity_violation_dense, 1e-6) << label;
        Eigen::VectorXd a, b;
        problem->unpack(result.x, a, b);
        double peak = 0.0;
        EXPECT_LE(denseSpeedExcess(path, data, robot.model.velocity_limit, b, 60, &peak), 1e-6) << label;
        if (peak > 0.98) ++speed_limited;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 54);
  // The limits must matter: most time-optimal motions ride on a speed limit.
  EXPECT_GT(speed_limited, checked / 2);
}

TEST(SpeedLimits, BInitAboveTheSpeedLimitIsInfeasibleForEveryBackend) {
  testing::Irb120Reference robot;
  PathParameterSettings settings;
  settings.num_points = 12;
  settings.b_init = 1e4;
  settings.velocity_limits = true;
  settings.t_catch = 2.0;
  const PathParameterData data = buildPathParameterData(robot.model, robot.data, robot.path(0.5), settings);
  for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy}) {
    const auto problem = makePathParameterProblem(data, {objective});
    ASSERT_FALSE(problem->knownInfeasibility().empty());
    for (const std::string& backend : backendsAccepting(*problem)) {
      const auto solver = makeSolver(backend);
      const SolveResult result = solver->solve(*problem);
      EXPECT_EQ(result.status, SolveStatus::kInfeasible) << backend << ": " << result.message;
      EXPECT_NE(result.message.find("b_init = 10000"), std::string::npos) << backend << ": " << result.message;
      EXPECT_NE(result.message.find("velocity limit of joint"), std::string::npos) << backend;
      // A session (the online loop's path) answers the same.
      const auto session = solver->prepare(*problem);
      EXPECT_EQ(session->solve().status, SolveStatus::kInfeasible) << backend;
    }
  }
}

}  // namespace
}  // namespace catchopt
