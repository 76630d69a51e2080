#pragma once
// NonlinearProgram: the solver-agnostic description every backend reads.
//
//   min_x  f(x)   s.t.  x_L <= x <= x_U,   g_L <= g(x) <= g_U
//
// with exact first and second derivatives in sparse triplet form. As in
// Ipopt's TNLP, each sparse structure is stated once (jacobianStructure(),
// hessianStructure()) and values are later filled in the same order. A
// backend that needs dense matrices scatters the triplets itself.
//
// Where f is a sum of squares, f(x) = 1/2 sum_k r_k(x)^2 (or a scaled form:
// see residualScale()), the problem also offers the residuals r and their
// sparse Jacobian, so a least-squares backend (Ceres) can use Gauss-Newton.
//
// Equality constraints are rows with g_L == g_U; a bound with |value| >=
// kInfinity is absent.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace catchopt {

/// Bounds at or beyond this magnitude mean "no bound" (Ipopt's default
/// nlp_upper_bound_inf is 1e19; we use the same).
inline constexpr double kInfinity = 1e19;

/// Row/column indices of the non-zeros of a sparse matrix, in the fixed order
/// in which the matching values are written. 0-based.
struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;
  int size() const { return static_cast<int>(rows.size()); }
};

/// What kind of objective a problem has, so backends can declare what they
/// accept and refuse the rest clearly.
enum class ObjectiveKind {
  kGeneral,      ///< smooth, no special form
  kLeastSquares  ///< f = residualScale() * 1/2 sum r_k^2, residual form available
};

class PathParameterProblem;  // path_parameter_problem.hpp
enum class PathObjective;    // path_parameter_data.hpp

/// The structure a problem has beyond the NLP form, for backends that
/// exploit one (the reachability backend solves path-parameter problems by
/// their (a, b) structure, not as an NLP).
enum class ProblemFamily {
  kGeneral,       ///< nothing beyond the NLP
  kPathParameter  ///< a PathParameterProblem: a = s'', b = s'^2 on a grid of s
};

inline constexpr const char* toString(ProblemFamily family) {
  return family == ProblemFamily::kPathParameter ? "path_parameter" : "general";
}

/// What structure() declares. The typed accessor path_parameter is how a
/// backend reaches the path-parameter data, so none needs a dynamic_cast.
struct ProblemStructure {
  ProblemFamily family = ProblemFamily::kGeneral;
  /// kPathParameter only: the objective (time, energy, time-energy).
  PathObjective path_objective{};
  /// kPathParameter only: this problem as a PathParameterProblem, else nullptr.
  const PathParameterProblem* path_parameter = nullptr;
};

class NonlinearProgram {
 public:
  virtual ~NonlinearProgram() = default;

  /// A short name for messages and result records, e.g. "path_parameter/energy".
  virtual std::string name() const = 0;

  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;

  /// x_L, x_U: dim numVariables(). g_L, g_U: dim numConstraints().
  virtual void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const = 0;
  virtual void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const = 0;
  /// Why no point can satisfy this program, known before any solve (e.g. a
  /// fixed boundary value above the bound its limits put on that variable);
  /// empty if none is known. Solver::solve() and every session return
  /// SolveStatus::kInfeasible with this message without calling the backend.
  virtual const std::string& knownInfeasibility() const;

  /// A starting point inside the variable bounds: dim numVariables().
  virtual void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const = 0;

  /// f(x).
  virtual double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const = 0;
  /// grad f(x): dim numVariables().
  virtual void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> gradient) const = 0;
  /// g(x): dim numConstraints().
  virtual void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const = 0;

  /// Structure of the constraint Jacobian dg/dx (numConstraints() x numVariables()).
  virtual const SparsityPattern& jacobianStructure() const = 0;
  /// values: dim jacobianStructure().size(), in the structure's order.
  virtual void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const = 0;

  /// Structure of the Hessian of the Lagrangian, lower triangle only (row >= col).
  virtual const SparsityPattern& hessianStructure() const = 0;
  /// values of objective_factor * hess f + sum_k multipliers_k * hess g_k,
  /// dim hessianStructure().size(); multipliers: dim numConstraints().
  virtual void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                             const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                             Eigen::Ref<Eigen::VectorXd> values) const = 0;

  /// Per constraint row: true if g_k is affine in x (its Hessian is zero).
  /// Backends use it to pick a formulation; the default says "none".
  virtual std::vector<bool> linearConstraints() const { return std::vector<bool>(numConstraints(), false); }

  /// The problem's structure; the default says "a general NLP".
  virtual ProblemStructure structure() const { return {}; }

  // ---- Residual form (only where objectiveKind() == kLeastSquares) ----

  virtual ObjectiveKind objectiveKind() const { return ObjectiveKind::kGeneral; }
  /// f(x) = residualScale() * 1/2 * sum_k r_k(x)^2.
  virtual double residualScale() const { return 1.0; }
  virtual int numResiduals() const { return 0; }
  /// r(x): dim numResiduals().
  virtual void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const;
  /// Structure of dr/dx (numResiduals() x numVariables()).
  virtual const SparsityPattern& residualJacobianStructure() const;
  virtual void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::VectorXd> values) const;
};

}  // namespace catchopt
