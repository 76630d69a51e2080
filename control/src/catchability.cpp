// The controller-independent catchability of a throw (catchability.hpp).
#include "catchopt/control/catchability.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "catchopt/core/error.hpp"
#include "catchopt/core/kinematics/inverse_kinematics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt {

bool CatchabilityOptions::IsValid(std::string* error) const {
  if (num_points < 3) {
    if (error) *error = "catchability: num_points must be >= 3";
    return false;
  }
  return true;
}

namespace {

// The run's first path to the catch configuration: the configured one, or
// the loop's cubic with the configured slopes (the chord where empty).
std::shared_ptr<const GeometricPath> firstPath(const CatchSimulationConfig& config, const Eigen::VectorXd& q_init,
                                               const Eigen::VectorXd& q_catch) {
  if (config.first_path) return config.first_path;
  const Eigen::VectorXd chord = q_catch - q_init;
  return std::make_shared<CubicPath>(q_init, q_catch, config.dq_start.size() ? config.dq_start : chord,
                                     config.dq_end.size() ? config.dq_end : chord);
}

// Condition 3: the oracle on the catch problem from rest to rest within
// t_catch, the robot's limits, the loop's friction model, the safe scheme.
void checkFeasible(const Model& model, const GeometricPath& path, const CatchSimulationConfig& config,
                   const CatchabilityOptions& options, Catchability& out) {
  Data data(model);
  PathParameterSettings settings;
  settings.num_points = options.num_points;
  settings.b_init = 0.0;
  settings.b_end = 0.0;
  settings.velocity_limits = true;
  settings.discretization = Discretization::kSafe;
  settings.friction = config.loop.friction;
  const PathParameterData problem = buildPathParameterData(model, data, path, settings);
  const TimeOptimalProfile profile = computeRelinearizedTimeOptimalProfile(problem);
  if (profile.report.feasible && std::isfinite(profile.duration)) out.t_min = profile.duration;
  char text[256];
  if (!profile.report.feasible) {
    out.stage = CatchabilityStage::kInfeasible;
    out.reason = "the catch problem is infeasible under the robot's limits: " + profile.report.message;
  } else if (!(out.t_min <= out.t_catch)) {
    out.stage = CatchabilityStage::kInfeasible;
    std::snprintf(text, sizeof text,
                  "the robot's limits need %.4g s for the first path, the ball arrives after %.4g s", out.t_min,
                  out.t_catch);
    out.reason = text;
  } else {
    out.stage = CatchabilityStage::kCatchable;
    out.catchable = true;
  }
}

}  // namespace

Catchability classifyCatchability(const CatchSimulationConfig& config, const CatchabilityOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw InputError(error);
  const Model model = config.robot.urdf_path.empty() ? loadUrdf(defaultRobotPath()) : config.robot.loadModel();
  if (config.q_init.size() != model.nq || !config.q_init.allFinite())
    throw InputError("catchability: q_init must be finite, dim " + std::to_string(model.nq));
  const BallTrajectory truth(config.ball, config.ball_parameters);
  Catchability out;
  std::shared_ptr<const GeometricPath> path;
  if (config.first_path && config.path_fixes_end && !config.moving) {
    // The path's end is the catch: the ball must pass within the catch radius.
    Eigen::VectorXd q_end(model.nq), dq(model.nq), ddq(model.nq);
    config.first_path->evaluate(1.0, q_end, dq, ddq);
    CatchPointOptions point_options = config.catch_point;
    point_options.tool_offset = config.loop.tool_offset;
    const PathEndCatch end = pathEndCatch(model, q_end, truth, point_options);
    if (end.distance > config.loop.catch_radius) {
      out.stage = CatchabilityStage::kNoCatchPoint;
      out.reason = "the ball passes " + std::to_string(end.distance) + " m from the path's end";
      return out;
    }
    out.t_catch = end.target.t_catch;
    path = config.first_path;
  } else {
    Data data(model);
    const auto ik = makeInverseKinematics(model);
    out.plan = planCatch(model, data, *ik, truth, 0.0, config.q_init, config.catch_point);
    if (!out.plan.point.catchable) {
      out.stage = CatchabilityStage::kNoCatchPoint;
      out.reason = out.plan.reason;
      return out;
    }
    if (!out.plan.catchable) {
      out.stage = CatchabilityStage::kNoInverseKinematics;
      out.reason = out.plan.reason;
      return out;
    }
    out.t_catch = out.plan.point.time_remaining;
    // A path fixing its own end is left for a quartic at the first estimate
    // when the catch point moves: the loop's chord cubic stands for it.
    path = config.path_fixes_end ? firstPath(CatchSimulationConfig{}, config.q_init, out.plan.q_catch)
                                 : firstPath(config, config.q_init, out.plan.q_catch);
  }
  checkFeasible(model, *path, config, options, out);
  return out;
}

}  // namespace catchopt
