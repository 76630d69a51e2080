// PathParameterData from a robot, a path and the settings: the grid of the
// shrinking horizon and the path-dynamics coefficients on it.
#include "catchopt/problems/path_parameter_builder.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/viscous_friction.hpp"
#include "torque_curvature.hpp"

namespace catchopt {

namespace {
// The coefficients PathParameterData keeps of one computePathDynamics call
// (copies into matrices of the same size allocate nothing).
void copyCoefficients(const PathDynamicsCoefficients& from, Eigen::MatrixXd& m, Eigen::MatrixXd& c,
                      Eigen::MatrixXd& g, Eigen::MatrixXd& dq, Eigen::MatrixXd& ddq) {
  m = from.m;
  c = from.c;
  g = from.g;
  dq = from.dq;
  ddq = from.ddq;
}

// Columns first, first + stride, ... (count of them) of from into to.
void takeColumns(const PathDynamicsCoefficients& from, int first, int stride, int count,
                 PathDynamicsCoefficients& to) {
  to.resize(static_cast<int>(from.q.rows()), count);
  for (int k = 0; k < count; ++k) {
    const int column = first + k * stride;
    to.s[k] = from.s[column];
    to.q.col(k) = from.q.col(column);
    to.dq.col(k) = from.dq.col(column);
    to.ddq.col(k) = from.ddq.col(column);
    to.m.col(k) = from.m.col(column);
    to.c.col(k) = from.c.col(column);
    to.g.col(k) = from.g.col(column);
    to.fv.col(k) = from.fv.col(column);
  }
}
}  // namespace

bool PathParameterSettings::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (num_points < 2) return fail("N = " + std::to_string(num_points) + " must be >= 2");
  if (num_points > caps::kMaxGridPoints) {
    return fail("N = " + std::to_string(num_points) + " is above the cap on grid points, " +
                std::to_string(caps::kMaxGridPoints));
  }
  if (!(std::isfinite(s_begin) && s_begin >= 0.0 && s_begin < 1.0)) return fail("s_begin must be in [0, 1)");
  if (!(std::isfinite(b_init) && b_init >= 0.0)) return fail("b_init must be a finite number >= 0");
  if (b_end && !(std::isfinite(*b_end) && *b_end >= 0.0)) return fail("b_end must be a finite number >= 0");
  if (t_catch && !(std::isfinite(*t_catch) && *t_catch > 0.0)) return fail("t_catch must be a finite number > 0");
  if (!(std::isfinite(gamma) && gamma >= 0.0)) return fail("gamma must be a finite number >= 0");
  if (!(std::isfinite(b_init_speed_slack) && b_init_speed_slack >= 0.0)) {
    return fail("b_init_speed_slack must be a finite number >= 0");
  }
  if (tau_min.size() != tau_max.size()) return fail("tau_min and tau_max must both be given, of one dimension");
  if (tau_max.size() > 0) {
    if (!tau_min.allFinite() || !tau_max.allFinite()) return fail("torque limits must be finite");
    if (!(tau_min.array() < tau_max.array()).all()) return fail("tau_min must be < tau_max for every joint");
  }
  if (acceleration_limits &&
      !(acceleration_limit.size() > 0 && acceleration_limit.allFinite() && (acceleration_limit.array() > 0.0).all())) {
    return fail("acceleration limits are on but acceleration_limit is not given (finite, > 0)");
  }
  if (dense_samples < 0) return fail("dense_samples must be >= 0");
  if (dense_samples > caps::kMaxDenseSamplesPerInterval) {
    return fail("dense_samples must be <= " + std::to_string(caps::kMaxDenseSamplesPerInterval) +
                " (the cap on dense samples per interval)");
  }
  if (discretization == Discretization::kSafe && dense_samples < 4) {
    return fail("the safe discretization needs dense_samples >= 4 (its curvature bounds are sampled)");
  }
  return true;
}

PathParameterData buildPathParameterData(const Model& model, Data& data, const GeometricPath& path,
                                         const PathParameterSettings& settings) {
  PathParameterBuilder builder;
  return builder.build(model, data, path, settings);
}

namespace {
// The limits of settings (or the model's) into out; InputError as documented.
void fillLimits(const Model& model, const PathParameterSettings& settings, PathParameterData& out) {
  const int nq = model.nq;
  if (settings.tau_max.size() > 0) {
    if (settings.tau_max.size() != nq) throw InputError("torque limits must have dim " + std::to_string(nq));
    out.tau_min = settings.tau_min;
    out.tau_max = settings.tau_max;
  } else {
    if (!(model.effort_limit.array() > 0.0).all()) {
      throw InputError("the robot '" + model.name + "' has no positive effort limit for every joint; give torque limits");
    }
    out.tau_min = -model.effort_limit;
    out.tau_max = model.effort_limit;
  }
  if (!settings.velocity_limits) {
    out.velocity_limit.resize(0);
    out.dq_squared_max.resize(0, 0);
    out.dq_dense.resize(0, 0);
    out.speed_samples_per_interval = 0;
  }
  if (settings.velocity_limits) {
    if (!(model.velocity_limit.size() == nq && (model.velocity_limit.array() > 0.0).all())) {
      throw InputError("velocity limits are on but the robot has no positive velocity limit for every joint");
    }
    out.velocity_limit = model.velocity_limit;
  }
  if (!settings.acceleration_limits) out.acceleration_limit.resize(0);
  if (settings.acceleration_limits) {
    if (settings.acceleration_limit.size() != nq) {
      throw InputError("acceleration_limit must have dim " + std::to_string(nq));
    }
    out.acceleration_limit = settings.acceleration_limit;
  }
}
}  // namespace

const PathParameterData& PathParameterBuilder::build(const Model& model, Data& data, const GeometricPath& path,
                                                     const PathParameterSettings& settings) {
  if (std::string error; !settings.IsValid(&error)) throw InputError("path-parameter settings: " + error);
  const int nq = model.nq;
  if (path.dof() != nq) {
    throw InputError("the path has " + std::to_string(path.dof()) + " joints, the robot " + std::to_string(nq));
  }
  const int N = settings.num_points;
  const bool viscous = settings.friction == Friction::kCoulombViscous && model.viscous_friction.size() == nq &&
                       (model.viscous_friction.array() != 0.0).any();
  const bool same_sizes = data_.num_points == N && data_.m_mid.rows() == nq &&
                          data_.dense_samples == settings.dense_samples &&
                          data_.hasViscousFriction() == viscous &&
                          data_.discretization == settings.discretization;
  PathParameterData& out = data_;
  out.num_points = N;
  out.s_begin = settings.s_begin;
  out.ds = (1.0 - settings.s_begin) / (N - 1);
  out.b_init = settings.b_init;
  out.b_end = settings.b_end;
  out.t_catch = settings.t_catch;
  fillLimits(model, settings, out);

  evaluateCoefficients(model, data, path, settings.dense_samples);
  copyCoefficients(mid_, out.m_mid, out.c_mid, out.g_mid, out.dq_mid, out.ddq_mid);
  copyCoefficients(grid_, out.m_grid, out.c_grid, out.g_grid, out.dq_grid, out.ddq_grid);
  buildDense(model, settings);
  fillViscous(viscous);
  if (settings.velocity_limits) {
    speed_bound_.compute(path, out);
    if (settings.b_init_speed_slack > 0.0) {
      const double bound = pointBound(defaultPathConstraints(), out, 0).upper;
      if (out.b_init > bound && out.b_init <= bound * (1.0 + settings.b_init_speed_slack)) out.b_init = bound;
    }
  }
  if (!same_sizes) {
    validatePathParameterData(out);
    return out;
  }
  for (const Eigen::MatrixXd* m : {&out.m_mid, &out.c_mid, &out.g_mid, &out.dq_mid, &out.ddq_mid, &out.m_grid,
                                   &out.c_grid, &out.g_grid, &out.dq_grid, &out.ddq_grid, &out.m_dense, &out.c_dense,
                                   &out.g_dense, &out.torque_curvature_a, &out.torque_curvature_b,
                                   &out.torque_curvature_g,
                                   &out.dq_squared_max, &out.dq_dense, &out.fv_mid, &out.fv_grid, &out.fv_dense,
                                   &out.fv_interval_max, &out.fv_interval_min}) {
    if (!m->allFinite()) validatePathParameterData(out);  // throws, naming the matrix
  }
  return out;
}

void PathParameterBuilder::evaluateCoefficients(const Model& model, Data& data, const GeometricPath& path,
                                                int dense_samples) {
  const PathParameterData& out = data_;
  const int N = out.num_points, K = N - 1, S = dense_samples;
  // Midpoints s_{i+1/2} = s_i + ds / 2, grid points s_i, and the dense
  // samples s_i + (r / S) ds, r = 0..S-1, then s_{N-1}: r = 0 is s_i itself
  // and r = S / 2 the midpoint, to the bit (r / S = 1/2 exactly).
  s_mid_.resize(K);
  s_grid_.resize(N);
  for (int i = 0; i < N; ++i) s_grid_[i] = std::min(out.gridPoint(i), 1.0);
  for (int i = 0; i < K; ++i) s_mid_[i] = out.gridPoint(i) + 0.5 * out.ds;
  if (S > 0) {
    s_dense_.resize(S * K + 1);
    for (int i = 0; i < K; ++i) {
      for (int r = 0; r < S; ++r) {
        s_dense_[i * S + r] = std::min(out.gridPoint(i) + out.ds * (static_cast<double>(r) / S), 1.0);
      }
    }
    s_dense_[S * K] = s_grid_[K];
  }
  if (evaluation_ == PathDynamicsEvaluation::kThreePassEverySet) {
    computePathDynamicsThreePass(model, data, path, s_mid_, mid_);
    computePathDynamicsThreePass(model, data, path, s_grid_, grid_);
    if (S > 0) computePathDynamicsThreePass(model, data, path, s_dense_, dense_);
    return;
  }
  if (S == 0) {
    computePathDynamics(model, data, path, s_mid_, mid_);
    computePathDynamics(model, data, path, s_grid_, grid_);
    return;
  }
  computePathDynamics(model, data, path, s_dense_, dense_);
  takeColumns(dense_, 0, S, N, grid_);
  bool midpoints_sampled = S % 2 == 0;
  for (int i = 0; i < K && midpoints_sampled; ++i) midpoints_sampled = s_dense_[i * S + S / 2] == s_mid_[i];
  if (midpoints_sampled) {
    takeColumns(dense_, S / 2, S, K, mid_);
  } else {
    computePathDynamics(model, data, path, s_mid_, mid_);
  }
}

void PathParameterBuilder::buildDense(const Model& model, const PathParameterSettings& settings) {
  PathParameterData& out = data_;
  out.dense_samples = settings.dense_samples;
  out.discretization = settings.discretization;
  const int count = out.numDenseSamples();
  if (count == 0) {
    for (Eigen::MatrixXd* m : {&out.m_dense, &out.c_dense, &out.g_dense}) m->resize(0, 0);
  } else {
    out.m_dense = dense_.m;
    out.c_dense = dense_.c;
    out.g_dense = dense_.g;
  }
  if (out.discretization == Discretization::kSafe) {
    detail::fillTorqueCurvatureBounds(dense_, model.coulomb_friction, out);
  } else {
    for (Eigen::MatrixXd* m : {&out.torque_curvature_a, &out.torque_curvature_b, &out.torque_curvature_g,
                               &out.torque_jump}) {
      m->resize(0, 0);
    }
  }
}

void PathParameterBuilder::fillViscous(bool viscous) {
  PathParameterData& out = data_;
  out.friction = viscous ? Friction::kCoulombViscous : Friction::kCoulomb;
  if (!viscous) {
    for (Eigen::MatrixXd* m : {&out.fv_mid, &out.fv_grid, &out.fv_dense, &out.fv_interval_max, &out.fv_interval_min}) {
      m->resize(0, 0);
    }
    out.viscous_reference.resize(0);
    out.viscous_trust_upper.resize(0);
    return;
  }
  out.fv_mid = mid_.fv;
  out.fv_grid = grid_.fv;
  if (out.numDenseSamples() > 0) {
    out.fv_dense = dense_.fv;
  } else {
    out.fv_dense.resize(0, 0);
  }
  if (out.discretization == Discretization::kSafe) {
    // fv_j over interval i: the dense samples' extremes widened by their
    // largest step (a Lipschitz bound between samples, with a factor 2 to spare).
    const int nq = out.numJoints(), K = out.numIntervals(), S = out.dense_samples;
    out.fv_interval_max.resize(nq, K);
    out.fv_interval_min.resize(nq, K);
    for (int i = 0; i < K; ++i) {
      const auto block = dense_.fv.middleCols(i * S, S + 1);
      for (int j = 0; j < nq; ++j) {
        const auto row = block.row(j);
        const double step = (row.tail(S) - row.head(S)).cwiseAbs().maxCoeff();
        out.fv_interval_max(j, i) = row.maxCoeff() + step;
        out.fv_interval_min(j, i) = row.minCoeff() - step;
      }
    }
  } else {
    out.fv_interval_max.resize(0, 0);
    out.fv_interval_min.resize(0, 0);
  }
  // Keep a reference of this grid (the shrinking horizon sets its own after
  // the build); otherwise b_ref = 0 without a trust region: valid but loose
  // (the tangent at the floor), until a sequential convex step sets one.
  if (out.viscous_reference.size() != out.num_points) {
    out.viscous_reference = Eigen::VectorXd::Zero(out.num_points);
    out.viscous_trust_upper = Eigen::VectorXd::Constant(out.num_points, kInfinity);
    out.viscous_reference[0] = out.b_init;
    if (out.b_end) out.viscous_reference[out.num_points - 1] = *out.b_end;
  } else {
    catchopt::setViscousReference(out, out.viscous_reference);  // elementwise: aliasing is safe
  }
}

void JointSpeedBound::compute(const GeometricPath& path, PathParameterData& out) {
  const int nq = path.dof();
  const int K = out.numIntervals();
  constexpr int kSub = kSpeedBoundSubintervals;
  constexpr int kDense = kSpeedDenseSamplesPerInterval;
  static_assert(kSub % kDense == 0, "the dense samples are a subset of the bound's samples");
  q_.resize(nq);
  dq_.resize(nq);
  ddq_.resize(nq);
  dq_samples_.resize(nq, kSub + 1);
  ddq_samples_.resize(nq, kSub + 1);
  out.dq_squared_max.resize(nq, K);
  out.speed_samples_per_interval = kDense;
  out.dq_dense.resize(nq, kDense * K + 1);
  const double h = out.ds / kSub;
  for (int i = 0; i < K; ++i) {
    for (int k = 0; k <= kSub; ++k) {
      // The interval's end is s_{i+1} itself (clamped at 1 against round-off).
      const double s = std::min(k == kSub ? out.gridPoint(i + 1) : out.gridPoint(i) + k * h, 1.0);
      path.evaluate(s, q_, dq_, ddq_);
      dq_samples_.col(k) = dq_;
      ddq_samples_.col(k) = ddq_;
      if (k % (kSub / kDense) == 0) out.dq_dense.col(i * kDense + k / (kSub / kDense)) = dq_;
    }
    for (int j = 0; j < nq; ++j) {
      const auto d = dq_samples_.row(j).array().abs();
      const auto e = ddq_samples_.row(j);
      // The largest step of q'' between neighbouring samples widens each
      // piece's |q''| bound (header: why this bounds q'' between the samples).
      const double step = (e.tail(kSub) - e.head(kSub)).cwiseAbs().maxCoeff();
      double bound = d.maxCoeff();
      for (int k = 0; k < kSub; ++k) {
        const double L = std::max(std::abs(e[k]), std::abs(e[k + 1])) + step;
        bound = std::max(bound, 0.5 * (d[k] + d[k + 1] + L * h));
      }
      out.dq_squared_max(j, i) = bound * bound;
    }
  }
}

}  // namespace catchopt
