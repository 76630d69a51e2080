// The safe discretization (constraint/joint_torque.hpp): torque limits that
// hold on the whole motion as the problem interpolates it (b linear in s,
// a_i constant), against the report's midpoint collocation, which does not.
//
// Every torque check here recomputes tau(s) = m(s) a_i + c(s) b(s) + g(s)
// from the path with computePathDynamics on a grid much denser than the
// data's own dense samples, so it does not rest on the verifier's numbers.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/test_support/report_problem.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/problems/constraint/joint_torque.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt::testing {
namespace {

/// The safe scheme's promise, relative to the limit (the 1e-6),
/// plus the backends' own feasibility tolerance on the rows.
constexpr double kDenseTolerance = 1e-6;
/// Points per interval of the independent resampling.
constexpr int kCheckSamples = 60;

// The reference scenario under the report's problem: the torque limits alone
// (no speed limits, Coulomb friction only, no armature), so that the two
// schemes differ only in where the torque rows sit.
struct Reference {
  experiments::Scenario scenario = loadReportProblemScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  Model model = loadUrdf(scenario.robot_path);
  Data data{model};
  std::unique_ptr<GeometricPath> path = experiments::makeScenarioPath(scenario);
};

Reference& reference() {
  static Reference instance;
  return instance;
}

/// max over joints and a resampling of kCheckSamples points per interval of
/// the relative torque excess of (a, b), b linear in s on each interval.
double denseTorqueExcess(const Model& model, Data& data, const GeometricPath& path, const PathParameterData& d,
                         const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const int K = d.numIntervals();
  Eigen::VectorXd s(K * kCheckSamples + 1);
  for (int p = 0; p < s.size(); ++p) s[p] = std::min(d.s_begin + p * d.ds / kCheckSamples, 1.0);
  PathDynamicsCoefficients coefficients;
  computePathDynamics(model, data, path, s, coefficients);
  double worst = 0.0;
  for (int i = 0; i < K; ++i) {
    for (int k = 0; k <= kCheckSamples; ++k) {
      const int p = i * kCheckSamples + k;
      const double b_s = b[i] + (b[i + 1] - b[i]) * k / kCheckSamples;
      for (int j = 0; j < d.numJoints(); ++j) {
        const double tau = coefficients.m(j, p) * a[i] + coefficients.c(j, p) * b_s + coefficients.g(j, p);
        const double scale = std::max(std::abs(d.tau_min[j]), std::abs(d.tau_max[j]));
        worst = std::max(worst, boundViolation(tau, d.tau_min[j], d.tau_max[j]) / scale);
      }
    }
  }
  return worst;
}

struct Solved {
  SolveResult result;
  PathVerification verification;
  Eigen::VectorXd a, b;
};

Solved solve(const PathParameterData& data, PathObjective objective, const std::string& backend) {
  const auto problem = makePathParameterProblem(data, {objective});
  Solved out;
  out.result = makeSolver(backend)->solve(*problem);
  out.verification = verifyAndDowngrade(*problem, out.result);
  if (out.result.hasSolution()) problem->unpack(out.result.x, out.a, out.b);
  return out;
}

PathParameterSettings referenceSettings(int N, PathObjective objective, Discretization scheme, bool holding) {
  Reference& ref = reference();
  PathParameterSettings settings = ref.scenario.settings;
  settings.num_points = N;
  settings.objective = objective;
  settings.discretization = scheme;
  if (objective == PathObjective::kTime) settings.t_catch.reset();
  if (holding) {
    settings.tau_max = *ref.scenario.robot.holding_torque_limits;
    settings.tau_min = -settings.tau_max;
  }
  return settings;
}

struct Case {
  PathObjective objective;
  std::string backend;
  int N;
  bool holding;
};

class SafeReference : public ::testing::TestWithParam<Case> {};

TEST_P(SafeReference, HoldsTorqueLimitsOnADenseResampling) {
  const Case c = GetParam();
  Reference& ref = reference();
  const PathParameterData data = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(c.N, c.objective, Discretization::kSafe, c.holding));
  const Solved safe = solve(data, c.objective, c.backend);
  ASSERT_EQ(safe.result.status, SolveStatus::kOptimal) << safe.result.message;
  EXPECT_LE(safe.verification.max_torque_violation_dense, kDenseTolerance);
  EXPECT_LE(denseTorqueExcess(ref.model, ref.data, *ref.path, data, safe.a, safe.b), kDenseTolerance);

  // The price: never better than the midpoint optimum (the torque at the
  // midpoint is tau(s_{i+1/2}) of the interpolated motion, so the safe rows
  // imply the midpoint rows), and within a few per cent of it from N = 15.
  const PathParameterData midpoint = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(c.N, c.objective, Discretization::kMidpoint, c.holding));
  const Solved collocated = solve(midpoint, c.objective, c.backend);
  ASSERT_EQ(collocated.result.status, SolveStatus::kOptimal) << collocated.result.message;
  const double f_safe = safe.verification.objective, f_mid = collocated.verification.objective;
  EXPECT_GE(f_safe, f_mid * (1.0 - 1e-3)) << "safe " << f_safe << ", midpoint " << f_mid;
  EXPECT_LE(f_safe, f_mid * (c.N >= 15 ? 1.25 : 3.0)) << "safe " << f_safe << ", midpoint " << f_mid;
}

INSTANTIATE_TEST_SUITE_P(
    Backends, SafeReference,
    ::testing::Values(Case{PathObjective::kTime, "reachability", 5, false},
                      Case{PathObjective::kTime, "reachability", 15, false},
                      Case{PathObjective::kTime, "reachability", 50, true},
                      Case{PathObjective::kTime, "reachability", 100, false},
                      Case{PathObjective::kTime, "ipopt", 15, false}, Case{PathObjective::kTime, "ipopt", 50, true},
                      Case{PathObjective::kEnergy, "ipopt", 15, false},
                      Case{PathObjective::kEnergy, "ipopt", 50, true}, Case{PathObjective::kEnergy, "ipm", 30, false}),
    [](const auto& info) {
      return std::string(toString(info.param.objective)) + "_" + info.param.backend + "_N" +
             std::to_string(info.param.N) + (info.param.holding ? "_holding" : "_peak");
    });

TEST(MidpointReference, TimeOptimalExceedsTheLimitsBetweenMidpointsAndTheVerifierSaysSo) {
  // The known defect of the report's collocation (issue 14: 16.9 % at N = 15).
  Reference& ref = reference();
  const PathParameterData data = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(15, PathObjective::kTime, Discretization::kMidpoint, false));
  const Solved solved = solve(data, PathObjective::kTime, "reachability");
  ASSERT_TRUE(solved.result.hasSolution());
  // A diagnostic in midpoint mode: the collocated rows hold, so it stays optimal.
  EXPECT_EQ(solved.result.status, SolveStatus::kOptimal) << solved.result.message;
  EXPECT_GT(solved.verification.max_torque_violation_dense, 0.01);
  EXPECT_EQ(solved.result.diagnostics.at("verify.max_torque_violation_dense"),
            solved.verification.max_torque_violation_dense);
  // The verifier's samples agree with the independent, denser resampling
  // (which can only find more).
  const double independent = denseTorqueExcess(ref.model, ref.data, *ref.path, data, solved.a, solved.b);
  EXPECT_GE(independent, solved.verification.max_torque_violation_dense - 1e-12);
  EXPECT_LE(independent, solved.verification.max_torque_violation_dense * 1.05);
}

// Random cubic paths whose joint slopes may change sign (Coulomb steps
// inside an interval), rest to rest.
CubicPath randomPath(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q0(6), q1(6), d0(6), d1(6);
  for (int j = 0; j < 6; ++j) {
    q0[j] = 0.5 * unit(rng);
    q1[j] = q0[j] + 0.8 * unit(rng);
    d0[j] = (q1[j] - q0[j]) * (1.0 + unit(rng)) + 0.3 * unit(rng);
    d1[j] = (q1[j] - q0[j]) * (1.0 + unit(rng)) + 0.3 * unit(rng);
  }
  return CubicPath(q0, q1, d0, d1);
}

TEST(SafeRandomPaths, HoldTorqueLimitsDenselyForTimeAndEnergyOptima) {
  Reference& ref = reference();
  std::mt19937 rng(14);
  int solved_count = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const CubicPath path = randomPath(rng);
    const int N = trial % 2 == 0 ? 10 : 30;
    PathParameterSettings settings;  // the code's defaults: safe, peak limits
    settings.num_points = N;
    settings.b_init = 0.0;
    // One direct solve, checked against m a + c b + g: the Coulomb model
    // (viscous friction in safe mode: test_viscous_friction.cpp).
    settings.friction = Friction::kCoulomb;
    ASSERT_EQ(settings.discretization, Discretization::kSafe);
    const PathParameterData data = buildPathParameterData(ref.model, ref.data, path, settings);
    for (const auto& [objective, backend] : {std::pair{PathObjective::kTime, std::string("reachability")},
                                             std::pair{PathObjective::kTime, std::string("ipm")},
                                             std::pair{PathObjective::kEnergy, std::string("ipopt")}}) {
      SCOPED_TRACE("trial " + std::to_string(trial) + ", " + backend + ", N = " + std::to_string(N));
      PathParameterData cell = data;
      if (objective == PathObjective::kEnergy) cell.t_catch = 1.5;  // energy needs a time limit to be bounded
      const Solved solved = solve(cell, objective, backend);
      if (solved.result.status != SolveStatus::kOptimal) {
        // An infeasible T_catch is a possible outcome of a random path; nothing else is.
        ASSERT_EQ(objective, PathObjective::kEnergy) << solved.result.message;
        continue;
      }
      ++solved_count;
      EXPECT_LE(solved.verification.max_torque_violation_dense, kDenseTolerance);
      EXPECT_LE(denseTorqueExcess(ref.model, ref.data, path, cell, solved.a, solved.b), kDenseTolerance);
    }
  }
  EXPECT_GE(solved_count, 14);
}

TEST(SafeMargin, BoundsTheTorqueExcursionFromTheChordOnAVeryDenseGrid) {
  // |tau_j(s) - chord(s)| <= mu on every interval for any (a, b_i) with
  // b_{i+1} = b_i + 2 a ds >= 0, checked at 200 points per interval.
  Reference& ref = reference();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int paths = 0;
  double tightest = 0.0;  // the largest excursion / margin seen
  // Trials 0-3: the reference path and random cubics; 4-5: C2 splines
  // through random points, whose knots (a jump of the third derivative, so
  // tau has kinks) fall inside the grid's intervals.
  for (int trial = 0; trial < 6; ++trial, ++paths) {
    const CubicPath random = randomPath(rng);
    const SplinePath spline(Eigen::MatrixXd::Random(5, 6) * 0.6);
    const GeometricPath& path = trial == 0  ? static_cast<const GeometricPath&>(*ref.path)
                                : trial < 4 ? static_cast<const GeometricPath&>(random)
                                            : static_cast<const GeometricPath&>(spline);
    PathParameterSettings settings;
    settings.num_points = trial % 2 == 0 ? 6 : 20;
    const PathParameterData d = buildPathParameterData(ref.model, ref.data, path, settings);
    constexpr int kFine = 200;
    for (int i = 0; i < d.numIntervals(); ++i) {
      Eigen::VectorXd s(kFine + 1);
      for (int k = 0; k <= kFine; ++k) s[k] = std::min(d.gridPoint(i) + k * d.ds / kFine, 1.0);
      PathDynamicsCoefficients fine;
      computePathDynamics(ref.model, ref.data, path, s, fine);
      for (int draw = 0; draw < 5; ++draw) {
        const double b0 = 40.0 * unit(rng);
        const double b1 = 40.0 * unit(rng);
        const double a = (b1 - b0) / (2.0 * d.ds);
        for (int j = 0; j < d.numJoints(); ++j) {
          const double margin = safeTorqueMargin(d, i, j, a, b0, b1);
          const double tau0 = fine.m(j, 0) * a + fine.c(j, 0) * b0 + fine.g(j, 0);
          const double tau1 = fine.m(j, kFine) * a + fine.c(j, kFine) * b1 + fine.g(j, kFine);
          double excursion = 0.0;
          for (int k = 0; k <= kFine; ++k) {
            const double fraction = static_cast<double>(k) / kFine;
            const double tau = fine.m(j, k) * a + fine.c(j, k) * (b0 + (b1 - b0) * fraction) + fine.g(j, k);
            excursion = std::max({excursion, tau - std::max(tau0, tau1), std::min(tau0, tau1) - tau});
          }
          EXPECT_LE(excursion, margin + 1e-9) << "interval " << i << ", joint " << j;
          if (margin > 0.0) tightest = std::max(tightest, excursion / margin);
        }
      }
    }
  }
  EXPECT_EQ(paths, 6);
  // Not a vacuous bound: the margin is of the size of what it bounds.
  EXPECT_GT(tightest, 0.05);
  std::cout << "largest excursion / margin: " << tightest << "\n";
}

TEST(SafeVerification, AResultThatViolatesTheLimitsDenselyIsNeverOptimal) {
  // The midpoint optimum handed to the safe problem as a claimed optimum:
  // its torque bulges past the limits between the grid points.
  Reference& ref = reference();
  const PathParameterData midpoint = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(15, PathObjective::kTime, Discretization::kMidpoint, false));
  const Solved collocated = solve(midpoint, PathObjective::kTime, "reachability");
  ASSERT_EQ(collocated.result.status, SolveStatus::kOptimal);

  const PathParameterData safe_data = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(15, PathObjective::kTime, Discretization::kSafe, false));
  const auto safe = makePathParameterProblem(safe_data, {PathObjective::kTime});
  SolveResult claimed;
  claimed.status = SolveStatus::kOptimal;
  claimed.x = safe->pack(collocated.a, collocated.b);
  const PathVerification verification = verifyAndDowngrade(*safe, claimed);
  EXPECT_GT(verification.max_torque_violation_dense, 0.01);
  EXPECT_EQ(claimed.status, SolveStatus::kVerificationFailed);
  EXPECT_FALSE(verification.passed);

  // Safe data whose curvature bounds miss a bump of g between the grid
  // points (hand-made: the bounds say the torque is linear on each interval,
  // the dense samples say otherwise). The rows hold, the backend says
  // optimal, the dense check downgrades it and says why.
  PathParameterData bumped = doubleIntegratorData(5, 1.0, 1.0, 10.0);
  bumped.discretization = Discretization::kSafe;
  bumped.dense_samples = 4;
  const int K = bumped.numIntervals();
  bumped.m_dense.setConstant(1, bumped.numDenseSamples(), 1.0);
  bumped.c_dense.setZero(1, bumped.numDenseSamples());
  bumped.g_dense.setZero(1, bumped.numDenseSamples());
  for (int i = 0; i < K; ++i) bumped.g_dense(0, 4 * i + 2) = 2.0;  // at the midpoints
  bumped.g_mid.setConstant(1, K, 2.0);                              // (E reads g_mid)
  for (Eigen::MatrixXd* bound : {&bumped.torque_curvature_a, &bumped.torque_curvature_b,
                                 &bumped.torque_curvature_g, &bumped.torque_jump}) {
    bound->setZero(1, K);
  }
  const Solved solved = solve(bumped, PathObjective::kTime, "reachability");
  ASSERT_TRUE(solved.result.hasSolution());
  EXPECT_NEAR(solved.verification.max_torque_violation_dense, 0.2, 1e-9);  // |tau| = 10 + 2 against 10
  EXPECT_EQ(solved.result.status, SolveStatus::kVerificationFailed) << solved.result.message;
  EXPECT_NE(solved.result.message.find("between grid points"), std::string::npos) << solved.result.message;

  // The same motion and samples in midpoint mode: reported, not failed.
  PathParameterData diagnostic = bumped;
  diagnostic.discretization = Discretization::kMidpoint;
  const PathVerification reported = verifyPathSolution(diagnostic, {PathObjective::kTime}, solved.a, solved.b);
  EXPECT_NEAR(reported.max_torque_violation_dense, 0.2, 1e-9);
  // Without dense samples there is no figure (NaN, null in JSON) rather than a 0.
  diagnostic.dense_samples = 0;
  EXPECT_TRUE(std::isnan(verifyPathSolution(diagnostic, {PathObjective::kTime}, solved.a, solved.b)
                             .max_torque_violation_dense));
}

TEST(SafeCost, ComesFromTheEndRowsNotFromTheMargin) {
  // The safe time optimum against the same rows without their curvature
  // margin (torque limits at both ends of every interval, with its a) and
  // the midpoint optimum: the margin, O(ds^2), is a small part of the
  // first-order price; a tighter margin could not win much back.
  Reference& ref = reference();
  for (const int N : {5, 15, 50, 200}) {
    const PathParameterData safe = buildPathParameterData(
        ref.model, ref.data, *ref.path, referenceSettings(N, PathObjective::kTime, Discretization::kSafe, false));
    PathParameterData ends = safe;
    for (Eigen::MatrixXd* bound : {&ends.torque_curvature_a, &ends.torque_curvature_b, &ends.torque_curvature_g,
                                   &ends.torque_jump}) {
      bound->setZero();
    }
    const PathParameterData midpoint = buildPathParameterData(
        ref.model, ref.data, *ref.path, referenceSettings(N, PathObjective::kTime, Discretization::kMidpoint, false));
    const double t_safe = solve(safe, PathObjective::kTime, "reachability").verification.duration;
    const double t_ends = solve(ends, PathObjective::kTime, "reachability").verification.duration;
    const double t_mid = solve(midpoint, PathObjective::kTime, "reachability").verification.duration;
    std::cout << "N = " << N << ": T midpoint " << t_mid << ", ends only " << t_ends << ", safe " << t_safe
              << " (margin share " << (t_safe - t_ends) / (t_safe - t_mid) << ")\n";
    EXPECT_LT(t_mid, t_ends);
    EXPECT_LE(t_ends, t_safe * (1.0 + 1e-12));
    EXPECT_LT(t_safe - t_ends, 0.1 * (t_safe - t_mid)) << "N = " << N;
  }
}

TEST(SafeSettings, RefuseTooFewDenseSamplesAndKeepStructureOnUpdate) {
  PathParameterSettings settings;
  settings.dense_samples = 2;
  std::string error;
  EXPECT_FALSE(settings.IsValid(&error));
  EXPECT_NE(error.find("dense_samples"), std::string::npos);
  settings.discretization = Discretization::kMidpoint;
  EXPECT_TRUE(settings.IsValid(&error)) << error;

  // 8 rows per joint and interval in safe mode, one in midpoint mode; a
  // switch of scheme is a change of structure.
  Reference& ref = reference();
  const PathParameterData safe = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(10, PathObjective::kTime, Discretization::kSafe, false));
  const PathParameterData midpoint = buildPathParameterData(
      ref.model, ref.data, *ref.path, referenceSettings(10, PathObjective::kTime, Discretization::kMidpoint, false));
  const JointTorqueConstraint torque;
  EXPECT_EQ(torque.rowsPerInterval(safe), 8 * 6);
  EXPECT_EQ(torque.rowsPerInterval(midpoint), 6);
  const auto problem = makePathParameterProblem(safe, {PathObjective::kTime});
  EXPECT_FALSE(problem->update(midpoint));
  EXPECT_TRUE(problem->update(safe));
}

}  // namespace
}  // namespace catchopt::testing

namespace catchopt::testing {
namespace {

std::string referenceText() {
  std::ifstream file(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(ScenarioDiscretization, ShippedFileTakesTheSafeDefaultMidpointIsOneLineAwayAndABadNameIsRefused) {
  const std::string folder = CATCHOPT_SOURCE_DIR "/experiments";
  const std::string text = referenceText();
  EXPECT_EQ(experiments::parseScenario(text, "reference.yaml", folder).settings.discretization, Discretization::kSafe);

  const std::string anchor = "problem:\n";
  const std::size_t at = text.find(anchor);
  ASSERT_NE(at, std::string::npos);
  std::string midpoint = text;
  midpoint.insert(at + anchor.size(), "  discretization: midpoint\n");
  EXPECT_EQ(experiments::parseScenario(midpoint, "reference.yaml", folder).settings.discretization,
            Discretization::kMidpoint);

  std::string bad = text;
  bad.insert(at + anchor.size(), "  discretization: trapezoid\n");
  try {
    (void)experiments::parseScenario(bad, "reference.yaml", folder);
    ADD_FAILURE() << "an unknown discretization was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("discretization"), std::string::npos) << message;
    EXPECT_NE(message.find("trapezoid"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace catchopt::testing

namespace catchopt::testing {
namespace {

TEST(SweepRecord, CarriesTheSchemeAndTheDenseViolationAsColumns) {
  // A cell's result is the scenario run's summary; the store copies the two
  // figures into columns of their own, and the CSV export has them.
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "catchopt_safe_record";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  experiments::ResultStore store((folder / "r.sqlite").string());
  int index = 0;
  for (const Discretization scheme : {Discretization::kMidpoint, Discretization::kSafe}) {
    experiments::Scenario scenario = loadReportProblemScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
    scenario.settings.num_points = 15;
    scenario.settings.objective = PathObjective::kTime;
    scenario.settings.discretization = scheme;
    scenario.solver = "reachability";
    experiments::ScenarioRunOptions options;
    options.with_oracle = false;
    const experiments::ScenarioSolve solved = experiments::solveScenario(scenario, options);
    experiments::CellRecord record;
    record.key = std::string(toString(scheme));
    record.index = index++;
    record.parameters_json = "{}";
    record.status = solved.summary["status"].get<std::string>();
    record.result_json = solved.summary.dump();
    store.insert(record);
  }
  store.exportCsv((folder / "r.csv").string());
  std::ifstream csv(folder / "r.csv");
  std::string header, midpoint, safe;
  std::getline(csv, header);
  std::getline(csv, midpoint);
  std::getline(csv, safe);
  const auto column = [&header](const std::string& name) {
    int position = 0;
    std::stringstream fields(header);
    for (std::string field; std::getline(fields, field, ','); ++position) {
      if (field == name) return position;
    }
    return -1;
  };
  const auto field = [](const std::string& line, int position) {
    std::stringstream fields(line);
    std::string value;
    for (int k = 0; k <= position; ++k) std::getline(fields, value, ',');
    return value;
  };
  const int scheme_column = column("discretization"), dense_column = column("max_torque_violation_dense");
  ASSERT_GE(scheme_column, 0) << header;
  ASSERT_GE(dense_column, 0) << header;
  EXPECT_EQ(field(midpoint, scheme_column), "midpoint");
  EXPECT_EQ(field(safe, scheme_column), "safe");
  EXPECT_GT(std::stod(field(midpoint, dense_column)), 0.15);
  EXPECT_LE(std::stod(field(safe, dense_column)), 1e-6);
}

}  // namespace
}  // namespace catchopt::testing
