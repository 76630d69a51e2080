#pragma once
// Sequential convex programming for viscous friction (Debrouwere et al.
// 2013): the torque rows bound fv sqrt(b) linearly around a reference
// profile (problems/viscous_friction.hpp), conservative and exact at the
// reference; the programme solves, moves the reference to the solution and
// solves again until b stops moving. The first reference is the optimum of
// the same problem without the viscous term. Every step is a problem of the
// usual form (linear rows), so any backend solves it.

#include <memory>
#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/solve_result.hpp"

namespace catchopt {

class Solver;

struct SequentialConvexOptions {
  /// Convex steps after the Coulomb-only start, >= 1.
  int max_iterations = 30;
  /// Stop when max_i |b_i - b_ref_i| <= b_tolerance max(1, max_i b_i), > 0.
  double b_tolerance = 1e-7;
  /// From step stationary_after_steps on, also stop when the objective moved
  /// by at most objective_tolerance max(1, |f|) over the last step: a backend
  /// whose own precision is coarser than b_tolerance (ipm's b wanders by
  /// ~5e-7 relative around the optimum) would otherwise cycle to
  /// max_iterations at an objective that no longer changes (near the
  /// optimum the objective is quadratic in the b error). > 0, >= 1.
  double objective_tolerance = 1e-10;
  int stationary_after_steps = 10;

  bool IsValid(std::string* error) const;
};

struct SequentialConvexStep {
  SolveStatus status = SolveStatus::kSolverError;
  double objective = 0.0;     ///< of the step's problem (at its reference)
  double max_b_change = 0.0;  ///< relative, against the step's reference
  int solver_iterations = 0;
};

struct SequentialConvexResult {
  /// The problem linearized at the returned profile (its rows are exact
  /// there): verify the result against it.
  std::unique_ptr<PathParameterProblem> problem;
  SolveResult result;                       ///< of the last step, x in problem's layout
  std::vector<SequentialConvexStep> steps;  ///< [0]: the Coulomb-only start
  bool converged = false;
};

/// Solves min objective over data with solver. kCoulomb data: one solve.
/// kCoulombViscous: the Coulomb-only start, then convex steps until the
/// tolerance or max_iterations (result.status kIterationLimit then, with
/// its last feasible x). A step that fails ends the programme with its status.
SequentialConvexResult solveSequentialConvex(const PathParameterData& data, const PathObjectiveSpec& objective,
                                             const PathProblemOptions& problem_options, Solver& solver,
                                             const SequentialConvexOptions& options = {});

}  // namespace catchopt
