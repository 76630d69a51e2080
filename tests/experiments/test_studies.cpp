// The studies beyond the report (experiments/studies/): Brent's root finder
// on known roots and bad input, the quick Pareto front (monotone, convex,
// its ends equal to independent time- and energy-optimal solves) and the
// quick calibration (alpha re-solved independently gives 0.376 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/calibration_study.hpp"
#include "catchopt/experiments/pareto_study.hpp"
#include "catchopt/experiments/root_finding.hpp"
#include "catchopt/experiments/scenario_run.hpp"

namespace catchopt::experiments {
namespace {

namespace fs = std::filesystem;

TEST(RootFinding, FindsKnownRootsToTheTolerance) {
  int calls = 0;
  const auto f = [&](double x) {
    ++calls;
    return std::cos(x) - x;
  };
  const RootResult root = findBracketedRoot(f, 0.0, 1.0, f(0.0), f(1.0));
  EXPECT_TRUE(root.converged);
  EXPECT_NEAR(root.x, 0.7390851332151607, 1e-10);
  EXPECT_LE(root.evaluations, 12);  // superlinear: bisection would need ~34
  // Brent's own test function, with a root far from the bracket's middle.
  const auto g = [](double x) { return x * x * x - 2.0 * x - 5.0; };
  RootFindingOptions options;
  options.x_tolerance_relative = 1e-14;
  const RootResult cubic = findBracketedRoot(g, 2.0, 10.0, g(2.0), g(10.0), options);
  EXPECT_NEAR(cubic.x, 2.0945514815423265, 1e-12);
  // A step function: no interpolation helps, bisection still brackets it.
  const auto step = [](double x) { return x < 0.3 ? -1.0 : 1.0; };
  EXPECT_NEAR(findBracketedRoot(step, 0.0, 1.0, -1.0, 1.0).x, 0.3, 1e-9);
  // The f tolerance ends the search early.
  options = {};
  options.f_tolerance = 1e-3;
  EXPECT_LE(std::abs(findBracketedRoot(f, 0.0, 1.0, f(0.0), f(1.0), options).fx), 1e-3);
}

TEST(RootFinding, BadInputIsAnInputError) {
  const auto f = [](double x) { return x; };
  EXPECT_THROW(findBracketedRoot(f, 1.0, 2.0, 1.0, 2.0), InputError);  // no sign change
  EXPECT_THROW(findBracketedRoot(f, 0.0, NAN, 0.0, 1.0), InputError);
  RootFindingOptions options;
  options.x_tolerance_absolute = options.x_tolerance_relative = 0.0;
  EXPECT_THROW(findBracketedRoot(f, -1.0, 1.0, -1.0, 1.0, options), InputError);
  options = {};
  options.max_evaluations = 0;
  EXPECT_THROW(findBracketedRoot(f, -1.0, 1.0, -1.0, 1.0, options), InputError);
}

std::string errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

fs::path writeStudy(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  return file;
}

TEST(StudySpecs, BadFilesAreOneLineErrorsNamingTheKey) {
  const fs::path typo = writeStudy("pareto_typo", "pareto:\n  scenarios: [a.yaml]\n  gama_count: 3\n");
  const std::string typo_error = errorOf([&] { (void)loadParetoStudySpec(typo.string()); });
  EXPECT_NE(typo_error.find("gama_count"), std::string::npos) << typo_error;
  EXPECT_EQ(typo_error.find('\n'), std::string::npos);
  const fs::path few = writeStudy("pareto_few", "pareto:\n  scenarios: [a.yaml]\n  gamma_count: 1\n");
  EXPECT_NE(errorOf([&] { (void)loadParetoStudySpec(few.string()); }).find("gamma_count"), std::string::npos);
  const fs::path problem = writeStudy("calibration_bad", "calibration:\n  scenario: a.yaml\n  problems: [mine]\n");
  EXPECT_NE(errorOf([&] { (void)loadCalibrationSpec(problem.string()); }).find("problems"), std::string::npos);
  for (const fs::path& file : {typo, few, problem}) fs::remove(file);
}

ParetoPoint point(const std::string& method, double t, double e) { return {method, 0.0, "optimal", t, e}; }

// The analysis on fronts made by hand: it must tell a convex, monotone front
// from a concave one and from one whose E rises, and find the knee.
TEST(ParetoAnalysis, TellsConvexFromConcaveAndRisingFronts) {
  ParetoFront front;
  front.time_optimal = point("time", 1.0, 2.0);
  front.energy_optimal = point("energy", 2.0, 1.0);
  // E = 1 + (2 - T)^2: convex, knee at the chord's farthest point T = 1.5.
  for (int k = 1; k <= 9; ++k) front.epsilon.push_back(point("epsilon", 1.0 + 0.1 * k, 1.0 + std::pow(1.0 - 0.1 * k, 2)));
  front.gamma = {point("gamma", 1.25, 1.5625)};
  analyzeParetoFront(front);
  EXPECT_TRUE(front.complete);
  EXPECT_TRUE(front.monotone());
  EXPECT_TRUE(front.convex());
  EXPECT_NEAR(front.knee.duration, 1.5, 1e-12);
  EXPECT_NEAR(front.knee_distance, 0.25 / std::sqrt(2.0), 1e-12);
  ParetoFront concave = front;
  for (ParetoPoint& p : concave.epsilon) p.energy = 2.0 - std::pow(p.duration - 1.0, 2);
  concave.gamma.clear();
  analyzeParetoFront(concave);
  EXPECT_TRUE(concave.monotone());
  EXPECT_FALSE(concave.convex());
  ParetoFront rising = front;
  rising.epsilon[4].energy = 1.9;
  analyzeParetoFront(rising);
  EXPECT_FALSE(rising.monotone());
  ParetoFront failed = front;
  failed.epsilon[2].status = "infeasible";
  failed.checks = {{"time", 0.0, "solver_error", 1.0, 1.0}};
  analyzeParetoFront(failed);
  EXPECT_FALSE(failed.complete);
  EXPECT_FALSE(failed.monotone());
  EXPECT_TRUE(std::isinf(failed.max_check_gap));
}

ScenarioSolve solveOnce(Scenario scenario, const std::string& solver, PathObjective objective) {
  scenario.solver = solver;
  scenario.settings.objective = objective;
  scenario.settings.t_catch.reset();
  ScenarioRunOptions options;
  options.with_oracle = false;
  return solveScenario(scenario, options);
}

TEST(ParetoStudy, QuickFrontIsMonotoneConvexAndEndsAtTheTwoOptima) {
  const ParetoStudySpec spec = loadParetoStudySpec(CATCHOPT_SOURCE_DIR "/experiments/studies/pareto_quick.yaml");
  std::vector<StudyRecord> records;
  const std::vector<ParetoFront> fronts = runParetoStudy(spec, {}, records);
  ASSERT_EQ(fronts.size(), 1u);
  const ParetoFront& front = fronts.front();
  ASSERT_TRUE(front.complete);
  EXPECT_EQ(records.size(), 2u + front.gamma.size() + front.epsilon.size() + front.checks.size());

  // E non-increasing in T over every point of both methods, sorted by T.
  std::vector<ParetoPoint> all = front.gamma;
  all.insert(all.end(), front.epsilon.begin(), front.epsilon.end());
  all.push_back(front.time_optimal);
  all.push_back(front.energy_optimal);
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.duration < b.duration; });
  const double span = front.time_optimal.energy - front.energy_optimal.energy;
  ASSERT_GT(span, 0.0);
  for (std::size_t k = 1; k < all.size(); ++k) EXPECT_LE(all[k].energy, all[k - 1].energy + 1e-6 * span) << k;
  EXPECT_TRUE(front.monotone());
  EXPECT_TRUE(front.convex()) << front.max_slope_drop << " " << front.max_gamma_above_chain;
  // A weighted sum trades monotonically: larger gamma, longer and cheaper.
  for (std::size_t k = 1; k < front.gamma.size(); ++k) {
    EXPECT_GE(front.gamma[k].duration, front.gamma[k - 1].duration - 1e-7);
    EXPECT_LE(front.gamma[k].energy, front.gamma[k - 1].energy + 1e-7);
  }
  // Every point lies between the two optima.
  for (const ParetoPoint& p : all) {
    EXPECT_GE(p.duration, front.time_optimal.duration * (1.0 - 1e-6));
    EXPECT_GE(p.energy, front.energy_optimal.energy * (1.0 - 1e-6));
  }

  // The ends against solves made here by other backends: the exact
  // reachability time optimum, ipm's energy optimum.
  const Scenario base = loadScenarioWithOverrides(spec.scenarios.front(), {{"torque_limits", ParameterValue("holding")}});
  const ScenarioSolve time = solveOnce(base, "reachability", PathObjective::kTime);
  const ScenarioSolve energy = solveOnce(base, "ipm", PathObjective::kEnergy);
  ASSERT_EQ(time.summary["status"], "optimal");
  ASSERT_EQ(energy.summary["status"], "optimal");
  EXPECT_NEAR(front.time_optimal.duration, time.summary["duration_s"].get<double>(), 1e-6);
  EXPECT_NEAR(front.energy_optimal.energy, energy.summary["energy"].get<double>(), 1e-5);
  EXPECT_NEAR(front.energy_optimal.duration, energy.summary["duration_s"].get<double>(), 1e-3);
  // The extreme weights approach the ends, and the first epsilon point
  // lies below the time optimum's energy.
  EXPECT_LT(front.gamma.front().duration / front.time_optimal.duration - 1.0, 0.02);
  EXPECT_LT(front.gamma.back().energy / front.energy_optimal.energy - 1.0, 0.02);
  EXPECT_LT(front.epsilon.front().energy, front.time_optimal.energy);
  EXPECT_LE(front.max_check_gap, 1e-5);
  // The knee lies strictly inside, below the chord.
  EXPECT_GT(front.knee_distance, 0.0);
  EXPECT_GT(front.knee_x, 0.0);
  EXPECT_LT(front.knee_x, 1.0);
}

TEST(CalibrationStudy, QuickCalibrationReSolvedIndependentlyGivesTheReportsDuration) {
  const CalibrationSpec spec = loadCalibrationSpec(CATCHOPT_SOURCE_DIR "/experiments/studies/calibration_quick.yaml");
  std::vector<StudyRecord> records;
  const std::vector<CalibrationCase> cases = runCalibrationStudy(spec, records);
  ASSERT_EQ(cases.size(), 1u);
  const CalibrationCase& c = cases.front();
  ASSERT_TRUE(c.found) << c.message;
  EXPECT_GT(c.alpha, c.bracket_low);
  EXPECT_LT(c.alpha, c.bracket_high);
  EXPECT_NEAR(c.duration, 0.376, 1e-6);
  EXPECT_EQ(c.resolve_status, "optimal");
  EXPECT_NEAR(c.resolve_duration, 0.376, 1e-4);
  // ipm, neither the root finder's backend nor the study's re-solve.
  Scenario scenario = loadScenarioWithOverrides(spec.scenario, {{"torque_limits", ParameterValue("holding")}});
  scenario.settings.tau_min *= c.alpha;
  scenario.settings.tau_max *= c.alpha;
  const ScenarioSolve check = solveOnce(scenario, "ipm", PathObjective::kTime);
  ASSERT_EQ(check.summary["status"], "optimal");
  EXPECT_NEAR(check.summary["duration_s"].get<double>(), 0.376, 1e-4);
  // Just below alpha the arm is slower: the root is a crossing, not a plateau.
  scenario.settings.tau_min *= 0.98;
  scenario.settings.tau_max *= 0.98;
  const ScenarioSolve slower = solveOnce(scenario, "reachability", PathObjective::kTime);
  if (slower.summary["status"] == "optimal") {
    EXPECT_GT(slower.summary["duration_s"].get<double>(), 0.376 + 1e-4);
  }
  for (const char* key : {"N=15", "N=50", "b_init=1e-06", "b_init=10"}) {
    ASSERT_TRUE(c.verdicts.count(key)) << key;
    EXPECT_NE(c.verdicts.at(key), "") << key;
  }
}

}  // namespace
}  // namespace catchopt::experiments
