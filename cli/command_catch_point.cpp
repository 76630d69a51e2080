// catchopt catch-point --ball-pos x,y,z --ball-vel u,v,w [--q-current ...]
//   [--workspace-radius R] [--tool-offset D] [--drag] [--robot FILE] [--json]
// The report's catch-point heuristic for a ball thrown at t = 0 from the
// given state, and the IK solutions for the catch pose.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/robot_description.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "command.hpp"
#include "command_support.hpp"
#include "vector_arguments.hpp"

namespace catchopt::cli {
namespace {

struct CatchPointArguments {
  std::string ball_position;
  std::string ball_velocity;
  std::string q_current;
  std::optional<double> workspace_radius;  ///< default: the robot's workspace sphere
  double tool_offset = 0.0;
  bool drag = false;
  std::string robot = "irb120";
  std::string config;
  bool json = false;
};

// --config FILE: the robot, ball and (for q_current) path.q_init of a
// configuration file; the flags for the throw are then not given.
CatchPlan planFromConfig(const CatchPointArguments& args, const Model& model, const RobotDescription& robot) {
  if (!args.ball_position.empty() || !args.ball_velocity.empty() || args.workspace_radius || args.drag) {
    throw InputError("--config: the throw and catch-point options come from the file's ball section");
  }
  const experiments::ConfigDocument document = experiments::loadConfig(args.config);
  document.require({"ball"}, "catch-point");
  Eigen::VectorXd q_current = Eigen::VectorXd::Zero(model.nq);
  if (!args.q_current.empty()) {
    q_current = parseVectorArgument(args.q_current, "--q-current", model.nq);
  } else if (document.has("path")) {
    q_current = experiments::readPathConfig(document.section("path"), document.baseDir()).start();
  }
  return experiments::readBallSection(document.section("ball"), robot, q_current).plan;
}

CatchPlan planFromFlags(const CatchPointArguments& args, const Model& model, const RobotDescription& robot,
                        const InverseKinematics& ik) {
  Data data(model);
  if (args.ball_position.empty() || args.ball_velocity.empty()) throw InputError("--ball-pos and --ball-vel (or --config) are required");
  BallState start;
  start.position = parseVectorArgument(args.ball_position, "--ball-pos", 3);
  start.velocity = parseVectorArgument(args.ball_velocity, "--ball-vel", 3);
  if (start.velocity.norm() == 0.0) throw InputError("--ball-vel: the ball's velocity is zero (no throw to catch)");
  BallParameters parameters;
  parameters.drag_enabled = args.drag;
  const BallTrajectory flight(start, parameters);
  const Eigen::VectorXd q_current =
      args.q_current.empty() ? Eigen::VectorXd::Zero(model.nq) : parseVectorArgument(args.q_current, "--q-current", model.nq);
  CatchPointOptions options = robot.catchPointOptions();
  if (args.workspace_radius) options.workspace_radius = *args.workspace_radius;
  options.tool_offset = args.tool_offset;
  return planCatch(model, data, ik, flight, 0.0, q_current, options);
}

void runCatchPoint(const CatchPointArguments& args) {
  RobotDescription robot;
  if (!args.config.empty()) {
    robot = experiments::robotFromConfig(experiments::loadConfig(args.config));
  } else {
    robot = experiments::resolveRobot(args.robot, "");
  }
  (void)robot.workspaceSphere();  // refused with the robot's name before any work
  const Model model = robot.loadModel();
  const auto ik = makeInverseKinematics(model);
  const CatchPlan plan = args.config.empty() ? planFromFlags(args, model, robot, *ik) : planFromConfig(args, model, robot);
  const CatchPoint& point = plan.point;
  const bool has_point = point.catchable;
  nlohmann::json solutions = nlohmann::json::array();
  for (const auto& solution : plan.ik.solutions) solutions.push_back(vectorJson(solution));
  nlohmann::json out = {
      {"catchable", plan.catchable},
      {"reason", plan.reason},
      {"entry_point", has_point ? vectorJson(point.entry_point) : nlohmann::json(nullptr)},
      {"t_entry", has_point ? nlohmann::json(point.t_entry) : nlohmann::json(nullptr)},
      {"catch_point", has_point ? vectorJson(point.catch_point) : nlohmann::json(nullptr)},
      {"t_catch", has_point ? nlohmann::json(point.t_catch) : nlohmann::json(nullptr)},
      {"time_remaining", has_point ? nlohmann::json(point.time_remaining) : nlohmann::json(nullptr)},
      {"t_nearest_unclamped", has_point ? nlohmann::json(point.t_nearest) : nlohmann::json(nullptr)},
      {"clamped", has_point && point.clamped},
      {"q_catch", plan.catchable ? vectorJson(plan.q_catch) : nlohmann::json(nullptr)},
      {"ik_solver", ik->name()},
      {"ik_solutions", solutions},
  };
  if (args.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << std::setprecision(6);
  std::cout << "catchable: " << (plan.catchable ? "yes" : "no") << (plan.reason.empty() ? "" : " (" + plan.reason + ")")
            << "\n";
  if (!has_point) return;
  std::cout << "entry point C   " << point.entry_point.transpose() << " m at t = " << point.t_entry << " s\n"
            << "catch point     " << point.catch_point.transpose() << " m at t = " << point.t_catch << " s"
            << (point.clamped ? " (t_N clamped to the workspace)" : "") << "\n";
  if (plan.catchable) {
    std::cout << "q_catch         " << plan.q_catch.transpose() << " rad\n"
              << plan.ik.solutions.size() << " IK solutions within the joint limits (" << ik->name() << ")\n";
  }
}

void setupCatchPoint(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "catch-point", "Catch point (report's heuristic) and IK for a thrown ball", &runCatchPoint);
  command->add_option("--ball-pos", args->ball_position, "Ball position at t = 0, x,y,z [m]");
  command->add_option("--ball-vel", args->ball_velocity, "Ball velocity at t = 0, u,v,w [m/s]");
  command->add_option("--config", args->config,
                      "Configuration file with a ball section (robot, throw, catch-point options; q_current = path.q_init)");
  command->add_option("--q-current", args->q_current, "Current joint configuration [rad] (default: zeros)");
  command->add_option("--workspace-radius", args->workspace_radius,
                      "Workspace sphere radius about the shoulder [m] (default: the robot's)");
  command->add_option("--tool-offset", args->tool_offset, "Tool tip distance along tool0 z [m]")->capture_default_str();
  command->add_flag("--drag", args->drag, "Quadratic air drag in the flight model");
  command->add_option("--robot", args->robot,
                      "Robot name (robots/NAME/NAME.yaml), robot YAML or URDF")
      ->capture_default_str();
  addJsonFlag(command, args->json);
}

const CommandRegistrar registrar(40, &setupCatchPoint);

}  // namespace
}  // namespace catchopt::cli
