// Cold iterations of the conic backend on the random catchable throws of
// experiments/random_catch_points.yaml (experiments/random_catch.yaml with
// ball.random_seed 1..100, N = 50), energy- and time-optimal, on the default
// problem (speed limits on the whole motion, the safe scheme, viscous
// friction's first convex step at the data's reference): every solve ends
// optimal or infeasible (then with its certificate) in at most 40
// iterations. The distribution and the worst throws are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"

namespace catchopt::experiments {
namespace {

constexpr int kThrows = 100;
constexpr int kMaxIterations = 40;

struct ThrowSolve {
  int seed = 0;
  SolveStatus status = SolveStatus::kSolverError;
  int iterations = 0;
  std::string message;
};

// Cold conic solves of every throw for one objective, each from a fresh backend.
std::vector<ThrowSolve> solveThrows(const std::string& base_text, const std::string& objective) {
  const std::string file = CATCHOPT_SOURCE_DIR "/experiments/random_catch.yaml";
  std::vector<ThrowSolve> solves;
  for (int seed = 1; seed <= kThrows; ++seed) {
    const std::string text = overrideScenarioText(
        base_text, {{"ball.random_seed", static_cast<double>(seed)}, {"objective", ParameterValue(objective)}});
    const Scenario scenario = parseScenario(text, file, CATCHOPT_SOURCE_DIR "/experiments");
    const Model model = scenario.robot.loadModel();
    Data data(model);
    const auto path = makeScenarioPath(scenario, model);
    const PathParameterData problem_data = buildPathParameterData(model, data, *path, scenario.settings);
    auto problem = makePathParameterProblem(problem_data, scenario.settings.objectiveSpec(), scenario.problem_options);
    ConicSolver conic;
    SolveResult result = conic.solve(*problem);
    verifyAndDowngrade(*problem, result);
    solves.push_back({seed, result.status, result.iterations, result.message});
  }
  return solves;
}

// "iterations: count" of the distribution, the median and the worst throws.
std::string distribution(std::vector<ThrowSolve> solves) {
  std::map<int, int> histogram;
  for (const ThrowSolve& solve : solves) ++histogram[solve.iterations];
  std::ostringstream text;
  text << "iterations:count";
  for (const auto& [iterations, count] : histogram) text << " " << iterations << ":" << count;
  std::sort(solves.begin(), solves.end(),
            [](const ThrowSolve& a, const ThrowSolve& b) { return a.iterations > b.iterations; });
  text << "; median " << solves[solves.size() / 2].iterations << "; worst";
  for (std::size_t k = 0; k < std::min<std::size_t>(3, solves.size()); ++k) {
    text << " seed " << solves[k].seed << " (" << solves[k].iterations << ", " << toString(solves[k].status) << ")";
  }
  return text.str();
}

TEST(RandomThrows, ConicColdIterationsStayWithinFortyOnEveryThrow) {
  const std::string base_text = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/random_catch.yaml");
  for (const std::string objective : {"energy", "time"}) {
    SCOPED_TRACE(objective);
    const std::vector<ThrowSolve> solves = solveThrows(base_text, objective);
    int optimal = 0;
    for (const ThrowSolve& solve : solves) {
      EXPECT_TRUE(solve.status == SolveStatus::kOptimal || solve.status == SolveStatus::kInfeasible)
          << "seed " << solve.seed << ": " << toString(solve.status) << ", " << solve.message;
      EXPECT_LE(solve.iterations, kMaxIterations) << "seed " << solve.seed << ", " << toString(solve.status);
      optimal += solve.status == SolveStatus::kOptimal ? 1 : 0;
    }
    std::cout << objective << ", N = 50, " << solves.size() << " throws, " << optimal << " optimal: "
              << distribution(solves) << "\n";
  }
}

}  // namespace
}  // namespace catchopt::experiments
