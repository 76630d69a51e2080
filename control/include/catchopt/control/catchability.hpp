#pragma once
// Whether a throw can be caught at all, whatever the controller: the
// definition the catch studies count their rates against.
//
// A throw is catchable from q_init (at rest, t = 0) when
//  1. its true flight enters the robot's workspace before it reaches the
//     floor and the catch-point heuristic finds a catch point on it
//     (core/ball/catch_point.hpp);
//  2. the inverse kinematics reaches the catch pose (core/ball/catch_plan.hpp);
//  3. the exact feasibility oracle (the reachability analysis, re-linearized
//     for viscous friction: solvers/reachability_analysis.hpp) finds the
//     catch problem feasible: the first path of the run, from q_init at rest
//     to the catch configuration at rest, within the flight time to the catch
//     point, under the robot's torque and joint speed limits on the whole
//     motion (the safe discretization).
// Nothing here runs the closed loop, the estimator or the plant: a throw the
// loop misses while it is catchable is the controller's miss.

#include <array>
#include <limits>
#include <string>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/core/ball/catch_plan.hpp"
#include "catchopt/core/enum_text.hpp"

namespace catchopt {

enum class CatchabilityStage {
  kCatchable,           ///< all three conditions hold
  kNoCatchPoint,        ///< 1 fails: no workspace entry before the floor
  kNoInverseKinematics, ///< 2 fails
  kInfeasible,          ///< 3 fails: the robot's limits cannot make it in time
};
constexpr std::array<EnumName<CatchabilityStage>, 4> enumNames(CatchabilityStage) {
  return {{{CatchabilityStage::kCatchable, "catchable"},
           {CatchabilityStage::kNoCatchPoint, "no_catch_point"},
           {CatchabilityStage::kNoInverseKinematics, "no_inverse_kinematics"},
           {CatchabilityStage::kInfeasible, "infeasible"}}};
}

struct CatchabilityOptions {
  /// Grid of the oracle's catch problem, >= 3. A finer grid only tightens
  /// the safe scheme's margins (results/discretization: +1.7 % in T at 50).
  int num_points = 50;

  bool IsValid(std::string* error) const;
};

struct Catchability {
  bool catchable = false;
  CatchabilityStage stage = CatchabilityStage::kNoCatchPoint;
  std::string reason;  ///< why not ("" when catchable)
  CatchPlan plan;      ///< the catch plan on the true flight from q_init
  /// Flight time to the catch point and the least motion time the oracle
  /// finds for the catch problem without the time limit [s] (NaN: none).
  double t_catch = std::numeric_limits<double>::quiet_NaN();
  double t_min = std::numeric_limits<double>::quiet_NaN();
};

/// Classifies config's throw (its ball, q_init, robot, catch-point options,
/// first-path slopes or first path, and the loop's friction model) by the
/// three conditions above. Throws InputError on malformed config only; an
/// uncatchable throw is a result.
Catchability classifyCatchability(const CatchSimulationConfig& config, const CatchabilityOptions& options = {});

}  // namespace catchopt
