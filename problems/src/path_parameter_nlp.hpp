#pragma once
// PathParameterNlp: the one implementation behind makePathParameterProblem
// (every objective x sqrt device x layout x constraint set). Private to
// problems/src.
//
// Every term of the objective is a function of the few variables of one
// interval i (a_i, b_i, b_{i+1}, e_i, e_{i+1}): phi_i = (alpha + beta P_i) h_i
// with P_i = sum_j tau_ij^2 / tau_max_j^2 and h_i = dt_i = 2 ds / w_i, w_i the
// speed sum of the device. The derivatives are assembled from those small
// dense blocks (see evaluateInterval()).
//
// The linear path rows come from the constraint objects (constraint.hpp) as
// canonical rows in (a_i, b_i, b_{i+1}), mapped onto the layout once per
// update. Every buffer is sized in the constructor: update() and every
// evaluation allocate nothing. The evaluations share one scratch workspace,
// so one problem serves one thread at a time.

#include <array>
#include <string>
#include <vector>

#include "catchopt/problems/path_parameter_problems.hpp"

namespace catchopt::detail {

/// Largest number of variables one interval touches (a, b_i, b_{i+1}, e_i, e_{i+1}).
inline constexpr int kMaxLocal = 5;

class PathParameterNlp final : public PathParameterProblem {
 public:
  PathParameterNlp(const PathParameterData& data, const PathObjectiveSpec& objective, PathConstraintSet constraints,
                   const PathProblemOptions& options);

  std::string name() const override { return name_; }
  int numVariables() const override { return num_variables_; }
  int numConstraints() const override { return num_constraints_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  const std::string& knownInfeasibility() const override { return infeasibility_; }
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

  ProblemStructure structure() const override { return {ProblemFamily::kPathParameter, objective_.kind, this}; }
  const PathParameterData& data() const override { return data_; }
  const PathObjectiveSpec& objectiveSpec() const override { return objective_; }
  const PathConstraintSet& pathConstraints() const override { return constraints_; }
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
    Eigen::MatrixXd tau_coef;            ///< nq x num_tau: dtau/dlocal (the energy's torque)
    Eigen::VectorXd tau_offset;          ///< nq: the energy's torque at zero local variables
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weighted;  ///< 2 tau_coef^T diag(1/tau_max^2)
    Eigen::MatrixXd hess_p;              ///< num_tau x num_tau: d2 P / dlocal2 (constant)
    std::array<int, kMaxLocal * kMaxLocal> hess_pos{};  ///< (l, m), l >= m -> Hessian entry
  };

  /// phi_i = (alpha + beta P) h and its local derivatives (order 0, 1 or 2).
  struct IntervalTerms {
    double h = 0.0;
    double p = 0.0;
    Eigen::VectorXd tau;  ///< nq torques (sized once)
    Eigen::Matrix<double, kMaxLocal, 1> dh = Eigen::Matrix<double, kMaxLocal, 1>::Zero();
    Eigen::Matrix<double, kMaxLocal, 1> dp = Eigen::Matrix<double, kMaxLocal, 1>::Zero();
    Eigen::Matrix<double, kMaxLocal, kMaxLocal> d2h = Eigen::Matrix<double, kMaxLocal, kMaxLocal>::Zero();
  };

  /// What update() must find unchanged.
  struct Structure {
    int num_points = 0, num_joints = 0;
    bool b_end = false, t_catch = false;
    std::vector<int> rows_per_interval;  ///< per constraint
    std::vector<char> bounds_points, limits_time;
  };
  void structureOf(const PathParameterData& data, Structure& out) const;
  bool sameStructure(const PathParameterData& data) const;

  void layOut();
  void buildStructure();
  /// Checks data (InputError) and writes its b bounds into lower, upper, and
  /// into infeasibility why b_init or b_end lies above its point's bound (the
  /// speed limits), empty if neither does.
  void checkAndBound(const PathParameterData& data, Eigen::VectorXd& lower, Eigen::VectorXd& upper,
                     std::string& infeasibility) const;
  /// Every number that follows from data_: interval maps, path rows, Jacobian constants.
  void fillNumbers();
  void fillInterval(int i);

  void evaluateInterval(int i, const Eigen::Ref<const Eigen::VectorXd>& x, int order, IntervalTerms& out) const;
  /// The objective's sum over the intervals: evaluates each interval's terms
  /// at x to `order` derivatives and calls visit(interval, terms, weight),
  /// weight = alpha + beta p, the factor of h in f = sum (alpha + beta p) h.
  template <class Visit>
  void forEachObjectiveTerm(const Eigen::Ref<const Eigen::VectorXd>& x, int order, Visit visit) const;
  double speedSum(double v0, double v1, double* dw, double* d2w) const;
  double pathRowValue(int k, const Eigen::Ref<const Eigen::VectorXd>& x) const;
  int bIndex(int i) const { return b_offset_ + i; }
  int eIndex(int i) const { return e_offset_ + i; }

  PathParameterData data_;
  PathObjectiveSpec objective_;
  PathConstraintSet constraints_;
  PathProblemOptions options_;
  std::string name_;
  Structure structure_;
  int nq_ = 0, num_intervals_ = 0;
  bool eliminated_ = false, speed_variables_ = false;
  double alpha_ = 0.0, beta_ = 0.0;  ///< weights of T and E in the objective
  int b_offset_ = 0, e_offset_ = -1;
  int num_variables_ = 0, num_constraints_ = 0, num_residuals_ = 0;

  // Constraint rows.
  int dynamics_row_ = 0, path_row_ = 0, speed_row_ = -1, time_row_ = -1;
  int rows_per_interval_ = 0;     ///< path rows per interval, over every kind
  std::vector<int> row_interval_;  ///< interval of each path row
  std::vector<IntervalRow> rows_;  ///< the canonical path rows, in row order
  Eigen::MatrixXd row_coef_;       ///< path rows x num_tau: coefficients of the interval's a/b variables
  std::vector<IntervalRow> scratch_rows_;
  std::vector<int> speed_rows_b_;  ///< grid index of each speed row (free b_i)
  Eigen::VectorXd b_lower_, b_upper_;  ///< the kinds' bounds on b_i (0 and kInfinity: none)
  Eigen::VectorXd b_lower_next_, b_upper_next_;  ///< update()'s scratch
  std::string infeasibility_, infeasibility_next_;  ///< knownInfeasibility(), update()'s scratch
  double time_limit_ = kInfinity;

  std::vector<Interval> intervals_;
  SparsityPattern jacobian_, hessian_, residual_jacobian_;
  Eigen::VectorXd jacobian_constant_;  ///< values of the linear rows; nonlinear ones follow
  int jacobian_speed_begin_ = 0, jacobian_time_begin_ = 0;
  std::vector<int> speed_hess_pos_;    ///< Hessian entry (e_i, e_i) of each speed row
  mutable IntervalTerms terms_;        ///< evaluation scratch
};

}  // namespace catchopt::detail
