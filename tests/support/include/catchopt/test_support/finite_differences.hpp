#pragma once
// What the derivative tests share: a sparse triplet pattern as a dense
// matrix, and the central-difference Jacobian the exact one is checked against.
#include <Eigen/Core>
#include <cstddef>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt::testing {

/// The dense rows x cols matrix of pattern with values (duplicates summed); a
/// symmetric pattern (lower triangle) is mirrored to the upper one.
inline Eigen::MatrixXd denseFromTriplets(const SparsityPattern& pattern, const Eigen::VectorXd& values, int rows,
                                         int cols, bool symmetric = false) {
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, cols);
  for (int k = 0; k < pattern.size(); ++k) {
    const int row = pattern.rows[static_cast<std::size_t>(k)];
    const int col = pattern.cols[static_cast<std::size_t>(k)];
    dense(row, col) += values[k];
    if (symmetric && row != col) dense(col, row) += values[k];
  }
  return dense;
}

/// d function / dx at x by central differences of step h, column k from
/// x +- h e_k; function(at, out) writes its `rows` values into out.
template <typename Function>
Eigen::MatrixXd centralDifferenceJacobian(const Function& function, const Eigen::VectorXd& x, int rows, double h) {
  Eigen::MatrixXd jacobian(rows, x.size());
  Eigen::VectorXd plus_values(rows), minus_values(rows);
  for (int k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    function(plus, plus_values);
    function(minus, minus_values);
    jacobian.col(k) = (plus_values - minus_values) / (2 * h);
  }
  return jacobian;
}

}  // namespace catchopt::testing
