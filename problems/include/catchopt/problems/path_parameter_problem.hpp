#pragma once
// PathParameterProblem: the base class of the path-parameter NLPs (time,
// energy, time-energy; see path_parameter_data.hpp for the discretization).
//
// Concrete problems differ in how they lay out their variables (the device
// that handles sqrt(b) at b = 0, for example), so every one of them maps its
// variable vector to and from the physical unknowns (a, b). Backends that
// work on the structure itself (reachability) and the verifier use only
// data(), pack() and unpack().

#include <Eigen/Core>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

class PathParameterProblem : public NonlinearProgram {
 public:
  /// The numbers this problem was built from.
  virtual const PathParameterData& data() const = 0;

  /// x from a (dim N - 1) and b (dim N); auxiliary variables are set to
  /// their consistent values (e.g. e_i = sqrt(b_i)). Returns dim numVariables().
  virtual Eigen::VectorXd pack(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b) const = 0;
  /// pack() into x (dim numVariables()), without allocating.
  virtual void packInto(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                        Eigen::Ref<Eigen::VectorXd> x) const = 0;
  /// a (dim N - 1) and b (dim N) from x (dim numVariables()).
  virtual void unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const = 0;

  /// Replaces every number of the problem by data's, keeping its structure
  /// (N, joints, which limits, boundary values and T_catch exist, the
  /// objective): the online loop's in-place update, which allocates
  /// nothing. Returns false and changes nothing if data's structure differs
  /// (or its boundary values break the velocity limits): build a new
  /// problem then. data must be valid (validatePathParameterData).
  virtual bool update(const PathParameterData& data) = 0;
};

}  // namespace catchopt
