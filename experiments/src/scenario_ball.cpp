#include "scenario_ball.hpp"

#include <random>

#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt::experiments {

namespace {

// Random throws in the manner of the report's: from the floor 1.5-2.5 m in
// front of the robot, aimed at a point in front of the shoulder that the
// ball reaches after 0.45-0.75 s. The aim point only sets the velocity; the
// catch point is then found by the same heuristic as for any throw.
constexpr int kMaxDraws = 1000;

BallState drawThrow(std::mt19937_64& rng, const Eigen::Vector3d& gravity) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  BallState state;
  state.position = Eigen::Vector3d(uniform(1.5, 2.5), uniform(-0.8, 0.8), 0.0);
  const Eigen::Vector3d aim(uniform(0.2, 0.5), uniform(-0.35, 0.35), uniform(0.25, 0.7));
  const double flight_time = uniform(0.45, 0.75);
  state.velocity = (aim - state.position - 0.5 * gravity * flight_time * flight_time) / flight_time;
  return state;
}

}  // namespace

void readBall(const YamlReader& ball, Scenario& scenario) {
  ball.rejectUnknownKeys({"position", "velocity", "random_seed", "workspace_radius", "tool_offset"});
  if (!scenario.robot.workspace_sphere) {
    ball.fail("", "robot '" + scenario.robot.name + "' defines no workspace sphere");
  }
  CatchPointOptions options = scenario.robot.catchPointOptions();
  options.workspace_radius = ball.optionalDouble("workspace_radius").value_or(options.workspace_radius);
  options.tool_offset = ball.optionalDouble("tool_offset").value_or(options.tool_offset);
  if (std::string error; !options.IsValid(&error)) ball.fail("", error);

  const Model model = scenario.robot.loadModel();
  if (scenario.q_init.size() != model.nq) {
    ball.fail("", "path.q_init has " + std::to_string(scenario.q_init.size()) + " entries, the robot " +
                      std::to_string(model.nq) + " joints");
  }
  Data data(model);
  const auto ik = makeInverseKinematics(model);
  const BallParameters parameters;

  BallThrow result;
  const bool random = ball.has("random_seed");
  if (random == (ball.has("position") || ball.has("velocity"))) {
    ball.fail("", "give either position and velocity, or random_seed");
  }
  auto plan = [&](const BallState& state) {
    return planCatch(model, data, *ik, BallTrajectory(state, parameters), 0.0, scenario.q_init, options);
  };
  CatchPlan catch_plan;
  BallState state;
  if (random) {
    const int seed = ball.getInt("random_seed");
    result.random_seed = seed;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (result.draws = 1; result.draws <= kMaxDraws; ++result.draws) {
      state = drawThrow(rng, parameters.gravity);
      catch_plan = plan(state);
      if (catch_plan.catchable) break;
    }
    if (!catch_plan.catchable) ball.fail("random_seed", "no catchable throw in " + std::to_string(kMaxDraws) + " draws");
  } else {
    const std::vector<double> position = ball.getDoubles("position");
    const std::vector<double> velocity = ball.getDoubles("velocity");
    if (position.size() != 3) ball.fail("position", "expected 3 numbers");
    if (velocity.size() != 3) ball.fail("velocity", "expected 3 numbers");
    state.position = Eigen::Vector3d(position[0], position[1], position[2]);
    state.velocity = Eigen::Vector3d(velocity[0], velocity[1], velocity[2]);
    catch_plan = plan(state);
    if (!catch_plan.catchable) ball.fail("", "the throw is not catchable: " + catch_plan.reason);
  }
  result.position = state.position;
  result.velocity = state.velocity;
  result.catch_point = catch_plan.point.catch_point;
  result.t_catch = catch_plan.point.time_remaining;
  scenario.q_catch = catch_plan.q_catch;
  scenario.ball = result;
}

}  // namespace catchopt::experiments
