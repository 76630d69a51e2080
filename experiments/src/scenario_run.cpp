#include "catchopt/experiments/scenario_run.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/sequential_convex.hpp"
#include "catchopt/solvers/solver.hpp"
#include "catchopt/experiments/result_output.hpp"

namespace catchopt::experiments {

namespace {
double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// One Model per robot description (URDF, armature, tool link), read once: a
// sweep solves many cells of one robot. Locked: solves may run on several
// threads at once (a thread pool in Python, docs/python.md); a std::map's
// elements stay where they are, so the reference outlives the lock.
const Model& cachedModel(const RobotDescription& robot) {
  static std::mutex mutex;
  static std::map<std::string, Model> models;
  const std::lock_guard<std::mutex> lock(mutex);
  std::string key = robot.urdf_path + "\n" + robot.tool_link + "\n";
  if (robot.armature) {
    for (double inertia : *robot.armature) key += std::to_string(inertia) + " ";
  }
  auto found = models.find(key);
  if (found == models.end()) found = models.emplace(key, robot.loadModel()).first;
  return found->second;
}

nlohmann::json jsonNumber(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

// Only a verified optimum has a motion worth sending to a robot: a failed,
// infeasible or unverified result gets a message instead.
void sampleScenarioTrajectory(const Model& model, const GeometricPath& path, const PathParameterProblem& problem,
                              const TrajectorySamplingOptions& sampling, ScenarioSolve& out) {
  if (std::string error; !sampling.IsValid(&error)) throw InputError("trajectory sampling: " + error);
  if (!out.result.isOptimal()) {
    out.trajectory_message = "no trajectory: the solve's status is " + std::string(toString(out.result.status));
    return;
  }
  Eigen::VectorXd a, b;
  problem.unpack(out.result.x, a, b);
  out.trajectory = sampleTrajectory(model, path, problem.data(), b, sampling);
  out.trajectory_message = "sampled";
}
// The sequential convex programme's steps (viscous friction only).
void addProgrammeSummary(const SequentialConvexResult& programme, nlohmann::json& summary) {
  nlohmann::json steps = nlohmann::json::array();
  for (const SequentialConvexStep& step : programme.steps) {
    steps.push_back({{"status", toString(step.status)}, {"objective", jsonNumber(step.objective)},
                     {"max_b_change", step.max_b_change}, {"solver_iterations", step.solver_iterations}});
  }
  summary["scp_steps"] = steps;
  summary["scp_iterations"] = static_cast<int>(programme.steps.size()) - 1;
  summary["scp_converged"] = programme.converged;
}

// The catch configuration and, for a ball scenario, the throw.
void addCatchSummary(const Scenario& scenario, nlohmann::json& summary) {
  auto list = [](const auto& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  summary["q_catch"] = list(scenario.q_catch);
  if (scenario.ball) {
    summary["ball_position"] = list(scenario.ball->position);
    summary["ball_velocity"] = list(scenario.ball->velocity);
    summary["catch_point"] = list(scenario.ball->catch_point);
    summary["ball_t_catch"] = scenario.ball->t_catch;
    if (scenario.ball->random_seed) summary["ball_random_seed"] = *scenario.ball->random_seed;
  }
}

// The oracle's verdict on the same data (computeRelinearizedTimeOptimalProfile).
void addOracleSummary(const PathParameterData& problem_data, nlohmann::json& summary) {
  // The verdict for the same discrete problem (exact with Coulomb friction;
  // with viscous friction a feasible verdict is proven, the rest
  // conservative): K_0 decides the torque (and velocity/acceleration)
  // limits; the greedy profile's T, the least duration the grid allows when
  // certified, decides T_catch.
  const auto start = std::chrono::steady_clock::now();
  const TimeOptimalProfile profile = computeRelinearizedTimeOptimalProfile(problem_data);
  summary["oracle_ms"] = msSince(start);
  const ReachabilityReport& report = profile.report;
  const BInterval& k0 = report.b_init_interval;
  summary["oracle_feasible_torque"] = report.feasible;
  summary["oracle_b_init_interval"] =
      k0.empty() ? nlohmann::json::array({nullptr, nullptr}) : nlohmann::json::array({jsonNumber(k0.lower), jsonNumber(k0.upper)});
  summary["oracle_b_init_lower"] = k0.empty() ? nlohmann::json() : jsonNumber(k0.lower);
  summary["oracle_b_init_upper"] = k0.empty() ? nlohmann::json() : jsonNumber(k0.upper);
  summary["oracle_first_empty_stage"] = report.first_empty_stage;
  summary["oracle_limiting_joint"] = report.limiting_joint;
  summary["oracle_min_duration_s"] = jsonNumber(profile.duration);
  summary["oracle_certified"] = profile.optimality_certified;
  summary["oracle_viscous_linearizations"] = profile.viscous_linearizations;
  summary["oracle_message"] = report.message;  // the diagnosis: which stage, which limits
  if (!report.feasible) {
    summary["oracle_feasible"] = false;
  } else if (!problem_data.t_catch || !profile.exceeds_t_catch) {
    summary["oracle_feasible"] = true;
  } else {
    // T_min > T_catch proves infeasibility only if T_min is certified minimal.
    summary["oracle_feasible"] = profile.optimality_certified ? nlohmann::json(false) : nlohmann::json();
  }
}

}  // namespace

ScenarioSolve solveScenario(const Scenario& scenario, const ScenarioRunOptions& options) {
  if (std::string error; !scenario.settings.IsValid(&error)) throw InputError(scenario.source + ": " + error);
  std::unique_ptr<Solver> solver = makeSolver(scenario.solver);
  experiments::applySolverOptions(scenario, *solver);
  for (const std::string& option : options.solver_options) {
    const auto equals = option.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--solver-option: expected key=value, got " + quotedText(option));
    }
    solver->setOption(option.substr(0, equals), option.substr(equals + 1));
  }

  const Model& model = cachedModel(scenario.robot);
  Data data(model);
  const auto path = experiments::makeScenarioPath(scenario, model);
  ScenarioSolve out;
  StageTimes& times = out.times;
  auto start = std::chrono::steady_clock::now();
  const PathParameterData problem_data = buildPathParameterData(model, data, *path, scenario.settings);
  times.build_data_ms = msSince(start);
  start = std::chrono::steady_clock::now();
  // With viscous friction: sequential convex steps from the Coulomb-only
  // optimum (sequential_convex.hpp); without, this is one solve.
  SequentialConvexResult programme = solveSequentialConvex(problem_data, scenario.settings.objectiveSpec(),
                                                           scenario.problem_options, *solver);
  times.build_problem_ms = msSince(start);
  out.problem = std::move(programme.problem);
  out.result = std::move(programme.result);
  out.verification = verifyAndDowngrade(*out.problem, out.result);
  if (options.trajectory) sampleScenarioTrajectory(model, *path, *out.problem, *options.trajectory, out);
  const PathVerification& verification = out.verification;
  nlohmann::json& summary = out.summary;
  summary = resultJson(*out.problem, out.result, verification, times);
  summary["torque_limits"] = scenario.torque_limit_rule;
  summary["friction"] = toString(problem_data.friction);
  if (problem_data.hasViscousFriction()) addProgrammeSummary(programme, summary);
  summary["max_relative_torque_violation"] = verification.max_relative_torque_violation;
  summary["max_velocity_violation_dense"] = verification.max_velocity_violation_dense;
  // Active means the optimum uses (almost) all the time it is given.
  if (problem_data.t_catch && std::isfinite(verification.duration)) {
    summary["t_catch_active"] = verification.duration >= *problem_data.t_catch * (1.0 - 1e-4);
  }
  addCatchSummary(scenario, summary);
  if (options.with_oracle) addOracleSummary(problem_data, summary);
  return out;
}

}  // namespace catchopt::experiments
