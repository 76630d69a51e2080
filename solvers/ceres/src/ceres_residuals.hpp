#pragma once
// The residual blocks of CeresSolver (see ceres_solver.hpp for the method):
// one per objective residual and one per finite side of each constraint row,
// all reading one shared evaluation of the problem per point. Internal to
// the backend (includes Ceres).

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt::detail::ceres {

/// Evaluates the whole problem once per point, before Ceres asks the residual
/// blocks for their values: the problem computes all residuals and
/// constraints together (shared path-dynamics terms), and each block copies
/// its own entries. Ceres writes the point into the user's parameter storage
/// (x) before calling PrepareForEvaluation().
struct SharedEvaluation : public ::ceres::EvaluationCallback {
  const NonlinearProgram& problem;
  Eigen::VectorXd x;
  Eigen::VectorXd residuals, residual_jacobian, constraints, constraint_jacobian;
  Eigen::VectorXd lambda;  ///< multiplier estimates, one per ConstraintSide
  double mu = 1.0;         ///< penalty
  double sqrt_scale = 1.0;  ///< sqrt(residualScale())
  bool have_values = false;
  bool have_jacobian = false;

  explicit SharedEvaluation(const NonlinearProgram& p) : problem(p) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (new_evaluation_point) {
      have_values = false;
      have_jacobian = false;
    }
    if (!have_values) {
      problem.residuals(x, residuals);
      problem.constraints(x, constraints);
      have_values = true;
    }
    if (evaluate_jacobians && !have_jacobian) {
      problem.residualJacobianValues(x, residual_jacobian);
      problem.jacobianValues(x, constraint_jacobian);
      have_jacobian = true;
    }
  }
};

/// The nonzeros of one sparse row, grouped by the (one-entry) parameter block
/// they belong to. A column may repeat in the triplets; repeats add.
struct SparseRow {
  std::vector<int> columns;                  ///< distinct variables, in block order
  std::vector<std::pair<int, int>> entries;  ///< (triplet index, block index)
};

inline std::vector<SparseRow> rowsOf(const SparsityPattern& pattern, int num_rows) {
  std::vector<SparseRow> rows(static_cast<std::size_t>(num_rows));
  for (int entry = 0; entry < pattern.size(); ++entry) {
    const auto e = static_cast<std::size_t>(entry);
    SparseRow& row = rows[static_cast<std::size_t>(pattern.rows[e])];
    const int column = pattern.cols[e];
    auto found = std::find(row.columns.begin(), row.columns.end(), column);
    int block = static_cast<int>(found - row.columns.begin());
    if (found == row.columns.end()) row.columns.push_back(column);
    row.entries.emplace_back(entry, block);
  }
  return rows;
}

/// Guards the shared-evaluation contract: the values Ceres hands to a block
/// must be the ones the problem was evaluated at.
inline bool samePoint(const SharedEvaluation& shared, const SparseRow& row, double const* const* parameters) {
  for (std::size_t b = 0; b < row.columns.size(); ++b) {
    if (parameters[b][0] != shared.x[row.columns[b]]) return false;
  }
  return true;
}

/// sqrt(residualScale()) r_k(x).
class ObjectiveResidual : public ::ceres::CostFunction {
 public:
  ObjectiveResidual(const SharedEvaluation& shared, int k, SparseRow row)
      : shared_(shared), k_(k), row_(std::move(row)) {
    set_num_residuals(1);
    for (std::size_t b = 0; b < row_.columns.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (!samePoint(shared_, row_, parameters)) return false;
    residuals[0] = shared_.sqrt_scale * shared_.residuals[k_];
    if (!std::isfinite(residuals[0])) return false;
    if (jacobians != nullptr) {
      for (std::size_t b = 0; b < row_.columns.size(); ++b) {
        if (jacobians[b] != nullptr) jacobians[b][0] = 0.0;
      }
      for (const auto& [entry, block] : row_.entries) {
        if (jacobians[block] != nullptr) jacobians[block][0] += shared_.sqrt_scale * shared_.residual_jacobian[entry];
      }
    }
    return true;
  }

 private:
  const SharedEvaluation& shared_;
  int k_;
  SparseRow row_;
};

/// One side of constraint row k in the Powell-Hestenes-Rockafellar
/// augmented Lagrangian (Rockafellar 1973; Nocedal & Wright 2006, eq. 17.65):
///   equality (g_L == g_U):  sqrt(mu) (c + lambda / mu),          c = g_k - g_L;
///   upper side:             sqrt(mu) max(0, c + lambda / mu),    c = g_k - g_U;
///   lower side:             sqrt(mu) max(0, c + lambda / mu),    c = g_L - g_k;
/// with lambda >= 0 on the inequality sides. Its square is the PHR term
/// plus lambda^2 / (2 mu), a constant within one subproblem; it is C1, which
/// is what Gauss-Newton needs. (Slack variables with Ceres bounds were the
/// alternative; Ceres' projected steps stall on active slack bounds.)
enum class Side { kEquality, kUpper, kLower };

struct ConstraintSide {
  int row;
  Side side;
  double bound;
  double sign() const { return side == Side::kLower ? -1.0 : 1.0; }
  /// c of this side from g_k.
  double value(double g) const { return sign() * (g - bound); }
};

class ConstraintResidual : public ::ceres::CostFunction {
 public:
  ConstraintResidual(const SharedEvaluation& shared, ConstraintSide side, int multiplier, SparseRow row)
      : shared_(shared), side_(side), multiplier_(multiplier), row_(std::move(row)) {
    set_num_residuals(1);
    for (std::size_t b = 0; b < row_.columns.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (!samePoint(shared_, row_, parameters)) return false;
    const double sqrt_mu = std::sqrt(shared_.mu);
    const double shifted = side_.value(shared_.constraints[side_.row]) + shared_.lambda[multiplier_] / shared_.mu;
    if (!std::isfinite(shifted)) return false;
    const bool active = side_.side == Side::kEquality || shifted > 0.0;
    residuals[0] = active ? sqrt_mu * shifted : 0.0;
    if (jacobians != nullptr) {
      for (std::size_t b = 0; b < row_.columns.size(); ++b) {
        if (jacobians[b] != nullptr) jacobians[b][0] = 0.0;
      }
      if (active) {
        const double factor = sqrt_mu * side_.sign();
        for (const auto& [entry, block] : row_.entries) {
          if (jacobians[block] != nullptr) jacobians[block][0] += factor * shared_.constraint_jacobian[entry];
        }
      }
    }
    return true;
  }

 private:
  const SharedEvaluation& shared_;
  ConstraintSide side_;
  int multiplier_;
  SparseRow row_;
};

}  // namespace catchopt::detail::ceres
