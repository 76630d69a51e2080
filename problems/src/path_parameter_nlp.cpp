// The path-parameter NLP: layout, sparsity and exact derivatives.
// Formulation: docs/formulation.md; layouts and rows: path_parameter_problems.hpp.
#include "path_parameter_nlp.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace detail {

PathParameterNlp::PathParameterNlp(const PathParameterData& data, const PathProblemOptions& options)
    : data_(data), options_(options) {
  validatePathParameterData(data_);
  if (std::string error; !options_.IsValid(&error)) throw InputError("path-parameter problem options: " + error);
  nq_ = data_.numJoints();
  num_intervals_ = data_.numIntervals();
  const int N = data_.num_points;
  const int K = num_intervals_;
  eliminated_ = options_.eliminate_acceleration;
  speed_variables_ = options_.device == SqrtDevice::kSpeedVariables;
  switch (data_.objective) {
    case PathObjective::kTime:
      alpha_ = 1.0;
      beta_ = 0.0;
      break;
    case PathObjective::kEnergy:
      alpha_ = 0.0;
      beta_ = 1.0;
      break;
    case PathObjective::kTimeEnergy:
      alpha_ = 1.0;
      beta_ = data_.gamma;
      break;
  }
  name_ = "path_parameter/" + std::string(toString(data_.objective)) + "/" + std::string(toString(options_.device)) +
          (eliminated_ ? "/eliminated" : "");

  b_offset_ = eliminated_ ? 0 : K;
  e_offset_ = speed_variables_ ? b_offset_ + N : -1;
  num_variables_ = b_offset_ + N + (speed_variables_ ? N : 0);

  fillVelocityBounds();
  if (data_.b_init > b_upper_[0] * (1.0 + 1e-12)) {
    throw InputError("b_init = " + std::to_string(data_.b_init) + " exceeds the joint velocity limit at s_begin (b <= " +
                     std::to_string(b_upper_[0]) + ")");
  }
  if (data_.b_end && *data_.b_end > b_upper_[N - 1] * (1.0 + 1e-12)) {
    throw InputError("b_end = " + std::to_string(*data_.b_end) + " exceeds the joint velocity limit at s = 1 (b <= " +
                     std::to_string(b_upper_[N - 1]) + ")");
  }

  int row = 0;
  dynamics_row_ = row;
  if (!eliminated_) row += K;
  torque_row_ = row;
  row += K * nq_;
  if (data_.acceleration_limit.size() == nq_) {
    accel_row_ = row;
    row += K * nq_;
  }
  if (speed_variables_) {
    speed_row_ = row;
    for (int i = 1; i < N; ++i) {
      if (i == N - 1 && data_.b_end) continue;  // fixed b: e_i <= sqrt(b_end) is a bound
      speed_rows_b_.push_back(i);
    }
    row += static_cast<int>(speed_rows_b_.size());
  }
  if (data_.t_catch) time_row_ = row++;
  num_constraints_ = row;

  intervals_.resize(static_cast<std::size_t>(K));
  inverse_tau_max2_.resize(nq_);
  weighted_tau_coef_.resize(eliminated_ ? 2 : 3, nq_);
  terms_.tau.resize(nq_);
  for (auto& in : intervals_) {
    const int num_tau = eliminated_ ? 2 : 3;
    in.tau_coef.resize(nq_, num_tau);
    in.acc_coef.resize(nq_, num_tau);
    in.hess_p.resize(num_tau, num_tau);
  }
  fillIntervals();
  buildStructure();
}

void PathParameterNlp::fillIntervals() {
  const int K = num_intervals_;
  const double ds = data_.ds;
  inverse_tau_max2_ = data_.tau_max.array().square().inverse();
  for (int i = 0; i < K; ++i) {
    Interval& in = intervals_[static_cast<std::size_t>(i)];
    const auto m = data_.m_mid.col(i), c = data_.c_mid.col(i);
    const auto dq = data_.dq_mid.col(i), ddq = data_.ddq_mid.col(i);
    if (!eliminated_) {
      in.index = {i, bIndex(i), bIndex(i + 1), 0, 0};
      in.num_tau = 3;
      in.tau_coef << m, 0.5 * c, 0.5 * c;
      in.acc_coef << dq, 0.5 * ddq, 0.5 * ddq;
      in.speed = {1, 2};
    } else {
      // a_i = (b_{i+1} - b_i) / (2 ds) substituted.
      in.index = {bIndex(i), bIndex(i + 1), 0, 0, 0};
      in.num_tau = 2;
      in.tau_coef << -m / (2.0 * ds) + 0.5 * c, m / (2.0 * ds) + 0.5 * c;
      in.acc_coef << -dq / (2.0 * ds) + 0.5 * ddq, dq / (2.0 * ds) + 0.5 * ddq;
      in.speed = {0, 1};
    }
    in.num_local = in.num_tau;
    if (speed_variables_) {
      in.index[static_cast<std::size_t>(in.num_local)] = eIndex(i);
      in.index[static_cast<std::size_t>(in.num_local + 1)] = eIndex(i + 1);
      in.speed = {in.num_local, in.num_local + 1};
      in.num_local += 2;
    }
    // 2 C^T diag(1 / tau_max^2) C, its left factor formed first (as the one
    // expression evaluates it) in a scratch matrix: no temporary, same sums.
    weighted_tau_coef_.noalias() = 2.0 * in.tau_coef.transpose() * inverse_tau_max2_.matrix().asDiagonal();
    in.hess_p.noalias() = weighted_tau_coef_ * in.tau_coef;
  }
}

void PathParameterNlp::fillVelocityBounds() {
  // Joint velocity limits |q'(s_i)| s' <= qd_max are the bounds b_i <= (qd_max / q')^2.
  const int N = data_.num_points;
  b_upper_.setConstant(N, kInfinity);
  if (data_.velocity_limit.size() != nq_) return;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < nq_; ++j) {
      const double dq = std::abs(data_.dq_grid(j, i));
      if (dq > 0.0) b_upper_[i] = std::min(b_upper_[i], std::pow(data_.velocity_limit[j] / dq, 2));
    }
  }
}

bool PathParameterNlp::update(const PathParameterData& data) {
  // The structure: sizes, which limits and boundary values exist, the
  // objective (it selects alpha and beta, and the residual layout).
  const bool same = data.num_points == data_.num_points && data.numJoints() == nq_ &&
                    data.m_mid.cols() == data_.m_mid.cols() && data.m_grid.cols() == data_.m_grid.cols() &&
                    data.objective == data_.objective && data.b_end.has_value() == data_.b_end.has_value() &&
                    data.t_catch.has_value() == data_.t_catch.has_value() &&
                    data.velocity_limit.size() == data_.velocity_limit.size() &&
                    data.acceleration_limit.size() == data_.acceleration_limit.size();
  if (!same) return false;
  if (data.velocity_limit.size() == nq_) {
    // The constructor refuses boundary values above the velocity limit;
    // leave that case (and its message) to it.
    for (int j = 0; j < nq_; ++j) {
      for (int i : {0, data.num_points - 1}) {
        const double dq = std::abs(data.dq_grid(j, i));
        const double b = i == 0 ? data.b_init : data.b_end.value_or(0.0);
        if (dq > 0.0 && b > std::pow(data.velocity_limit[j] / dq, 2) * (1.0 + 1e-12)) return false;
      }
    }
  }
  data_ = data;  // every matrix has its size already: no allocation
  if (data_.objective == PathObjective::kTimeEnergy) beta_ = data_.gamma;
  fillVelocityBounds();
  fillIntervals();
  fillJacobianConstants();
  return true;
}

void PathParameterNlp::buildStructure() {
  const int N = data_.num_points;
  const int K = num_intervals_;
  const double ds = data_.ds;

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

  // Constraint Jacobian: the linear rows first (constant values), then the
  // speed rows and the time row.
  std::vector<double> constant;
  auto add = [&](int r, int c, double value) {
    jacobian_.rows.push_back(r);
    jacobian_.cols.push_back(c);
    constant.push_back(value);
  };
  if (!eliminated_) {
    for (int i = 0; i < K; ++i) {
      add(dynamics_row_ + i, i, -2.0 * ds);
      add(dynamics_row_ + i, bIndex(i), -1.0);
      add(dynamics_row_ + i, bIndex(i + 1), 1.0);
    }
  }
  for (int i = 0; i < K; ++i) {
    const Interval& in = intervals_[static_cast<std::size_t>(i)];
    for (int j = 0; j < nq_; ++j) {
      for (int l = 0; l < in.num_tau; ++l) add(torque_row_ + i * nq_ + j, in.index[static_cast<std::size_t>(l)], in.tau_coef(j, l));
    }
  }
  if (accel_row_ >= 0) {
    for (int i = 0; i < K; ++i) {
      const Interval& in = intervals_[static_cast<std::size_t>(i)];
      for (int j = 0; j < nq_; ++j) {
        for (int l = 0; l < in.num_tau; ++l) add(accel_row_ + i * nq_ + j, in.index[static_cast<std::size_t>(l)], in.acc_coef(j, l));
      }
    }
  }
  jacobian_speed_begin_ = jacobian_.size();
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    add(speed_row_ + static_cast<int>(k), bIndex(speed_rows_b_[k]), -1.0);
    add(speed_row_ + static_cast<int>(k), eIndex(speed_rows_b_[k]), 0.0);
  }
  jacobian_time_begin_ = jacobian_.size();
  if (time_row_ >= 0) {
    for (int v = 0; v < N; ++v) add(time_row_, speed_variables_ ? eIndex(v) : bIndex(v), 0.0);
  }
  jacobian_constant_ = Eigen::Map<const Eigen::VectorXd>(constant.data(), static_cast<Eigen::Index>(constant.size()));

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

void PathParameterNlp::fillJacobianConstants() {
  // The linear rows' values in buildStructure()'s order; the speed and time
  // rows' constants do not depend on the data.
  int e = 0;
  if (!eliminated_) {
    for (int i = 0; i < num_intervals_; ++i) {
      jacobian_constant_[e++] = -2.0 * data_.ds;
      jacobian_constant_[e++] = -1.0;
      jacobian_constant_[e++] = 1.0;
    }
  }
  for (const Eigen::MatrixXd Interval::*coef : {&Interval::tau_coef, &Interval::acc_coef}) {
    if (coef == &Interval::acc_coef && accel_row_ < 0) break;
    for (const auto& in : intervals_) {
      for (int j = 0; j < nq_; ++j) {
        for (int l = 0; l < in.num_tau; ++l) jacobian_constant_[e++] = (in.*coef)(j, l);
      }
    }
  }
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
  out.tau = data_.g_mid.col(i);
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

void PathParameterNlp::variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  const int N = data_.num_points;
  lower.setConstant(-kInfinity);
  upper.setConstant(kInfinity);
  for (int i = 0; i < N; ++i) {
    lower[bIndex(i)] = 0.0;
    upper[bIndex(i)] = b_upper_[i];
  }
  lower[bIndex(0)] = upper[bIndex(0)] = data_.b_init;
  if (data_.b_end) lower[bIndex(N - 1)] = upper[bIndex(N - 1)] = *data_.b_end;
  if (speed_variables_) {
    for (int i = 0; i < N; ++i) {
      lower[eIndex(i)] = 0.0;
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
  for (int i = 0; i < K; ++i) {
    lower.segment(torque_row_ + i * nq_, nq_) = data_.tau_min;
    upper.segment(torque_row_ + i * nq_, nq_) = data_.tau_max;
    if (accel_row_ >= 0) {
      lower.segment(accel_row_ + i * nq_, nq_) = -data_.acceleration_limit;
      upper.segment(accel_row_ + i * nq_, nq_) = data_.acceleration_limit;
    }
  }
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    lower[speed_row_ + static_cast<int>(k)] = -kInfinity;
    upper[speed_row_ + static_cast<int>(k)] = 0.0;
  }
  if (time_row_ >= 0) {
    lower[time_row_] = -kInfinity;
    upper[time_row_] = *data_.t_catch;
  }
}

void PathParameterNlp::startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const {
  // A smooth profile between the boundary values with a bump of b_ref in the
  // middle: b_ref = 1 (the whole path in about 1 s) or, with T_catch, the
  // constant speed that takes 0.8 T_catch. The problem is convex, so the
  // start only affects the iteration count.
  const int N = data_.num_points;
  const double length = 1.0 - data_.s_begin;
  double b_ref = 1.0;
  if (data_.t_catch) b_ref = std::pow(length / (0.8 * *data_.t_catch), 2);
  const double b_last = data_.b_end ? *data_.b_end : b_ref;
  Eigen::VectorXd b(N);
  for (int i = 0; i < N; ++i) {
    const double sigma = static_cast<double>(i) / (N - 1);
    b[i] = (1.0 - sigma) * data_.b_init + sigma * b_last + 4.0 * sigma * (1.0 - sigma) * b_ref;
    b[i] = std::min(b[i], 0.9 * b_upper_[i]);
  }
  b[0] = data_.b_init;
  if (data_.b_end) b[N - 1] = *data_.b_end;
  const Eigen::VectorXd a = (b.tail(N - 1) - b.head(N - 1)) / (2.0 * data_.ds);
  x0 = pack(a, b);
}

double PathParameterNlp::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  IntervalTerms& t = terms_;
  double f = 0.0;
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, 0, t);
    f += (alpha_ + beta_ * t.p) * t.h;
  }
  return f;
}

void PathParameterNlp::objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> gradient) const {
  gradient.setZero();
  IntervalTerms& t = terms_;
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, 1, t);
    const Interval& in = intervals_[static_cast<std::size_t>(i)];
    const double weight = alpha_ + beta_ * t.p;
    for (int l = 0; l < in.num_local; ++l) {
      gradient[in.index[static_cast<std::size_t>(l)]] += beta_ * t.h * t.dp[l] + weight * t.dh[l];
    }
  }
}

void PathParameterNlp::constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> values) const {
  const int K = num_intervals_;
  IntervalTerms& t = terms_;
  double total_time = 0.0;
  for (int i = 0; i < K; ++i) {
    if (!eliminated_) values[dynamics_row_ + i] = x[bIndex(i + 1)] - x[bIndex(i)] - 2.0 * data_.ds * x[i];
    evaluateInterval(i, x, 0, t);
    values.segment(torque_row_ + i * nq_, nq_) = t.tau;
    total_time += t.h;
    if (accel_row_ >= 0) {
      const Interval& in = intervals_[static_cast<std::size_t>(i)];
      auto acc = values.segment(accel_row_ + i * nq_, nq_);
      acc.setZero();
      for (int l = 0; l < in.num_tau; ++l) acc += in.acc_coef.col(l) * x[in.index[static_cast<std::size_t>(l)]];
    }
  }
  for (std::size_t k = 0; k < speed_rows_b_.size(); ++k) {
    const int i = speed_rows_b_[k];
    values[speed_row_ + static_cast<int>(k)] = x[eIndex(i)] * x[eIndex(i)] - x[bIndex(i)];
  }
  if (time_row_ >= 0) values[time_row_] = total_time;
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
  IntervalTerms& t = terms_;
  for (int i = 0; i < num_intervals_; ++i) {
    evaluateInterval(i, x, 2, t);
    const Interval& in = intervals_[static_cast<std::size_t>(i)];
    const double weight = alpha_ + beta_ * t.p;
    for (int l = 0; l < in.num_local; ++l) {
      for (int m = 0; m <= l; ++m) {
        double h = weight * t.d2h(l, m) + beta_ * (t.dp[l] * t.dh[m] + t.dh[l] * t.dp[m]);
        if (l < in.num_tau && m < in.num_tau) h += beta_ * t.h * in.hess_p(l, m);
        values[in.hess_pos[static_cast<std::size_t>(l * kMaxLocal + m)]] +=
            objective_factor * h + time_multiplier * t.d2h(l, m);
      }
    }
  }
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
  const int N = data_.num_points;
  if (a.size() != N - 1 || b.size() != N) {
    throw std::invalid_argument("PathParameterProblem::pack: a must have dim N - 1 and b dim N");
  }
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
                                                               const PathProblemOptions& options) {
  return std::make_unique<detail::PathParameterNlp>(data, options);
}

}  // namespace catchopt
