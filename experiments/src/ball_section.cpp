// The ball section (ball_section.hpp).
#include "catchopt/experiments/ball_section.hpp"

#include <random>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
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

Eigen::Vector3d vector3(const YamlReader& ball, const std::string& key) {
  const std::vector<double> values = ball.getDoubles(key);
  if (values.size() != 3) ball.fail(key, "expected 3 numbers, got " + std::to_string(values.size()));
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

CatchPointOptions catchPointOptions(const YamlReader& ball, const RobotDescription& robot) {
  if (!robot.workspace_sphere) ball.fail("", "robot " + quotedText(robot.name) + " defines no workspace sphere");
  CatchPointOptions options = robot.catchPointOptions();
  options.workspace_radius = ball.optionalDouble("workspace_radius").value_or(options.workspace_radius);
  options.tool_offset = ball.optionalDouble("tool_offset").value_or(options.tool_offset);
  options.ground_height = ball.optionalDouble("ground_height").value_or(options.ground_height);
  // Each key's range under its own name (IsValid below names the option, not the key).
  if (!(options.workspace_radius > 0.0)) ball.fail("workspace_radius", "must be > 0 [m]");
  if (!(options.tool_offset >= 0.0)) ball.fail("tool_offset", "must be >= 0 [m]");
  if (std::string error; !options.IsValid(&error)) ball.fail("", error);
  return options;
}

}  // namespace

BallSection readBallSection(const YamlReader& ball, const RobotDescription& robot, const Eigen::VectorXd& q_init,
                            bool require_catchable) {
  ball.rejectUnknownKeys(keyNames(ballConfigKeys(), "ball"));
  BallSection section;
  section.catch_point = catchPointOptions(ball, robot);
  section.parameters.drag_enabled = ball.optionalBool("drag").value_or(false);
  const Model model = robot.loadModel();
  if (q_init.size() != model.nq) {
    ball.fail("", "path.q_init has " + std::to_string(q_init.size()) + " entries, the robot " +
                      std::to_string(model.nq) + " joints");
  }
  Data data(model);
  const auto ik = makeInverseKinematics(model);
  auto plan = [&](const BallState& state) {
    return planCatch(model, data, *ik, BallTrajectory(state, section.parameters), 0.0, q_init, section.catch_point);
  };

  BallThrow& result = section.flight;
  const bool random = ball.has("random_seed");
  if (random == (ball.has("position") || ball.has("velocity"))) {
    ball.fail("", "give either position and velocity, or random_seed");
  }
  BallState state;
  if (random) {
    const int seed = ball.getInt("random_seed");
    result.random_seed = seed;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (result.draws = 1; result.draws <= kMaxDraws; ++result.draws) {
      state = drawThrow(rng, section.parameters.gravity);
      section.plan = plan(state);
      if (section.plan.catchable) break;
    }
    if (!section.plan.catchable) {
      ball.fail("random_seed", "no catchable throw in " + std::to_string(kMaxDraws) + " draws");
    }
  } else {
    state.position = vector3(ball, "position");
    state.velocity = vector3(ball, "velocity");
    section.plan = plan(state);
    if (require_catchable && !section.plan.catchable) ball.fail("", "the throw is not catchable: " + section.plan.reason);
  }
  result.position = state.position;
  result.velocity = state.velocity;
  result.catch_point = section.plan.point.catch_point;
  result.t_catch = section.plan.point.time_remaining;
  return section;
}

const std::vector<ConfigKey>& ballConfigKeys() {
  static const std::vector<ConfigKey> keys = {
      {"ball", "map", "none", "", "a thrown ball: path.q_catch and problem.t_catch come from its catch point"},
      {"ball.position", "list of numbers", "required without random_seed", "m", "ball position at t = 0, base frame"},
      {"ball.velocity", "list of numbers", "required without random_seed", "m/s", "ball velocity at t = 0"},
      {"ball.random_seed", "integer", "none", "", "instead of position/velocity: a random catchable throw from this seed"},
      {"ball.drag", "boolean", "false", "", "quadratic air drag in the flight model"},
      {"ball.workspace_radius", "number", "the robot's workspace_sphere", "m", "radius of the catch sphere about its centre"},
      {"ball.tool_offset", "number", "0", "m", "tool tip distance from the flange along tool0's z axis"},
      {"ball.ground_height", "number", "0", "m", "the floor: a ball reaching it first is not catchable"},
  };
  return keys;
}

}  // namespace catchopt::experiments
