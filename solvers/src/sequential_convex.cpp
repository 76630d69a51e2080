// Sequential convex programming for viscous friction (sequential_convex.hpp).
#include "catchopt/solvers/sequential_convex.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/viscous_friction.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt {

bool SequentialConvexOptions::IsValid(std::string* error) const {
  const auto fail = [error](const char* message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(std::isfinite(b_tolerance) && b_tolerance > 0.0)) return fail("b_tolerance must be a finite number > 0");
  if (!(std::isfinite(objective_tolerance) && objective_tolerance > 0.0)) {
    return fail("objective_tolerance must be a finite number > 0");
  }
  if (stationary_after_steps < 1) return fail("stationary_after_steps must be >= 1");
  return true;
}

namespace {
SequentialConvexStep stepOf(const SolveResult& result, double change) {
  return {result.status, result.objective_value, change, result.iterations};
}
}  // namespace

SequentialConvexResult solveSequentialConvex(const PathParameterData& data, const PathObjectiveSpec& objective,
                                             const PathProblemOptions& problem_options, Solver& solver,
                                             const SequentialConvexOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw InputError("sequential convex options: " + error);
  SequentialConvexResult out;
  PathParameterData coulomb = data;
  coulomb.friction = Friction::kCoulomb;
  out.problem = makePathParameterProblem(coulomb, objective, problem_options);
  out.result = solver.solve(*out.problem);
  out.steps.push_back(stepOf(out.result, 0.0));
  if (!data.hasViscousFriction()) {
    out.converged = out.result.isOptimal();
    return out;
  }
  if (!out.result.isOptimal()) return out;
  Eigen::VectorXd a, b;
  out.problem->unpack(out.result.x, a, b);
  PathParameterData step = data;
  setViscousReference(step, b);
  out.problem = makePathParameterProblem(step, objective, problem_options);
  Eigen::VectorXd x0;  // the previous step's solution: feasible for the next (exact rows there)
  for (int k = 0; k < options.max_iterations; ++k) {
    SolveResult result = solver.solve(*out.problem, x0.size() == out.problem->numVariables() ? x0 : Eigen::VectorXd());
    if (!result.isOptimal()) {
      out.steps.push_back(stepOf(result, 0.0));
      // Keep the last feasible step if there is one; else this failure.
      if (k == 0) out.result = result;
      return out;
    }
    out.problem->unpack(result.x, a, b);
    const double change = (b - step.viscous_reference).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
    const double previous_objective = out.steps.empty() ? result.objective_value : out.steps.back().objective;
    const bool stationary = k + 1 >= options.stationary_after_steps &&
                            std::abs(result.objective_value - previous_objective) <=
                                options.objective_tolerance * std::max(1.0, std::abs(result.objective_value));
    out.steps.push_back(stepOf(result, change));
    x0 = result.x;
    out.result = std::move(result);
    // Linearize at the solution: it stays feasible (tangent and chords exact there).
    setViscousReference(step, b);
    out.problem->update(step);
    if (change <= options.b_tolerance || stationary) {
      out.converged = true;
      out.result.objective_value = out.problem->objective(out.result.x);
      return out;
    }
  }
  out.result.objective_value = out.problem->objective(out.result.x);
  out.result.status = SolveStatus::kIterationLimit;
  out.result.message = "sequential convex programme: b still moving after " +
                       std::to_string(options.max_iterations) + " steps";
  return out;
}

}  // namespace catchopt
