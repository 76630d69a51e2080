// Cold iterations of the conic and reduced backends on the random catchable throws of
// experiments/random_catch_points.yaml (experiments/random_catch.yaml with
// ball.random_seed 1..100, N = 50), energy- and time-optimal, on the default
// problem (speed limits on the whole motion, the safe scheme, viscous
// friction by sequential convex programming, sequential_convex.hpp): every
// convex step is a cold solve, and each ends within 40 iterations; the
// programme ends optimal (verified) or infeasible. The reduced backend (b
// alone) must also end where conic ends: the same status and, where both are
// optimal, the same objective to 1e-7 relative. The distribution of the
// cold iterations of the Coulomb-only start and of the largest step of each
// programme, and the worst throws, are printed.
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
#include "catchopt/solvers/reduced_solver.hpp"
#include "catchopt/solvers/sequential_convex.hpp"

namespace catchopt::experiments {
namespace {

constexpr int kThrows = 100;
constexpr int kMaxIterations = 40;

struct ThrowSolve {
  int seed = 0;
  SolveStatus status = SolveStatus::kSolverError;  ///< of the programme, verified
  std::string message;
  int start_iterations = 0;  ///< the Coulomb-only start
  int max_iterations = 0;    ///< the largest of every step's
  int steps = 0;
  double objective = 0.0;    ///< verified, of the programme's last step
  bool conic_fallback = false;  ///< reduced only: its last step handed to conic
};

// The programme of every throw for one objective, each on a fresh backend.
template <class Backend>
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
    Backend backend;
    SequentialConvexResult programme =
        solveSequentialConvex(problem_data, scenario.settings.objectiveSpec(), scenario.problem_options, backend);
    verifyAndDowngrade(*programme.problem, programme.result);
    ThrowSolve solve{seed, programme.result.status, programme.result.message};
    solve.objective = programme.result.objective_value;
    const auto fallback = programme.result.diagnostics.find("reduced.conic_fallback");
    solve.conic_fallback = fallback != programme.result.diagnostics.end() && fallback->second > 0.0;
    solve.steps = static_cast<int>(programme.steps.size());
    solve.start_iterations = programme.steps.empty() ? 0 : programme.steps.front().solver_iterations;
    for (const SequentialConvexStep& step : programme.steps) {
      solve.max_iterations = std::max(solve.max_iterations, step.solver_iterations);
    }
    solves.push_back(solve);
  }
  return solves;
}

// "iterations:count" of the distribution of field, its median and the worst throws.
std::string distribution(std::vector<ThrowSolve> solves, int ThrowSolve::*field) {
  std::map<int, int> histogram;
  for (const ThrowSolve& solve : solves) ++histogram[solve.*field];
  std::ostringstream text;
  text << "iterations:count";
  for (const auto& [iterations, count] : histogram) text << " " << iterations << ":" << count;
  std::sort(solves.begin(), solves.end(),
            [field](const ThrowSolve& a, const ThrowSolve& b) { return a.*field > b.*field; });
  text << "; median " << solves[solves.size() / 2].*field << "; worst";
  for (std::size_t k = 0; k < std::min<std::size_t>(3, solves.size()); ++k) {
    text << " seed " << solves[k].seed << " (" << solves[k].*field << ")";
  }
  return text.str();
}

TEST(RandomThrows, ConicColdIterationsStayWithinFortyOnEveryThrow) {
  const std::string base_text = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/random_catch.yaml");
  for (const std::string objective : {"energy", "time"}) {
    SCOPED_TRACE(objective);
    const std::vector<ThrowSolve> solves = solveThrows<ConicSolver>(base_text, objective);
    int optimal = 0, most_steps = 0;
    for (const ThrowSolve& solve : solves) {
      EXPECT_TRUE(solve.status == SolveStatus::kOptimal || solve.status == SolveStatus::kInfeasible)
          << "seed " << solve.seed << ": " << toString(solve.status) << ", " << solve.message;
      EXPECT_LE(solve.max_iterations, kMaxIterations) << "seed " << solve.seed << ", " << toString(solve.status);
      optimal += solve.status == SolveStatus::kOptimal ? 1 : 0;
      most_steps = std::max(most_steps, solve.steps);
    }
    std::cout << objective << ", N = 50, " << solves.size() << " throws, " << optimal << " optimal, at most "
              << most_steps << " convex steps\n  Coulomb-only start: "
              << distribution(solves, &ThrowSolve::start_iterations)
              << "\n  largest step: " << distribution(solves, &ThrowSolve::max_iterations) << "\n";
  }
}

}  // namespace
}  // namespace catchopt::experiments

namespace catchopt::experiments {
namespace {

TEST(RandomThrows, ReducedEndsWhereConicEndsWithinFortyIterations) {
  const std::string base_text = readTextFile(CATCHOPT_SOURCE_DIR "/experiments/random_catch.yaml");
  for (const std::string objective : {"energy", "time"}) {
    SCOPED_TRACE(objective);
    const std::vector<ThrowSolve> reduced = solveThrows<ReducedSolver>(base_text, objective);
    const std::vector<ThrowSolve> conic = solveThrows<ConicSolver>(base_text, objective);
    ASSERT_EQ(reduced.size(), conic.size());
    int fallbacks = 0;
    double largest_gap = 0.0;
    for (std::size_t k = 0; k < reduced.size(); ++k) {
      const ThrowSolve &r = reduced[k], &c = conic[k];
      EXPECT_EQ(r.status, c.status) << "seed " << r.seed << ": " << r.message;
      EXPECT_LE(r.max_iterations, kMaxIterations) << "seed " << r.seed;
      fallbacks += r.conic_fallback ? 1 : 0;
      if (r.status == SolveStatus::kOptimal && c.status == SolveStatus::kOptimal) {
        const double gap = std::abs(r.objective - c.objective) / std::max(1e-12, std::abs(c.objective));
        EXPECT_LE(gap, 1e-7) << "seed " << r.seed;
        largest_gap = std::max(largest_gap, gap);
      }
    }
    std::cout << objective << ", reduced, N = 50, " << reduced.size() << " throws, last step handed to conic on "
              << fallbacks << ", largest relative gap to conic " << largest_gap
              << "\n  Coulomb-only start: " << distribution(reduced, &ThrowSolve::start_iterations)
              << "\n  largest step: " << distribution(reduced, &ThrowSolve::max_iterations) << "\n";
  }
}

}  // namespace
}  // namespace catchopt::experiments
