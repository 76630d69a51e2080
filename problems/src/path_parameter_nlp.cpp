// The path-parameter NLP: layout, sparsity and exact derivatives.
// Formulation: docs/formulation.md; layouts and rows: path_parameter_problems.hpp;
// the path rows come from the constraint objects (constraint.hpp).
#include "path_parameter_nlp.hpp"

#include "catchopt/problems/viscous_friction.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace detail {

PathParameterNlp::PathParameterNlp(const PathParameterData& data, const PathObjectiveSpec& objective,
                                   PathConstraintSet constraints, const PathProblemOptions& options)
    : data_(data), objective_(objective), constraints_(std::move(constraints)), options_(options) {
  if (std::string error; !options_.IsValid(&error)) throw InputError("path-parameter problem options: " + error);
  if (std::string error; !objective_.IsValid(&error)) throw InputError("path-parameter objective: " + error);
  for (const auto& constraint : constraints_) {
    if (constraint == nullptr) throw InputError("path-parameter problem: a constraint of the set is null");
  }
  const int N = data_.num_points;
  b_lower_.resize(std::max(N, 0));
  b_upper_.resize(std::max(N, 0));
  checkAndBound(data_, b_lower_, b_upper_, infeasibility_);
  b_lower_next_.resize(N);
  b_upper_next_.resize(N);
  structureOf(data_, structure_);
  nq_ = data_.numJoints();
  num_intervals_ = data_.numIntervals();
  eliminated_ = options_.eliminate_acceleration;
  speed_variables_ = options_.device == SqrtDevice::kSpeedVariables;
  alpha_ = objective_.timeWeight();
  beta_ = objective_.energyWeight();
  name_ = "path_parameter/" + std::string(toString(objective_.kind)) + "/" + std::string(toString(options_.device)) +
          (eliminated_ ? "/eliminated" : "");
  layOut();
  buildStructure();
  fillNumbers();
}

void PathParameterNlp::structureOf(const PathParameterData& data, Structure& out) const {
  out.num_points = data.num_points;
  out.num_joints = data.numJoints();
  out.b_end = data.b_end.has_value();
  out.t_catch = data.t_catch.has_value();
  out.rows_per_interval.resize(constraints_.size());
  out.bounds_points.resize(constraints_.size());
  out.limits_time.resize(constraints_.size());
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    out.rows_per_interval[c] = constraints_[c]->rowsPerInterval(data);
    out.bounds_points[c] = constraints_[c]->boundsPoints(data) ? 1 : 0;
    out.limits_time[c] = constraints_[c]->limitsTotalTime(data) ? 1 : 0;
  }
}

bool PathParameterNlp::sameStructure(const PathParameterData& data) const {
  const Structure& s = structure_;
  if (data.num_points != s.num_points || data.numJoints() != s.num_joints || data.b_end.has_value() != s.b_end ||
      data.t_catch.has_value() != s.t_catch) {
    return false;
  }
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    if (constraints_[c]->rowsPerInterval(data) != s.rows_per_interval[c] ||
        constraints_[c]->boundsPoints(data) != (s.bounds_points[c] != 0) ||
        constraints_[c]->limitsTotalTime(data) != (s.limits_time[c] != 0)) {
      return false;
    }
  }
  return true;
}

void PathParameterNlp::checkAndBound(const PathParameterData& data, Eigen::VectorXd& lower, Eigen::VectorXd& upper,
                                     std::string& infeasibility) const {
  validatePathParameterData(data);
  for (const auto& constraint : constraints_) {
    if (const std::string reason = constraint->invalidReason(data); !reason.empty()) {
      throw InputError("path-parameter data: " + reason);
    }
  }
  const int N = data.num_points;
  infeasibility.clear();
  for (int i = 0; i < N; ++i) {
    const PointBound bound = pointBound(constraints_, data, i);
    lower[i] = bound.lower;
    upper[i] = bound.upper;
    // A fixed boundary value above its point's bound (the speed limits): an
    // infeasible problem, not bad input. Recorded here, once for every
    // backend: the solve returns kInfeasible with the reason (the
    // reachability oracle's verdict for the same data: stage 0 or N - 1,
    // emptied by this limit).
    const bool first = i == 0, last = i == N - 1 && data.b_end.has_value();
    if (!infeasibility.empty() || !(first || last)) continue;
    const double fixed = first ? data.b_init : *data.b_end;
    if (fixed > bound.upper * (1.0 + 1e-12)) {
      const LimitRef& source = bound.upper_source;
      infeasibility = std::string("infeasible: ") + (first ? "b_init = " : "b_end = ") + std::to_string(fixed) +
                      " exceeds the bound b_" + std::to_string(i) + " <= " + std::to_string(bound.upper) + " of the " +
                      std::string(toString(source.kind)) + " limit" +
                      (source.joint >= 0 ? " of joint " + std::to_string(source.joint + 1) : std::string()) +
                      (first ? " at s_begin" : " at s = 1");
    }
  }
}

bool PathParameterNlp::update(const PathParameterData& data) {
  if (!sameStructure(data)) return false;
  checkAndBound(data, b_lower_next_, b_upper_next_, infeasibility_next_);  // throws before anything changes
  data_ = data;  // same sizes: no allocation
  b_lower_.swap(b_lower_next_);
  b_upper_.swap(b_upper_next_);
  infeasibility_.swap(infeasibility_next_);
  fillNumbers();
  return true;
}

void PathParameterNlp::layOut() {
  const int N = data_.num_points;
  const int K = num_intervals_;
  b_offset_ = eliminated_ ? 0 : K;
  e_offset_ = speed_variables_ ? b_offset_ + N : -1;
  num_variables_ = b_offset_ + N + (speed_variables_ ? N : 0);

  int row = 0;
  dynamics_row_ = row;
  if (!eliminated_) row += K;
  path_row_ = row;
  rows_per_interval_ = rowsPerInterval(constraints_, data_);
  const int num_path_rows = K * rows_per_interval_;
  row += num_path_rows;
  row_interval_.reserve(static_cast<std::size_t>(num_path_rows));
  for (const auto& constraint : constraints_) {
    const int count = constraint->rowsPerInterval(data_);
    for (int i = 0; i < K; ++i) row_interval_.insert(row_interval_.end(), static_cast<std::size_t>(count), i);
  }
  rows_.resize(static_cast<std::size_t>(num_path_rows));
  scratch_rows_.resize(static_cast<std::size_t>(rows_per_interval_));
  if (speed_variables_) {
    speed_row_ = row;
    for (int i = 1; i < N; ++i) {
      if (i == N - 1 && data_.b_end) continue;  // fixed b: e_i <= sqrt(b_end) is a bound
      speed_rows_b_.push_back(i);
    }
    row += static_cast<int>(speed_rows_b_.size());
  }
  if (totalTimeLimit(constraints_, data_)) time_row_ = row++;
  num_constraints_ = row;

  terms_.tau.resize(nq_);
  intervals_.resize(static_cast<std::size_t>(K));
  for (int i = 0; i < K; ++i) {
    Interval& in = intervals_[static_cast<std::size_t>(i)];
    if (!eliminated_) {
      in.index = {i, bIndex(i), bIndex(i + 1), 0, 0};
      in.num_tau = 3;
      in.speed = {1, 2};
    } else {
      in.index = {bIndex(i), bIndex(i + 1), 0, 0, 0};
      in.num_tau = 2;
      in.speed = {0, 1};
    }
    in.num_local = in.num_tau;
    if (speed_variables_) {
      in.index[static_cast<std::size_t>(in.num_local)] = eIndex(i);
      in.index[static_cast<std::size_t>(in.num_local + 1)] = eIndex(i + 1);
      in.speed = {in.num_local, in.num_local + 1};
      in.num_local += 2;
    }
    in.tau_coef.resize(nq_, in.num_tau);
    in.tau_offset.resize(nq_);
    in.weighted.resize(in.num_tau, nq_);
    in.hess_p.resize(in.num_tau, in.num_tau);
  }
  row_coef_.resize(num_path_rows, eliminated_ ? 2 : 3);
}

void PathParameterNlp::fillInterval(int i) {
  Interval& in = intervals_[static_cast<std::size_t>(i)];
  const double ds = data_.ds;
  if (!eliminated_) {
    in.tau_coef.col(0) = data_.m_mid.col(i);
    in.tau_coef.col(1) = 0.5 * data_.c_mid.col(i);
    in.tau_coef.col(2) = 0.5 * data_.c_mid.col(i);
  } else {
    // a_i = (b_{i+1} - b_i) / (2 ds) substituted.
    in.tau_coef.col(0) = -data_.m_mid.col(i) / (2.0 * ds) + 0.5 * data_.c_mid.col(i);
    in.tau_coef.col(1) = data_.m_mid.col(i) / (2.0 * ds) + 0.5 * data_.c_mid.col(i);
  }
  in.tau_offset = data_.g_mid.col(i);
  if (data_.hasViscousFriction()) {
    // The energy's torque carries fv_mid sqrt(b_mid) by its tangent at the
    // midpoint reference (viscous_friction.hpp): exact there, so the
    // sequential convex programme's converged E is the exact one.
    const double x_ref = 0.5 * (data_.viscous_reference[i] + data_.viscous_reference[i + 1]);
    const double x_hi = 0.5 * (data_.viscous_trust_upper[i] + data_.viscous_trust_upper[i + 1]);
    const ViscousBound tangent = viscousBound(1.0, true, x_ref, x_hi);
    const int b_col = eliminated_ ? 0 : 1;
    in.tau_coef.col(b_col) += 0.5 * tangent.pieces[0].slope * data_.fv_mid.col(i);
    in.tau_coef.col(b_col + 1) += 0.5 * tangent.pieces[0].slope * data_.fv_mid.col(i);
    in.tau_offset += tangent.pieces[0].offset * data_.fv_mid.col(i);
  }
  // hess_p = 2 tau_coef^T diag(1 / tau_max^2) tau_coef, in two steps so that
  // no temporary is allocated.
  in.weighted = 2.0 * in.tau_coef.transpose() * data_.tau_max.array().square().inverse().matrix().asDiagonal();
  in.hess_p.noalias() = in.weighted.lazyProduct(in.tau_coef);
}

void PathParameterNlp::fillNumbers() {
  const int K = num_intervals_;
  const double ds = data_.ds;
  for (int i = 0; i < K; ++i) fillInterval(i);

  // The path rows, kind by kind, interval-major, and their coefficients in the layout.
  std::size_t k = 0;
  for (const auto& constraint : constraints_) {
    const int count = constraint->rowsPerInterval(data_);
    if (count == 0) continue;
    const std::span<IntervalRow> rows(scratch_rows_.data(), static_cast<std::size_t>(count));
    for (int i = 0; i < K; ++i) {
      constraint->intervalRows(data_, i, rows);
      for (const IntervalRow& row : rows) {
        rows_[k] = row;
        const auto r = static_cast<Eigen::Index>(k++);
        if (!eliminated_) {
          row_coef_.row(r) << row.a, row.b0, row.b1;
        } else {
          row_coef_(r, 0) = row.b0 - row.a / (2.0 * ds);
          row_coef_(r, 1) = row.b1 + row.a / (2.0 * ds);
        }
      }
    }
  }
  const std::optional<double> limit = totalTimeLimit(constraints_, data_);
  time_limit_ = limit ? *limit : kInfinity;

  // Constant Jacobian values, in buildStructure()'s order.
  int v = 0;
  if (!eliminated_) {
    for (int i = 0; i < K; ++i) {
      jacobian_constant_[v++] = -2.0 * ds;
      jacobian_constant_[v++] = -1.0;
      jacobian_constant_[v++] = 1.0;
    }
  }
  for (Eigen::Index r = 0; r < row_coef_.rows(); ++r) {
    for (Eigen::Index l = 0; l < row_coef_.cols(); ++l) jacobian_constant_[v++] = row_coef_(r, l);
  }
  for (std::size_t s = 0; s < speed_rows_b_.size(); ++s) {
    jacobian_constant_[v++] = -1.0;
    jacobian_constant_[v++] = 0.0;
  }
  for (; v < jacobian_constant_.size(); ++v) jacobian_constant_[v] = 0.0;  // the time row
}

void PathParameterNlp::buildStructure() {
  const int N = data_.num_points;
  const int K = num_intervals_;

  // Hessian of the Lagrangian: the union of the interval blocks (the speed
  // rows' e_i^2 and the time row fall inside them).
  std::map<std::pair<int, int>, int> position;
  auto entry = [&](int r, int c) {
    if (r < c) std::swap(r, c);
    const auto [it, inserted] = position.emplace(std::make_pair(r, c), hessian_.size());
    if (inserted) {
      hessian_.rows.push_back(r);
      hessian_.cols.push_back(c);
    }
    return it->second;
  };
  for (auto& in : intervals_) {
    for (int l = 0; l < in.num_local; ++l) {
      for (int m = 0; m <= l; ++m) {
        in.hess_pos[static_cast<std::size_t>(l * kMaxLocal + m)] =
            entry(in.index[static_cast<std::size_t>(l)], in.index[static_cast<std::size_t>(m)]);
      }
    }
  }
  for (int i : speed_rows_b_) speed_hess_pos_.push_back(entry(eIndex(i), eIndex(i)));

  // Constraint Jacobian: the linear rows first (constant values, see
  // fillNumbers()), then the speed rows and the time row.
  auto add = [&](int r, int c) {
    jacobian_.rows.push_back(r);
    jacobian_.cols.push_back(c);
  };
  if (!eliminated_) {
    for (int i = 0; i < K; ++i) {
      add(dynamics_row_ + i, i);
      add(dynamics_row_ + i, bIndex(i));
      add(dynamics_row_ + i, bIndex(i + 1));
    }
  }
  for (std::size_t k = 0; k < row_interval_.size(); ++k) {
    const Interval& in = intervals_[static_cast<std::size_t>(row_interval_[k])];
    for (int l = 0; l < in.num_tau; ++l) add(path_row_ + static_cast<int>(k), in.index[static_cast<std::size_t>(l)]);
  }
  jacobian_speed_begin_ = jacobian_.size();
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    add(speed_row_ + static_cast<int>(k), bIndex(speed_rows_b_[k]));
    add(speed_row_ + static_cast<int>(k), eIndex(speed_rows_b_[k]));
  }
  jacobian_time_begin_ = jacobian_.size();
  if (time_row_ >= 0) {
    for (int v = 0; v < N; ++v) add(time_row_, speed_variables_ ? eIndex(v) : bIndex(v));
  }
  jacobian_constant_.resize(jacobian_.size());

  // Residuals, per interval: sqrt(alpha dt_i), then sqrt(beta dt_i) tau_ij / tau_max_j.
  int r = 0;
  for (const auto& in : intervals_) {
    if (alpha_ > 0.0) {
      for (int k : in.speed) {
        residual_jacobian_.rows.push_back(r);
        residual_jacobian_.cols.push_back(in.index[static_cast<std::size_t>(k)]);
      }
      ++r;
    }
    if (beta_ > 0.0) {
      for (int j = 0; j < nq_; ++j, ++r) {
        for (int l = 0; l < in.num_local; ++l) {
          residual_jacobian_.rows.push_back(r);
          residual_jacobian_.cols.push_back(in.index[static_cast<std::size_t>(l)]);
        }
      }
    }
  }
  num_residuals_ = r;
}

double PathParameterNlp::speedSum(double v0, double v1, double* dw, double* d2w) const {
  if (speed_variables_) {
    dw[0] = dw[1] = 1.0;
    d2w[0] = d2w[1] = 0.0;
    return v0 + v1;
  }
  // Floor device: sqrt(b + eps) is smooth for b >= 0.
  const double eps = options_.floor_epsilon;
  const double r0 = std::sqrt(v0 + eps), r1 = std::sqrt(v1 + eps);
  dw[0] = 0.5 / r0;
  dw[1] = 0.5 / r1;
  d2w[0] = -0.25 / (r0 * (v0 + eps));
  d2w[1] = -0.25 / (r1 * (v1 + eps));
  return r0 + r1;
}

void PathParameterNlp::evaluateInterval(int i, const Eigen::Ref<const Eigen::VectorXd>& x, int order,
                                        IntervalTerms& out) const {
  const Interval& in = intervals_[static_cast<std::size_t>(i)];
  const int s0 = in.speed[0], s1 = in.speed[1];
  double dw[2], d2w[2];
  const double w = speedSum(x[in.index[static_cast<std::size_t>(s0)]], x[in.index[static_cast<std::size_t>(s1)]], dw, d2w);
  const double two_ds = 2.0 * data_.ds;
  out.h = two_ds / w;
  out.tau = in.tau_offset;
  for (int l = 0; l < in.num_tau; ++l) out.tau += in.tau_coef.col(l) * x[in.index[static_cast<std::size_t>(l)]];
  out.p = (out.tau.array() / data_.tau_max.array()).square().sum();
  if (order < 1) return;
  out.dh.setZero();
  out.dp.setZero();
  const double w2 = w * w;
  out.dh[s0] = -two_ds / w2 * dw[0];
  out.dh[s1] = -two_ds / w2 * dw[1];
  for (int l = 0; l < in.num_tau; ++l) {
    double dp = 0.0;
    for (int j = 0; j < nq_; ++j) dp += 2.0 * out.tau[j] * in.tau_coef(j, l) / (data_.tau_max[j] * data_.tau_max[j]);
    out.dp[l] = dp;
  }
  if (order < 2) return;
  out.d2h.setZero();
  const double w3 = w2 * w;
  out.d2h(s0, s0) = 2.0 * two_ds / w3 * dw[0] * dw[0] - two_ds / w2 * d2w[0];
  out.d2h(s1, s1) = 2.0 * two_ds / w3 * dw[1] * dw[1] - two_ds / w2 * d2w[1];
  out.d2h(s0, s1) = out.d2h(s1, s0) = 2.0 * two_ds / w3 * dw[0] * dw[1];
}

double PathParameterNlp::pathRowValue(int k, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Interval& in = intervals_[static_cast<std::size_t>(row_interval_[static_cast<std::size_t>(k)])];
  double value = rows_[static_cast<std::size_t>(k)].offset;
  for (int l = 0; l < in.num_tau; ++l) value += row_coef_(k, l) * x[in.index[static_cast<std::size_t>(l)]];
  return value;
}

void PathParameterNlp::variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  const int N = data_.num_points;
  lower.setConstant(-kInfinity);
  upper.setConstant(kInfinity);
  for (int i = 0; i < N; ++i) {
    lower[bIndex(i)] = b_lower_[i];
    upper[bIndex(i)] = b_upper_[i];
  }
  lower[bIndex(0)] = upper[bIndex(0)] = data_.b_init;
  if (data_.b_end) lower[bIndex(N - 1)] = upper[bIndex(N - 1)] = *data_.b_end;
  if (speed_variables_) {
    for (int i = 0; i < N; ++i) {
      lower[eIndex(i)] = 0.0;  // e_i^2 <= b_i is exact at the optimum whatever b_i's lower bound
      upper[eIndex(i)] = upper[bIndex(i)] >= kInfinity ? kInfinity : std::sqrt(upper[bIndex(i)]);
    }
  }
}

void PathParameterNlp::constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  const int K = num_intervals_;
  if (!eliminated_) {
    lower.segment(dynamics_row_, K).setZero();
    upper.segment(dynamics_row_, K).setZero();
  }
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    lower[path_row_ + static_cast<int>(k)] = rows_[k].lower;
    upper[path_row_ + static_cast<int>(k)] = rows_[k].upper;
  }
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    lower[speed_row_ + static_cast<int>(k)] = -kInfinity;
    upper[speed_row_ + static_cast<int>(k)] = 0.0;
  }
  if (time_row_ >= 0) {
    lower[time_row_] = -kInfinity;
    upper[time_row_] = time_limit_;
  }
}

void PathParameterNlp::startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const {
  // A smooth profile between the boundary values with a bump of b_ref in the
  // middle: b_ref = 1 (the whole path in about 1 s) or, with a time limit,
  // the constant speed that takes 0.8 of it. The problem is convex, so the
  // start only affects the iteration count.
  const int N = data_.num_points;
  const double length = 1.0 - data_.s_begin;
  double b_ref = 1.0;
  if (time_row_ >= 0) b_ref = std::pow(length / (0.8 * time_limit_), 2);
  const double b_last = data_.b_end ? *data_.b_end : b_ref;
  Eigen::VectorXd b(N);
  for (int i = 0; i < N; ++i) {
    const double sigma = static_cast<double>(i) / (N - 1);
    b[i] = (1.0 - sigma) * data_.b_init + sigma * b_last + 4.0 * sigma * (1.0 - sigma) * b_ref;
    b[i] = std::min(b[i], 0.9 * b_upper_[i]);
    if (b_lower_[i] > 0.0) b[i] = std::max(b[i], std::min(b_lower_[i] + 0.1 * (b_upper_[i] - b_lower_[i]), b_upper_[i]));
  }
  b[0] = data_.b_init;
  if (data_.b_end) b[N - 1] = *data_.b_end;
  const Eigen::VectorXd a = (b.tail(N - 1) - b.head(N - 1)) / (2.0 * data_.ds);
  x0 = pack(a, b);
}

template <class Visit>
void PathParameterNlp::forEachObjectiveTerm(const Eigen::Ref<const Eigen::VectorXd>& x, int order,
                                            Visit visit) const {
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, order, terms_);
    visit(intervals_[static_cast<std::size_t>(i)], terms_, alpha_ + beta_ * terms_.p);
  }
}

double PathParameterNlp::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  double f = 0.0;
  forEachObjectiveTerm(x, 0, [&f](const Interval&, const IntervalTerms& t, double weight) { f += weight * t.h; });
  return f;
}

void PathParameterNlp::objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> gradient) const {
  gradient.setZero();
  forEachObjectiveTerm(x, 1, [&](const Interval& in, const IntervalTerms& t, double weight) {
    for (int l = 0; l < in.num_local; ++l) {
      gradient[in.index[static_cast<std::size_t>(l)]] += beta_ * t.h * t.dp[l] + weight * t.dh[l];
    }
  });
}

void PathParameterNlp::constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const {
  const int K = num_intervals_;
  if (!eliminated_) {
    for (int i = 0; i < K; ++i) values[dynamics_row_ + i] = x[bIndex(i + 1)] - x[bIndex(i)] - 2.0 * data_.ds * x[i];
  }
  for (int k = 0; k < static_cast<int>(rows_.size()); ++k) values[path_row_ + k] = pathRowValue(k, x);
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    const int i = speed_rows_b_[k];
    values[speed_row_ + static_cast<int>(k)] = x[eIndex(i)] * x[eIndex(i)] - x[bIndex(i)];
  }
  if (time_row_ >= 0) {
    double total_time = 0.0;
    for (int i = 0; i < K; ++i) {
      evaluateInterval(i, x, 0, terms_);
      total_time += terms_.h;
    }
    values[time_row_] = total_time;
  }
}

void PathParameterNlp::jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::VectorXd> values) const {
  values = jacobian_constant_;
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    values[jacobian_speed_begin_ + 2 * static_cast<int>(k) + 1] = 2.0 * x[eIndex(speed_rows_b_[k])];
  }
  if (time_row_ >= 0) {
    auto row = values.segment(jacobian_time_begin_, data_.num_points);
    row.setZero();
    IntervalTerms& t = terms_;
    for (int i = 0; i < num_intervals_; ++i) {
      evaluateInterval(i, x, 1, t);
      const Interval& in = intervals_[static_cast<std::size_t>(i)];
      row[i] += t.dh[in.speed[0]];
      row[i + 1] += t.dh[in.speed[1]];
    }
  }
}

void PathParameterNlp::hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                                     const Eigen::Ref<const Eigen::VectorXd>& multipliers,
                                     Eigen::Ref<Eigen::VectorXd> values) const {
  values.setZero();
  const double time_multiplier = time_row_ >= 0 ? multipliers[time_row_] : 0.0;
  forEachObjectiveTerm(x, 2, [&](const Interval& in, const IntervalTerms& t, double weight) {
    for (int l = 0; l < in.num_local; ++l) {
      for (int m = 0; m <= l; ++m) {
        double h = weight * t.d2h(l, m) + beta_ * (t.dp[l] * t.dh[m] + t.dh[l] * t.dp[m]);
        if (l < in.num_tau && m < in.num_tau) h += beta_ * t.h * in.hess_p(l, m);
        values[in.hess_pos[static_cast<std::size_t>(l * kMaxLocal + m)]] +=
            objective_factor * h + time_multiplier * t.d2h(l, m);
      }
    }
  });
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    values[speed_hess_pos_[k]] += 2.0 * multipliers[speed_row_ + static_cast<int>(k)];
  }
}

std::vector<bool> PathParameterNlp::linearConstraints() const {
  std::vector<bool> linear(static_cast<std::size_t>(num_constraints_), true);
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) linear[static_cast<std::size_t>(speed_row_) + k] = false;
  if (time_row_ >= 0) linear[static_cast<std::size_t>(time_row_)] = false;
  return linear;
}

void PathParameterNlp::residuals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const {
  IntervalTerms& t = terms_;
  int r = 0;
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, 0, t);
    const double root_h = std::sqrt(t.h);
    if (alpha_ > 0.0) values[r++] = std::sqrt(alpha_) * root_h;
    if (beta_ > 0.0) {
      values.segment(r, nq_) = std::sqrt(beta_) * root_h * (t.tau.array() / data_.tau_max.array()).matrix();
      r += nq_;
    }
  }
}

void PathParameterNlp::residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                              Eigen::Ref<Eigen::VectorXd> values) const {
  IntervalTerms& t = terms_;
  int k = 0;
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, 1, t);
    const Interval& in = intervals_[static_cast<std::size_t>(i)];
    const double root_h = std::sqrt(t.h);
    if (alpha_ > 0.0) {
      for (int s : in.speed) values[k++] = std::sqrt(alpha_) * t.dh[s] / (2.0 * root_h);
    }
    if (beta_ > 0.0) {
      for (int j = 0; j < nq_; ++j) {
        const double scale = std::sqrt(beta_) / data_.tau_max[j];
        for (int l = 0; l < in.num_local; ++l) {
          double d = t.tau[j] * t.dh[l] / (2.0 * root_h);
          if (l < in.num_tau) d += root_h * in.tau_coef(j, l);
          values[k++] = scale * d;
        }
      }
    }
  }
}

Eigen::VectorXd PathParameterNlp::pack(const Eigen::Ref<const Eigen::VectorXd>& a,
                                       const Eigen::Ref<const Eigen::VectorXd>& b) const {
  Eigen::VectorXd x(num_variables_);
  packInto(a, b, x);
  return x;
}

void PathParameterNlp::packInto(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                                Eigen::Ref<Eigen::VectorXd> x) const {
  const int N = data_.num_points;
  if (a.size() != N - 1 || b.size() != N || x.size() != num_variables_) {
    throw std::invalid_argument("PathParameterProblem::packInto: a must have dim N - 1, b dim N, x dim numVariables()");
  }
  if (!eliminated_) x.head(N - 1) = a;  // eliminated: a follows from b
  x.segment(b_offset_, N) = b;
  if (speed_variables_) x.segment(e_offset_, N) = b.cwiseMax(0.0).cwiseSqrt();
}

void PathParameterNlp::unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const {
  if (x.size() != num_variables_) throw std::invalid_argument("PathParameterProblem::unpack: x has the wrong size");
  const int N = data_.num_points;
  b = x.segment(b_offset_, N);
  if (!eliminated_) {
    a = x.head(N - 1);
  } else {
    a = (b.tail(N - 1) - b.head(N - 1)) / (2.0 * data_.ds);
  }
}

}  // namespace detail

std::unique_ptr<PathParameterProblem> makePathParameterProblem(const PathParameterData& data,
                                                               const PathObjectiveSpec& objective,
                                                               const PathProblemOptions& options) {
  return makePathParameterProblem(data, objective, defaultPathConstraints(), options);
}

std::unique_ptr<PathParameterProblem> makePathParameterProblem(const PathParameterData& data,
                                                               const PathObjectiveSpec& objective,
                                                               PathConstraintSet constraints,
                                                               const PathProblemOptions& options) {
  return std::make_unique<detail::PathParameterNlp>(data, objective, std::move(constraints), options);
}

}  // namespace catchopt
