#pragma once
// PathParameterProblem: the base class of the path-parameter NLPs (time,
// energy, time-energy; see path_parameter_data.hpp for the discretization).
//
// Concrete problems differ in how they lay out their variables (the device
// that handles sqrt(b) at b = 0, for example), so every one of them maps its
// variable vector to and from the physical unknowns (a, b). Backends that
// work on the structure itself (reachability) and the verifier use only
// data(), objectiveSpec(), pathConstraints(), pack() and unpack().
//
// Setup once, update many times (as OSQP's osqp_update_*): update() replaces
// every number of the problem and keeps its structure (variables, rows,
// sparsity patterns), so a backend that analysed the structure once can go on
// with the new numbers.

#include <Eigen/Core>

#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

class PathParameterProblem : public NonlinearProgram {
 public:
  /// The numbers this problem was built from.
  virtual const PathParameterData& data() const = 0;
  /// What this problem minimizes.
  virtual const PathObjectiveSpec& objectiveSpec() const = 0;
  /// The constraint kinds of this problem, in row order (the verifier and the
  /// reachability analysis loop over the same objects).
  virtual const PathConstraintSet& pathConstraints() const = 0;

  /// Replaces every number (coefficients, limits, s_begin / ds, b_init,
  /// b_end, t_catch) with data's, keeping the structure. Returns false, and
  /// leaves the problem unchanged, if data's structure differs: N, nq, which
  /// constraint kinds emit rows or bounds, whether b_end and t_catch are set.
  /// Throws InputError, leaving the problem unchanged, where the constructor
  /// would (malformed data). A b_init or b_end above its point's speed bound
  /// is no error: knownInfeasibility() says so and every solve returns
  /// kInfeasible. Allocates nothing (but the message of an infeasible one).
  virtual bool update(const PathParameterData& data) = 0;

  /// x from a (dim N - 1) and b (dim N); auxiliary variables are set to
  /// their consistent values (e.g. e_i = sqrt(b_i)). Returns dim numVariables().
  virtual Eigen::VectorXd pack(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b) const = 0;
  /// pack() into x (dim numVariables()), without allocating.
  virtual void packInto(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                        Eigen::Ref<Eigen::VectorXd> x) const = 0;
  /// a (dim N - 1) and b (dim N) from x (dim numVariables()).
  virtual void unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const = 0;
};

}  // namespace catchopt
