#pragma once
// PathParameterNlp: the one implementation behind makePathParameterProblem
// (every objective x sqrt device x layout). Private to problems/src.
//
// Every term of the objective is a function of the few variables of one
// interval i (a_i, b_i, b_{i+1}, e_i, e_{i+1}): phi_i = (alpha + beta P_i) h_i
// with P_i = sum_j tau_ij^2 / tau_max_j^2 and h_i = dt_i = 2 ds / w_i, w_i the
// speed sum of the device. The derivatives are assembled from those small
// dense blocks (see evaluateInterval()).

#include <array>
#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"

namespace catchopt::detail {

/// Largest number of variables one interval touches (a, b_i, b_{i+1}, e_i, e_{i+1}).
inline constexpr int kMaxLocal = 5;

class PathParameterNlp final : public PathParameterProblem {
 public:
  PathParameterNlp(const PathParameterData& data, const PathProblemOptions& options);

  std::string name() const override { return name_; }
  int numVariables() const override { return num_variables_; }
  int numConstraints() const override { return num_constraints_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override;
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override;
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> gradient) const override;
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override;
  const SparsityPattern& jacobianStructure() const override { return jacobian_; }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override;
  const SparsityPattern& hessianStructure() const override { return hessian_; }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                     const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                     Eigen::Ref<Eigen::VectorXd> values) const override;
  std::vector<bool> linearConstraints() const override;

  ObjectiveKind objectiveKind() const override { return ObjectiveKind::kLeastSquares; }
  double residualScale() const override { return 2.0; }
  int numResiduals() const override { return num_residuals_; }
  void residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const override;
  const SparsityPattern& residualJacobianStructure() const override { return residual_jacobian_; }
  void residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> values) const override;

  const PathParameterData& data() const override { return data_; }
  /// Replaces every number keeping the structure (see PathParameterProblem).
  bool update(const PathParameterData& data) override;
  Eigen::VectorXd pack(const Eigen::Ref<const Eigen::VectorXd>& a,
                       const Eigen::Ref<const Eigen::VectorXd>& b) const override;
  void packInto(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                Eigen::Ref<Eigen::VectorXd> x) const override;
  void unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const override;

 private:
  /// The variables of interval i and the affine maps onto them.
  struct Interval {
    std::array<int, kMaxLocal> index{};  ///< global indices of the local variables
    int num_local = 0;
    int num_tau = 0;                     ///< tau (and a) depend on local[0 .. num_tau)
    std::array<int, 2> speed{};          ///< local positions of the two speed variables
    Eigen::MatrixXd tau_coef;            ///< nq x num_tau: dtau/dlocal
    Eigen::MatrixXd acc_coef;            ///< nq x num_tau: d(qdd)/dlocal
    Eigen::MatrixXd hess_p;              ///< num_tau x num_tau: d2 P / dlocal2 (constant)
    std::array<int, kMaxLocal * kMaxLocal> hess_pos{};  ///< (l, m), l >= m -> Hessian entry
  };

  /// phi_i = (alpha + beta P) h and its local derivatives (order 0, 1 or 2).
  struct IntervalTerms {
    double h = 0.0;
    double p = 0.0;
    Eigen::VectorXd tau;  ///< nq torques (sized once per caller)
    Eigen::Matrix<double, kMaxLocal, 1> dh = Eigen::Matrix<double, kMaxLocal, 1>::Zero();
    Eigen::Matrix<double, kMaxLocal, 1> dp = Eigen::Matrix<double, kMaxLocal, 1>::Zero();
    Eigen::Matrix<double, kMaxLocal, kMaxLocal> d2h = Eigen::Matrix<double, kMaxLocal, kMaxLocal>::Zero();
  };

  /// Interval coefficients (tau_coef, acc_coef, hess_p) from data_, into
  /// matrices sized by the constructor.
  void fillIntervals();
  /// b_upper_ from data_'s velocity limits.
  void fillVelocityBounds();
  /// jacobian_constant_'s linear-row values from data_ and the intervals.
  void fillJacobianConstants();
  void evaluateInterval(int i, const Eigen::Ref<const Eigen::VectorXd>& x, int order, IntervalTerms& out) const;
  double speedSum(double v0, double v1, double* dw, double* d2w) const;
  int bIndex(int i) const { return b_offset_ + i; }
  int eIndex(int i) const { return e_offset_ + i; }
  void buildStructure();

  PathParameterData data_;
  PathProblemOptions options_;
  std::string name_;
  int nq_ = 0, num_intervals_ = 0;
  bool eliminated_ = false, speed_variables_ = false;
  double alpha_ = 0.0, beta_ = 0.0;  ///< weights of T and E in the objective
  int b_offset_ = 0, e_offset_ = -1;
  int num_variables_ = 0, num_constraints_ = 0, num_residuals_ = 0;

  // Constraint rows.
  int dynamics_row_ = 0, torque_row_ = 0, accel_row_ = -1, speed_row_ = -1, time_row_ = -1;
  std::vector<int> speed_rows_b_;  ///< grid index of each speed row (free b_i)
  Eigen::VectorXd b_upper_;        ///< velocity-limit bound on b_i (kInfinity: none)

  std::vector<Interval> intervals_;
  Eigen::ArrayXd inverse_tau_max2_;  ///< 1 / tau_max_j^2
  /// Scratch of fillIntervals(): 2 C^T diag(1 / tau_max^2), row-major as
  /// Eigen's own temporary of C^T (the products' sums then run in the
  /// same order: hess_p is bit-identical to the one expression's).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weighted_tau_coef_;
  /// Scratch of the evaluations, sized once: evaluating allocates nothing
  /// (the online loop evaluates every 4 ms). Evaluations of one problem are
  /// therefore not reentrant.
  mutable IntervalTerms terms_;
  SparsityPattern jacobian_, hessian_, residual_jacobian_;
  Eigen::VectorXd jacobian_constant_;  ///< values of the linear rows; nonlinear ones follow
  int jacobian_speed_begin_ = 0, jacobian_time_begin_ = 0;
  std::vector<int> speed_hess_pos_;    ///< Hessian entry (e_i, e_i) of each speed row
};

}  // namespace catchopt::detail
