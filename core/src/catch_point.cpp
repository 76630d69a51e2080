#include "catchopt/core/ball/catch_point.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "catchopt/core/error.hpp"

namespace catchopt {

bool CatchPointOptions::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (!workspace_centre.allFinite()) return fail("workspace centre must be finite");
  if (!(std::isfinite(workspace_radius) && workspace_radius > 0.0)) {
    return fail("workspace radius must be > 0 (the robot's workspace_sphere)");
  }
  if (!std::isfinite(ground_height)) return fail("ground height must be finite");
  if (!(std::isfinite(tool_offset) && tool_offset >= 0.0)) return fail("tool offset must be finite and >= 0");
  if (!(std::isfinite(horizon) && horizon > 0.0)) return fail("search horizon must be > 0");
  if (!(std::isfinite(search_step) && search_step > 0.0 && search_step <= horizon)) {
    return fail("search step must be in (0, horizon]");
  }
  return true;
}

namespace {
const Eigen::Matrix3d& toolRotationInFlange() {
  static const Eigen::Matrix3d rotation = Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitY()).matrix();
  return rotation;
}

// First time in (from.t, from.t + step] at which predicate holds, given it
// does not hold at from.t; bisection on the propagated flight to 1e-12 s.
BallState bisect(const BallTrajectory& flight, const BallState& from, double step,
                 const std::function<bool(const BallState&)>& predicate) {
  double low = 0.0;
  double high = step;
  while (high - low > 1e-12) {
    const double mid = 0.5 * (low + high);
    if (predicate(flight.propagate(from, mid))) {
      high = mid;
    } else {
      low = mid;
    }
  }
  return flight.propagate(from, high);
}
}  // namespace

Eigen::Isometry3d toolFromFlange(const Eigen::Isometry3d& flange) {
  Eigen::Isometry3d tool = flange;
  tool.linear() = flange.linear() * toolRotationInFlange();
  return tool;
}

Eigen::Isometry3d flangeFromTool(const Eigen::Isometry3d& tool) {
  Eigen::Isometry3d flange = tool;
  flange.linear() = tool.linear() * toolRotationInFlange().transpose();
  return flange;
}

namespace {

/// The workspace sphere and the ground plane of CatchPointOptions.
struct CatchRegion {
  const CatchPointOptions& options;
  bool inside(const BallState& x) const {
    return (x.position - options.workspace_centre).norm() <= options.workspace_radius;
  }
  // Below the ground plane; a ball thrown from the ground (z = 0 rising, the
  // report's throw) is in flight.
  bool grounded(const BallState& x) const { return x.position.z() < options.ground_height; }
};

/// Step 1, the entry point C: the first state inside the sphere within the
/// horizon. nullopt (with the reason set) when the ball lands first or
/// never enters.
std::optional<BallState> findEntry(const BallTrajectory& flight, const BallState& now, const CatchRegion& region,
                                   double t_end, CatchPoint& result) {
  const CatchPointOptions& options = region.options;
  BallState entry = now;
  bool entered = region.inside(now);
  while (!entered) {
    if (entry.t >= t_end) {
      result.reason = "the ball does not enter the workspace within " + std::to_string(options.horizon) + " s";
      return std::nullopt;
    }
    const double step = std::min(options.search_step, t_end - entry.t);
    const BallState next = flight.propagate(entry, step);
    if (region.grounded(next) || region.inside(next)) {
      const BallState hit =
          bisect(flight, entry, step, [&](const BallState& x) { return region.grounded(x) || region.inside(x); });
      if (region.grounded(hit) && !region.inside(hit)) {
        result.reason = "the ball reaches the ground before it enters the workspace";
        return std::nullopt;
      }
      entry = hit;
      entered = true;
    } else {
      entry = next;
    }
  }
  return entry;
}

/// Exit: the last state before the ball leaves the sphere or reaches the
/// ground, whichever comes first.
BallState findExit(const BallTrajectory& flight, const BallState& entry, const CatchRegion& region, double t_end) {
  const double step = region.options.search_step;
  BallState exit = entry;
  while (true) {
    const BallState next = flight.propagate(exit, step);
    auto leaves = [&](const BallState& x) { return region.grounded(x) || !region.inside(x); };
    if (leaves(next)) {
      exit = bisect(flight, exit, step, leaves);
      // The point just before the crossing is inside and above the ground.
      exit = flight.propagate(exit, -1e-12);
      break;
    }
    exit = next;
    if (exit.t > t_end + region.options.horizon) break;  // no gravity: stays inside
  }
  return exit;
}

/// Orientation: tool0 z against the ball, roll nearest the current tool0 x;
/// the tool tip at the ball.
Eigen::Isometry3d catchToolPose(const BallState& catch_state, const Eigen::Isometry3d& current_tool,
                                double tool_offset) {
  const Eigen::Vector3d z = -catch_state.velocity.normalized();
  Eigen::Vector3d x = current_tool.linear().col(0) - current_tool.linear().col(0).dot(z) * z;
  if (x.norm() < 1e-6) x = current_tool.linear().col(1) - current_tool.linear().col(1).dot(z) * z;
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = catch_state.position - tool_offset * z;
  return pose;
}

}  // namespace

CatchPoint computeCatchPoint(const BallTrajectory& flight, double t_now, const Eigen::Isometry3d& current_flange,
                             const CatchPointOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("catch point: " + error);
  if (!std::isfinite(t_now)) throw InputError("catch point: t_now must be finite");
  if (!current_flange.matrix().allFinite()) throw InputError("catch point: current flange pose must be finite");
  const BallState now = flight.stateAt(t_now);
  if (now.velocity.norm() == 0.0) throw InputError("catch point: the ball's velocity is zero (no flight to catch)");

  const CatchRegion region{options};
  CatchPoint result;
  if (region.grounded(now) || (now.position.z() <= options.ground_height && now.velocity.z() <= 0.0)) {
    result.reason = "the ball is at or below the ground plane at t_now";
    return result;
  }
  const double t_end = t_now + options.horizon;
  const std::optional<BallState> entered = findEntry(flight, now, region, t_end, result);
  if (!entered) return result;
  const BallState& entry = *entered;
  result.t_entry = entry.t;
  result.entry_point = entry.position;
  result.entry_velocity = entry.velocity;
  const double speed_squared = entry.velocity.squaredNorm();
  if (!(speed_squared > 1e-18)) throw InputError("catch point: the ball's velocity at the workspace entry is zero");

  const BallState exit = findExit(flight, entry, region, t_end);
  result.t_exit = exit.t;
  result.exit_by_ground = region.grounded(flight.propagate(exit, 2e-12));

  // 2.-3. Nearest point to the tool tip on the line through C (report's t_N).
  const Eigen::Isometry3d current_tool = toolFromFlange(current_flange);
  const Eigen::Vector3d tip = current_tool.translation() + options.tool_offset * current_tool.linear().col(2);
  result.t_nearest = entry.velocity.dot(tip - entry.position) / speed_squared;
  result.t_offset = std::clamp(result.t_nearest, 0.0, result.t_exit - result.t_entry);
  result.clamped = result.t_offset != result.t_nearest;

  // 4. The catch point on the real predicted flight.
  const BallState catch_state = flight.propagate(entry, result.t_offset);
  result.t_catch = catch_state.t;
  result.time_remaining = catch_state.t - t_now;
  result.catch_point = catch_state.position;
  result.ball_velocity = catch_state.velocity;
  result.tool_pose = catchToolPose(catch_state, current_tool, options.tool_offset);
  result.flange_pose = flangeFromTool(result.tool_pose);
  result.catchable = true;
  return result;
}

}  // namespace catchopt
