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
#include "catchopt/experiments/robot_description.hpp"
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
  std::string robot = "default";
  bool json = false;
};

void runCatchPoint(const CatchPointArguments& args) {
  const RobotDescription robot = experiments::resolveRobot(args.robot, "");
  (void)robot.workspaceSphere();  // refused with the robot's name before any work
  const Model model = robot.loadModel();
  Data data(model);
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
  const auto ik = makeInverseKinematics(model);
  const CatchPlan plan = planCatch(model, data, *ik, flight, 0.0, q_current, options);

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
  command->add_option("--ball-pos", args->ball_position, "Ball position at t = 0, x,y,z [m]")->required();
  command->add_option("--ball-vel", args->ball_velocity, "Ball velocity at t = 0, u,v,w [m/s]")->required();
  command->add_option("--q-current", args->q_current, "Current joint configuration [rad] (default: zeros)");
  command->add_option("--workspace-radius", args->workspace_radius,
                      "Workspace sphere radius about the shoulder [m] (default: the robot's)");
  command->add_option("--tool-offset", args->tool_offset, "Tool tip distance along tool0 z [m]")->capture_default_str();
  command->add_flag("--drag", args->drag, "Quadratic air drag in the flight model");
  command->add_option("--robot", args->robot,
                      "Robot description (robots/<name>/<name>.yaml) or URDF; default: the shipped IRB 120")
      ->capture_default_str();
  addJsonFlag(command, args->json);
}

const CommandRegistrar registrar(40, &setupCatchPoint);

}  // namespace
}  // namespace catchopt::cli
