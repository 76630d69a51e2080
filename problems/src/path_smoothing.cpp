#include "catchopt/problems/path_smoothing.hpp"

#include <cmath>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/core/geometric_path.hpp"
#include "catchopt/core/model.hpp"
#include "catchopt/core/path/spline_path.hpp"

namespace catchopt {

bool PathSmoothingSettings::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (num_points < 3) return fail("num_points must be >= 3");
  if (num_points > caps::kMaxSmoothingPoints) {
    return fail("num_points must be <= " + std::to_string(caps::kMaxSmoothingPoints) + " (the cap on smoothed path points)");
  }
  for (double weight : {weight_gravity, weight_velocity, weight_acceleration}) {
    if (!(std::isfinite(weight) && weight >= 0.0)) return fail("weights must be finite and >= 0");
  }
  if (weight_velocity + weight_acceleration <= 0.0) {
    return fail("weight_velocity + weight_acceleration must be > 0 (else the path is not tied together)");
  }
  if (!(std::isfinite(hessian_step) && hessian_step > 0.0 && hessian_step < 1e-2)) {
    return fail("hessian_step must be in (0, 1e-2)");
  }
  return true;
}

void computeGravityJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            Eigen::Ref<Eigen::MatrixXd> jacobian) {
  const int n = model.nq;
  if (q.size() != n || jacobian.rows() != n || jacobian.cols() != n) {
    throw std::invalid_argument("computeGravityJacobian: q must have dim nq and jacobian be nq x nq");
  }
  forwardKinematics(model, data, q);
  const Eigen::Vector3d& g = model.gravity;
  // World axis z_i and origin o_i of joint i (body i's frame is joint i's),
  // and r_i = sum_{k >= i} m_k (c_k - o_i) from the subtree mass moments.
  thread_local std::vector<Eigen::Vector3d> axis, moment;
  axis.resize(n);
  moment.resize(n);
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // sum m_k c_k over the subtree
  double subtree_mass = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const Eigen::Isometry3d& body = data.placements[i + 1];
    const BodyInertia& inertia = model.inertias[i + 1];
    first_moment += inertia.mass * (body * inertia.com);
    subtree_mass += inertia.mass;
    axis[i] = body.linear() * model.joint_axes[i];
    moment[i] = first_moment - subtree_mass * body.translation();
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j >= i) {
        jacobian(i, j) = -g.dot(axis[i].cross(axis[j].cross(moment[j])));
      } else {
        jacobian(i, j) = -g.dot(axis[j].cross(axis[i]).cross(moment[i]) + axis[i].cross(axis[j].cross(moment[i])));
      }
    }
  }
}

struct PathSmoothingProblem::Workspace {
  explicit Workspace(const Model& model) : data(model) {}
  Data data;
};

namespace {

void checkEndPoints(const Model& model, const Eigen::VectorXd& q_init, const Eigen::VectorXd& q_catch) {
  const int n = model.nq;
  if (q_init.size() != n || q_catch.size() != n) {
    throw InputError("path smoothing: q_init and q_catch must have dim " + std::to_string(n));
  }
  if (!q_init.allFinite() || !q_catch.allFinite()) throw InputError("path smoothing: q_init and q_catch must be finite");
  for (const Eigen::VectorXd* q : {&q_init, &q_catch}) {
    if ((q->array() < model.position_lower.array() - 1e-12).any() ||
        (q->array() > model.position_upper.array() + 1e-12).any()) {
      throw InputError("path smoothing: q_init and q_catch must lie within the joint limits");
    }
  }
}

bool interiorPoint(int point, int count) { return point >= 1 && point <= count - 2; }

/// Residual Jacobian structure (values are written in the same order): the
/// gravity rows of the interior points (full n x n blocks), then the first
/// and second differences, each on the interior points they touch.
SparsityPattern smoothingResidualStructure(int n, int count) {
  auto var = [n](int point, int joint) { return (point - 1) * n + joint; };
  SparsityPattern structure;
  auto& rows = structure.rows;
  auto& cols = structure.cols;
  for (int k = 1; k <= count - 2; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        rows.push_back(k * n + i);
        cols.push_back(var(k, j));
      }
    }
  }
  const int first_rows = count * n;
  for (int k = 0; k <= count - 2; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int p : {k, k + 1}) {
        if (!interiorPoint(p, count)) continue;
        rows.push_back(first_rows + k * n + j);
        cols.push_back(var(p, j));
      }
    }
  }
  const int second_rows = first_rows + (count - 1) * n;
  for (int k = 1; k <= count - 2; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int p : {k - 1, k, k + 1}) {
        if (!interiorPoint(p, count)) continue;
        rows.push_back(second_rows + (k - 1) * n + j);
        cols.push_back(var(p, j));
      }
    }
  }
  return structure;
}

/// The difference terms' Hessian: a band per joint (same for every joint),
/// (N-2) x 3 with the entries (a, a), (a, a-1), (a, a-2).
Eigen::MatrixXd smoothingDifferenceBand(int count, double h, const PathSmoothingSettings& settings) {
  Eigen::MatrixXd band = Eigen::MatrixXd::Zero(count - 2, 3);
  auto addRow = [&](const std::vector<std::pair<int, double>>& terms, double scale) {
    for (const auto& [p, cp] : terms) {
      for (const auto& [r, cr] : terms) {
        if (!interiorPoint(p, count) || !interiorPoint(r, count) || r > p || p - r > 2) continue;
        band(p - 1, p - r) += scale * cp * cr;
      }
    }
  };
  for (int k = 0; k <= count - 2; ++k) addRow({{k, -1.0}, {k + 1, 1.0}}, settings.weight_velocity / h);
  for (int k = 1; k <= count - 2; ++k) {
    addRow({{k - 1, 1.0}, {k, -2.0}, {k + 1, 1.0}}, settings.weight_acceleration / (h * h * h));
  }
  return band;
}

/// Hessian structure (lower triangle): per point a full gravity block, then
/// the band to the two previous points, joint by joint.
SparsityPattern smoothingHessianStructure(int n, int count) {
  SparsityPattern structure;
  for (int a = 0; a < count - 2; ++a) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        structure.rows.push_back(a * n + i);
        structure.cols.push_back(a * n + j);
      }
    }
    for (int offset = 1; offset <= 2; ++offset) {
      if (a - offset < 0) continue;
      for (int j = 0; j < n; ++j) {
        structure.rows.push_back(a * n + j);
        structure.cols.push_back((a - offset) * n + j);
      }
    }
  }
  return structure;
}

}  // namespace

PathSmoothingProblem::PathSmoothingProblem(const Model& model, const Eigen::VectorXd& q_init,
                                           const Eigen::VectorXd& q_catch, const PathSmoothingSettings& settings)
    : model_(&model), q_init_(q_init), q_catch_(q_catch), settings_(settings) {
  std::string error;
  if (!settings.IsValid(&error)) throw InputError("path smoothing: " + error);
  checkEndPoints(model, q_init, q_catch);
  workspace_ = std::make_unique<Workspace>(model);
  const int count = settings.num_points;
  step_ = 1.0 / static_cast<double>(count - 1);
  residual_structure_ = smoothingResidualStructure(model.nq, count);
  difference_hessian_ = smoothingDifferenceBand(count, step_, settings);
  hessian_structure_ = smoothingHessianStructure(model.nq, count);
}

PathSmoothingProblem::~PathSmoothingProblem() = default;

int PathSmoothingProblem::numVariables() const { return (settings_.num_points - 2) * model_->nq; }

int PathSmoothingProblem::numResiduals() const { return (3 * settings_.num_points - 3) * model_->nq; }

void PathSmoothingProblem::variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const {
  const int n = model_->nq;
  for (int a = 0; a < settings_.num_points - 2; ++a) {
    lower.segment(a * n, n) = model_->position_lower;
    upper.segment(a * n, n) = model_->position_upper;
  }
}

void PathSmoothingProblem::startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const {
  const int n = model_->nq;
  for (int k = 1; k <= settings_.num_points - 2; ++k) {
    const double s = k * step_;
    x0.segment((k - 1) * n, n) = (1.0 - s) * q_init_ + s * q_catch_;
  }
}

Eigen::MatrixXd PathSmoothingProblem::points(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const int n = model_->nq;
  const int count = settings_.num_points;
  if (x.size() != numVariables()) throw std::invalid_argument("path smoothing: x has the wrong dimension");
  Eigen::MatrixXd result(count, n);
  result.row(0) = q_init_.transpose();
  result.row(count - 1) = q_catch_.transpose();
  for (int k = 1; k <= count - 2; ++k) result.row(k) = x.segment((k - 1) * n, n).transpose();
  return result;
}

Eigen::VectorXd PathSmoothingProblem::variables(const Eigen::MatrixXd& point_matrix) const {
  const int n = model_->nq;
  const int count = settings_.num_points;
  if (point_matrix.rows() != count || point_matrix.cols() != n) {
    throw InputError("path smoothing: points must be " + std::to_string(count) + " x " + std::to_string(n));
  }
  Eigen::VectorXd x(numVariables());
  for (int k = 1; k <= count - 2; ++k) x.segment((k - 1) * n, n) = point_matrix.row(k).transpose();
  return x;
}

Eigen::VectorXd PathSmoothingProblem::variablesFromPath(const GeometricPath& path) const {
  const int n = model_->nq;
  if (path.dof() != n) throw InputError("path smoothing: the path's dof differs from the model's");
  Eigen::MatrixXd point_matrix(settings_.num_points, n);
  Eigen::VectorXd q(n), dq(n), ddq(n);
  for (int k = 0; k < settings_.num_points; ++k) {
    path.evaluate(k * step_, q, dq, ddq);
    point_matrix.row(k) = q.transpose();
  }
  return variables(point_matrix);
}

void PathSmoothingProblem::residuals(const Eigen::Ref<const Eigen::VectorXd>& x,
                                     Eigen::Ref<Eigen::VectorXd> values) const {
  const int n = model_->nq;
  const int count = settings_.num_points;
  const Eigen::MatrixXd p = points(x);
  const double h = step_;
  Data& data = workspace_->data;
  const double gravity_scale = std::sqrt(settings_.weight_gravity * h);
  for (int k = 0; k < count; ++k) {
    computeGravity(*model_, data, p.row(k).transpose());
    values.segment(k * n, n) = gravity_scale * data.g;
  }
  const int first_rows = count * n;
  const double first_scale = std::sqrt(settings_.weight_velocity * h) / h;
  for (int k = 0; k <= count - 2; ++k) {
    values.segment(first_rows + k * n, n) = first_scale * (p.row(k + 1) - p.row(k)).transpose();
  }
  const int second_rows = first_rows + (count - 1) * n;
  const double second_scale = std::sqrt(settings_.weight_acceleration * h) / (h * h);
  for (int k = 1; k <= count - 2; ++k) {
    values.segment(second_rows + (k - 1) * n, n) =
        second_scale * (p.row(k + 1) - 2.0 * p.row(k) + p.row(k - 1)).transpose();
  }
}

void PathSmoothingProblem::gravityJacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  computeGravityJacobian(*model_, workspace_->data, q, jacobian);
}

void PathSmoothingProblem::residualJacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                  Eigen::Ref<Eigen::VectorXd> values) const {
  const int n = model_->nq;
  const int count = settings_.num_points;
  const double h = step_;
  if (x.size() != numVariables()) throw std::invalid_argument("path smoothing: x has the wrong dimension");
  auto interior = [count](int point) { return point >= 1 && point <= count - 2; };
  Eigen::MatrixXd jacobian(n, n);
  int index = 0;
  const double gravity_scale = std::sqrt(settings_.weight_gravity * h);
  for (int k = 1; k <= count - 2; ++k) {
    gravityJacobian(x.segment((k - 1) * n, n), jacobian);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) values(index++) = gravity_scale * jacobian(i, j);
    }
  }
  const double first_scale = std::sqrt(settings_.weight_velocity * h) / h;
  for (int k = 0; k <= count - 2; ++k) {
    for (int j = 0; j < n; ++j) {
      if (interior(k)) values(index++) = -first_scale;
      if (interior(k + 1)) values(index++) = first_scale;
    }
  }
  const double second_scale = std::sqrt(settings_.weight_acceleration * h) / (h * h);
  for (int k = 1; k <= count - 2; ++k) {
    for (int j = 0; j < n; ++j) {
      if (interior(k - 1)) values(index++) = second_scale;
      values(index++) = -2.0 * second_scale;
      if (interior(k + 1)) values(index++) = second_scale;
    }
  }
}

double PathSmoothingProblem::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::VectorXd r(numResiduals());
  residuals(x, r);
  return 0.5 * r.squaredNorm();
}

void PathSmoothingProblem::objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                             Eigen::Ref<Eigen::VectorXd> gradient) const {
  Eigen::VectorXd r(numResiduals());
  residuals(x, r);
  Eigen::VectorXd values(residual_structure_.size());
  residualJacobianValues(x, values);
  gradient.setZero();
  for (int e = 0; e < residual_structure_.size(); ++e) {
    gradient(residual_structure_.cols[e]) += values(e) * r(residual_structure_.rows[e]);
  }
}

void PathSmoothingProblem::hessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double objective_factor,
                                         const Eigen::Ref<const Eigen::VectorXd>&,
                                         Eigen::Ref<Eigen::VectorXd> values) const {
  const int n = model_->nq;
  const int count = settings_.num_points;
  const double weight = settings_.weight_gravity * step_;
  const double fd = settings_.hessian_step;
  Data& data = workspace_->data;
  Eigen::MatrixXd jacobian(n, n), plus(n, n), minus(n, n), block(n, n), second(n, n);
  int index = 0;
  for (int a = 0; a < count - 2; ++a) {
    const Eigen::VectorXd q = x.segment(a * n, n);
    computeGravity(*model_, data, q);
    const Eigen::VectorXd g = data.g;
    gravityJacobian(q, jacobian);
    // sum_i G_i d2G_i/dq2 = d/dq [(dG/dq)^T G], G held at its value at q.
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd shifted = q;
      shifted(j) += fd;
      gravityJacobian(shifted, plus);
      shifted(j) -= 2.0 * fd;
      gravityJacobian(shifted, minus);
      second.col(j) = (plus - minus).transpose() * g / (2.0 * fd);
    }
    block = weight * (jacobian.transpose() * jacobian + 0.5 * (second + second.transpose()));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        values(index++) = objective_factor * (block(i, j) + (i == j ? difference_hessian_(a, 0) : 0.0));
      }
    }
    for (int offset = 1; offset <= 2; ++offset) {
      if (a - offset < 0) continue;
      for (int j = 0; j < n; ++j) values(index++) = objective_factor * difference_hessian_(a, offset);
    }
  }
}

PathSmoothingCost PathSmoothingProblem::cost(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Eigen::MatrixXd p = points(x);
  const int count = settings_.num_points;
  const double h = step_;
  Data& data = workspace_->data;
  PathSmoothingCost result;
  for (int k = 0; k < count; ++k) {
    computeGravity(*model_, data, p.row(k).transpose());
    result.gravity += 0.5 * h * data.g.squaredNorm();
  }
  for (int k = 0; k <= count - 2; ++k) result.velocity += 0.5 * h * ((p.row(k + 1) - p.row(k)) / h).squaredNorm();
  for (int k = 1; k <= count - 2; ++k) {
    result.acceleration += 0.5 * h * ((p.row(k + 1) - 2.0 * p.row(k) + p.row(k - 1)) / (h * h)).squaredNorm();
  }
  result.total = settings_.weight_gravity * result.gravity + settings_.weight_velocity * result.velocity +
                 settings_.weight_acceleration * result.acceleration;
  return result;
}

SplinePath PathSmoothingProblem::toPath(const Eigen::Ref<const Eigen::VectorXd>& x) const { return SplinePath(points(x)); }

PathSmoothingCost pathSmoothingCost(const Model& model, const GeometricPath& path,
                                    const PathSmoothingSettings& settings) {
  Eigen::VectorXd q0(path.dof()), q1(path.dof()), dq(path.dof()), ddq(path.dof());
  path.evaluate(0.0, q0, dq, ddq);
  path.evaluate(1.0, q1, dq, ddq);
  const PathSmoothingProblem problem(model, q0, q1, settings);
  return problem.cost(problem.variablesFromPath(path));
}

}  // namespace catchopt
