#pragma once
// An independent check of a path-parameter solution, whichever backend
// returned it: from the physical unknowns a (dim N - 1) and b (dim N) alone it
// recomputes the torques, the dynamics residual, T and E with the exact
// sqrt(b) (no device), and compares them with PathParameterData's limits.
//
// The midpoint collocation imposes the torque limits at the interval
// midpoints only; the torque at the grid points is reported as a diagnostic
// (the report's "positive feedback" mechanism: tau is nonlinear in s between
// midpoints). max_torque_violation_dense resamples the motion as the problem
// interpolates it (b linear in s, a_i constant on interval i) at the data's
// dense samples (PathParameterData::dense_samples per interval) with the
// coefficients m, c, g evaluated from the path there. With
// Discretization::kSafe, whose rows claim the limits on the whole interval,
// a dense violation above VerificationTolerances::torque_dense_relative fails
// the solution; with kMidpoint it is a diagnostic.
//
// The limits are checked by looping over the problem's constraint objects
// (constraint.hpp): each kind recomputes its violation from (a, b), so a new
// kind is verified the day it is added.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>

#include <vector>

#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/problems/solve_result.hpp"

namespace catchopt {

struct VerificationTolerances {
  /// Largest torque-limit violation at the midpoints, relative to
  /// max(|tau_min_j|, |tau_max_j|). Ipopt's default constr_viol_tol is 1e-4
  /// absolute; 1e-6 relative is tighter than that for our limits (> 1 Nm)
  /// only where a solver stops early.
  double torque_relative = 1e-6;
  /// Largest |b_{i+1} - b_i - 2 a_i ds| and boundary error |b_0 - b_init|,
  /// |b_{N-1} - b_end|, in 1/s^2.
  double dynamics = 1e-7;
  /// b_i >= -this (an interior-point solver may return b = -1e-12 at b_end = 0).
  double negative_b = 1e-8;
  /// Relative violation of velocity, acceleration and T_catch limits.
  double limit_relative = 1e-6;
  /// Largest torque excess on the dense resampling, relative to
  /// max(|tau_min_j|, |tau_max_j|); checked with Discretization::kSafe only.
  double torque_dense_relative = 1e-6;

  bool IsValid(std::string* error) const;
};

/// The worst violation of one constraint kind over the whole solution.
struct ConstraintCheck {
  std::string name;            ///< PathConstraint::name()
  double max_violation = 0.0;  ///< in the kind's own units
  double max_relative_violation = 0.0;
  bool report_absolute = false;  ///< figures() has max_<name>_violation too
};

struct PathVerification {
  Eigen::MatrixXd tau_mid;   ///< nq x (N - 1): torque at s_{i+1/2}
  /// nq x N: torque at s_i with the acceleration of the interval that starts
  /// there (a_{N-2} at the last point). The violation figures below take the
  /// worse of both one-sided values (a is piecewise constant).
  Eigen::MatrixXd tau_grid;
  Eigen::VectorXd dt;        ///< N - 1 interval times, exact for constant a

  double max_torque_violation = 0.0;           ///< Nm, midpoints (0: within limits)
  double max_relative_torque_violation = 0.0;  ///< per joint / max(|tau_min_j|, |tau_max_j|)
  double max_grid_torque_violation = 0.0;      ///< Nm, grid points (diagnostic only)
  double max_relative_grid_torque_violation = 0.0;
  /// The largest relative torque excess max_j (excess_j / max(|tau_min_j|,
  /// |tau_max_j|)) over the dense resampling (the file comment); NaN where
  /// the data has no dense samples.
  double max_torque_violation_dense = std::numeric_limits<double>::quiet_NaN();
  double s_torque_violation_dense = std::numeric_limits<double>::quiet_NaN();  ///< s of that worst sample
  double min_b = std::numeric_limits<double>::quiet_NaN();
  double max_dynamics_residual = 0.0;  ///< max |b_{i+1} - b_i - 2 a_i ds|
  double boundary_residual = 0.0;      ///< max(|b_0 - b_init|, |b_{N-1} - b_end|)
  double max_relative_velocity_violation = 0.0;      ///< 0 without limits
  /// The largest relative joint speed excess max_j (|q'_j(s)| sqrt(b(s)) -
  /// qd_max_j) / qd_max_j over a dense resampling of the motion (data.dq_dense,
  /// >= 10 points per interval, b linear in s on each): the speed the motion
  /// really has between the grid points. Above limit_relative it fails the
  /// check. 0 without velocity limits.
  double max_velocity_violation_dense = 0.0;
  double max_relative_acceleration_violation = 0.0;  ///< 0 without limits
  double duration = std::numeric_limits<double>::quiet_NaN();  ///< T [s] (inf if b_i = b_{i+1} = 0)
  double energy = std::numeric_limits<double>::quiet_NaN();    ///< E [s]
  double objective = std::numeric_limits<double>::quiet_NaN(); ///< T, E or T + gamma E per the objective
  double t_catch_violation = 0.0;  ///< max(0, T - limit) [s] over the kinds that limit T (T_catch)
  /// One entry per interval or point constraint kind, in the set's order.
  /// The built-in kinds also fill the named fields above (torque, velocity,
  /// acceleration).
  std::vector<ConstraintCheck> constraint_checks;

  bool passed = false;
  std::string failure;  ///< first failed check, one line; empty if passed

  /// The scalar figures by name (for result records and JSON output).
  std::map<std::string, double> figures() const;
};

/// a: dim data.numIntervals(), b: dim data.num_points; every kind of
/// constraints is checked, objective says what verification.objective is.
/// Throws std::invalid_argument on wrong sizes; non-finite entries fail the
/// check.
PathVerification verifyPathSolution(const PathConstraintSet& constraints, const PathParameterData& data,
                                    const PathObjectiveSpec& objective, const Eigen::VectorXd& a,
                                    const Eigen::VectorXd& b, const VerificationTolerances& tolerances = {});
/// The same into v: its matrices and check list are reused, so once they
/// have their sizes nothing is allocated unless a check fails and its
/// message is written (the online loop verifies every sample).
void verifyPathSolution(const PathConstraintSet& constraints, const PathParameterData& data,
                        const PathObjectiveSpec& objective, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const VerificationTolerances& tolerances, PathVerification& v);
/// The same with defaultPathConstraints().
PathVerification verifyPathSolution(const PathParameterData& data, const PathObjectiveSpec& objective,
                                    const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                    const VerificationTolerances& tolerances = {});

/// Verifies result.x (unpacked by problem, against problem's constraints and
/// objective) and: stores the figures in
/// result.diagnostics (prefixed "verify."), sets result.objective_value to the
/// verifier's objective, and downgrades a claimed kOptimal that fails to
/// kVerificationFailed with the failure as message. A result without a
/// solution is left as it is (an empty verification is returned).
PathVerification verifyAndDowngrade(const PathParameterProblem& problem, SolveResult& result,
                                    const VerificationTolerances& tolerances = {});

}  // namespace catchopt
