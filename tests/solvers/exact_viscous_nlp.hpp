#pragma once
// The exact midpoint problem with viscous friction as a non-convex NLP,
// written independently of the library's problem classes, for the
// sequential convex programme's test: speed variables with equalities
//   e_i^2 = b_i,   w_i^2 = (b_i + b_{i+1}) / 2,
// the exact midpoint torque m a_i + c b_mid + g + fv w_i within the limits
// (a_i = (b_{i+1} - b_i) / (2 ds)), dt_i = 2 ds / (e_i + e_{i+1}), and T or E.
// Variables: b_0..b_{N-1}, e_0..e_{N-1}, w_0..w_{N-2}. Exact Hessian.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "catchopt/problems/nonlinear_program.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt::testing {

class ExactViscousNlp final : public NonlinearProgram {
 public:
  ExactViscousNlp(const PathParameterData& data, bool energy) : d_(data), energy_(energy) {
    N_ = d_.num_points;
    K_ = N_ - 1;
    nq_ = d_.numJoints();
    time_row_ = (N_ - 2) + K_ + K_ * nq_;
    rows_ = time_row_ + (d_.t_catch ? 1 : 0);
    buildJacobian();
    buildHessian();
  }
  std::string name() const override { return "exact_viscous_midpoint"; }
  int numVariables() const override { return 2 * N_ + K_; }
  int numConstraints() const override { return rows_; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setZero();
    upper.setConstant(kInfinity);
    lower[b(0)] = upper[b(0)] = d_.b_init;
    lower[e(0)] = upper[e(0)] = std::sqrt(d_.b_init);
    lower[b(N_ - 1)] = upper[b(N_ - 1)] = *d_.b_end;
    lower[e(N_ - 1)] = upper[e(N_ - 1)] = std::sqrt(*d_.b_end);
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setZero();
    upper.setZero();
    for (int i = 0; i < K_; ++i) {
      for (int j = 0; j < nq_; ++j) {
        lower[torqueRow(i, j)] = d_.tau_min[j];
        upper[torqueRow(i, j)] = d_.tau_max[j];
      }
    }
    if (d_.t_catch) {
      lower[time_row_] = -kInfinity;
      upper[time_row_] = *d_.t_catch;
    }
  }
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x) const override {
    // A slow, generic profile: b = 1 inside, the ends fixed.
    Eigen::VectorXd bs = Eigen::VectorXd::Ones(N_);
    bs[0] = d_.b_init;
    bs[N_ - 1] = *d_.b_end;
    for (int i = 0; i < N_; ++i) {
      x[b(i)] = bs[i];
      x[e(i)] = std::sqrt(bs[i]);
    }
    for (int i = 0; i < K_; ++i) x[w(i)] = std::sqrt(0.5 * (bs[i] + bs[i + 1]));
  }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    double f = 0.0;
    for (int i = 0; i < K_; ++i) f += power(x, i) * dt(x, i);
    return f;
  }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g.setZero();
    for (int i = 0; i < K_; ++i) {
      const double h = dt(x, i), p = power(x, i), u = x[e(i)] + x[e(i + 1)];
      const double dh = -2.0 * d_.ds / (u * u);
      g[e(i)] += p * dh;
      g[e(i + 1)] += p * dh;
      if (!energy_) continue;
      for (int j = 0; j < nq_; ++j) {
        const std::array<double, 3> c = coef(i, j);
        const double dp = 2.0 * tau(x, i, j) / (d_.tau_max[j] * d_.tau_max[j]);
        g[b(i)] += h * dp * c[0];
        g[b(i + 1)] += h * dp * c[1];
        g[w(i)] += h * dp * c[2];
      }
    }
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (int i = 1; i + 1 < N_; ++i) g[i - 1] = x[e(i)] * x[e(i)] - x[b(i)];
    for (int i = 0; i < K_; ++i) g[N_ - 2 + i] = x[w(i)] * x[w(i)] - 0.5 * (x[b(i)] + x[b(i + 1)]);
    for (int i = 0; i < K_; ++i) {
      for (int j = 0; j < nq_; ++j) g[torqueRow(i, j)] = tau(x, i, j);
    }
    if (d_.t_catch) {
      double total = 0.0;
      for (int i = 0; i < K_; ++i) total += dt(x, i);
      g[time_row_] = total;
    }
  }
  const SparsityPattern& jacobianStructure() const override { return jacobian_; }
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v) const override {
    int k = 0;
    for (int i = 1; i + 1 < N_; ++i) {
      v[k++] = 2.0 * x[e(i)];
      v[k++] = -1.0;
    }
    for (int i = 0; i < K_; ++i) {
      v[k++] = 2.0 * x[w(i)];
      v[k++] = -0.5;
      v[k++] = -0.5;
    }
    for (int i = 0; i < K_; ++i) {
      for (int j = 0; j < nq_; ++j) {
        for (const double c : coef(i, j)) v[k++] = c;
      }
    }
    if (d_.t_catch) {
      for (int i = 0; i < N_; ++i) v[k + i] = 0.0;
      for (int i = 0; i < K_; ++i) {
        const double u = x[e(i)] + x[e(i + 1)], dh = -2.0 * d_.ds / (u * u);
        v[k + i] += dh;
        v[k + i + 1] += dh;
      }
    }
  }
  const SparsityPattern& hessianStructure() const override { return hessian_; }
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma, const Eigen::Ref<const Eigen::VectorXd>& y,
                     Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setZero();
    auto add = [&](int r, int c, double value) { v[hessian_index_.at({std::max(r, c), std::min(r, c)})] += value; };
    for (int i = 1; i + 1 < N_; ++i) add(e(i), e(i), 2.0 * y[i - 1]);
    for (int i = 0; i < K_; ++i) add(w(i), w(i), 2.0 * y[N_ - 2 + i]);
    const double time_weight = d_.t_catch ? y[time_row_] : 0.0;
    for (int i = 0; i < K_; ++i) {
      const double u = x[e(i)] + x[e(i + 1)];
      const double h = dt(x, i), dh = -2.0 * d_.ds / (u * u), d2h = 4.0 * d_.ds / (u * u * u);
      const double p = power(x, i);
      const double weight = sigma * p + time_weight;
      add(e(i), e(i), weight * d2h);
      add(e(i + 1), e(i + 1), weight * d2h);
      add(e(i + 1), e(i), weight * d2h);
      if (!energy_) continue;
      const std::array<int, 3> local = {b(i), b(i + 1), w(i)};
      std::array<double, 3> dp{};
      for (int j = 0; j < nq_; ++j) {
        const std::array<double, 3> c = coef(i, j);
        const double t2 = d_.tau_max[j] * d_.tau_max[j];
        for (int l = 0; l < 3; ++l) {
          dp[static_cast<std::size_t>(l)] += 2.0 * tau(x, i, j) * c[static_cast<std::size_t>(l)] / t2;
          for (int m = 0; m <= l; ++m) {
            add(local[static_cast<std::size_t>(l)], local[static_cast<std::size_t>(m)],
                sigma * h * 2.0 * c[static_cast<std::size_t>(l)] * c[static_cast<std::size_t>(m)] / t2);
          }
        }
      }
      for (int l = 0; l < 3; ++l) {
        add(local[static_cast<std::size_t>(l)], e(i), sigma * dp[static_cast<std::size_t>(l)] * dh);
        add(local[static_cast<std::size_t>(l)], e(i + 1), sigma * dp[static_cast<std::size_t>(l)] * dh);
      }
    }
  }

  /// b from x.
  Eigen::VectorXd profile(const Eigen::VectorXd& x) const { return x.head(N_); }

 private:
  int b(int i) const { return i; }
  int e(int i) const { return N_ + i; }
  int w(int i) const { return 2 * N_ + i; }
  int torqueRow(int i, int j) const { return (N_ - 2) + K_ + i * nq_ + j; }
  // d tau_ij / d(b_i, b_{i+1}, w_i).
  std::array<double, 3> coef(int i, int j) const {
    const double m = d_.m_mid(j, i) / (2.0 * d_.ds), c = 0.5 * d_.c_mid(j, i);
    return {-m + c, m + c, d_.fv_mid(j, i)};
  }
  double tau(const Eigen::Ref<const Eigen::VectorXd>& x, int i, int j) const {
    const std::array<double, 3> c = coef(i, j);
    return c[0] * x[b(i)] + c[1] * x[b(i + 1)] + c[2] * x[w(i)] + d_.g_mid(j, i);
  }
  double dt(const Eigen::Ref<const Eigen::VectorXd>& x, int i) const {
    return 2.0 * d_.ds / (x[e(i)] + x[e(i + 1)]);
  }
  double power(const Eigen::Ref<const Eigen::VectorXd>& x, int i) const {
    if (!energy_) return 1.0;
    double p = 0.0;
    for (int j = 0; j < nq_; ++j) p += std::pow(tau(x, i, j) / d_.tau_max[j], 2);
    return p;
  }
  void buildJacobian() {
    auto push = [this](int r, int c) {
      jacobian_.rows.push_back(r);
      jacobian_.cols.push_back(c);
    };
    for (int i = 1; i + 1 < N_; ++i) {
      push(i - 1, e(i));
      push(i - 1, b(i));
    }
    for (int i = 0; i < K_; ++i) {
      push(N_ - 2 + i, w(i));
      push(N_ - 2 + i, b(i));
      push(N_ - 2 + i, b(i + 1));
    }
    for (int i = 0; i < K_; ++i) {
      for (int j = 0; j < nq_; ++j) {
        push(torqueRow(i, j), b(i));
        push(torqueRow(i, j), b(i + 1));
        push(torqueRow(i, j), w(i));
      }
    }
    if (d_.t_catch) {
      for (int i = 0; i < N_; ++i) push(time_row_, e(i));
    }
  }
  void buildHessian() {
    auto entry = [this](int r, int c) {
      const std::pair<int, int> key{std::max(r, c), std::min(r, c)};
      if (hessian_index_.count(key) != 0) return;
      hessian_index_[key] = hessian_.size();
      hessian_.rows.push_back(key.first);
      hessian_.cols.push_back(key.second);
    };
    for (int i = 0; i < N_; ++i) entry(e(i), e(i));
    for (int i = 0; i < K_; ++i) {
      entry(w(i), w(i));
      entry(e(i + 1), e(i));
      const std::array<int, 3> local = {b(i), b(i + 1), w(i)};
      for (int l = 0; l < 3; ++l) {
        for (int m = 0; m <= l; ++m) entry(local[static_cast<std::size_t>(l)], local[static_cast<std::size_t>(m)]);
        entry(local[static_cast<std::size_t>(l)], e(i));
        entry(local[static_cast<std::size_t>(l)], e(i + 1));
      }
    }
  }

  const PathParameterData& d_;
  bool energy_;
  int N_ = 0, K_ = 0, nq_ = 0, rows_ = 0, time_row_ = 0;
  SparsityPattern jacobian_, hessian_;
  std::map<std::pair<int, int>, int> hessian_index_;
};

}  // namespace catchopt::testing
