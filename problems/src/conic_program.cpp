// The conic view of the path-parameter problems (conic_program.hpp).
#include "catchopt/problems/conic_program.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <span>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_parameter_problem.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/viscous_friction.hpp"

namespace catchopt {

std::string ConicProgram::invalidReason() const {
  const int n = numVariables(), m = numRows();
  if (G.rows() != m || G.cols() != n) return "G is " + std::to_string(G.rows()) + " x " + std::to_string(G.cols());
  int rows = num_linear;
  for (const int q : cone_dims) {
    if (q < 2) return "a second-order cone of dimension " + std::to_string(q);
    rows += q;
  }
  if (num_linear < 0 || rows != m) return "cone dimensions do not add up to the rows of G";
  if (!c.allFinite() || !h.allFinite()) return "c or h is not finite";
  for (int e = 0; e < G.nonZeros(); ++e) {
    if (!std::isfinite(G.valuePtr()[e])) return "G is not finite";
  }
  for (const int r : coupling_rows) {
    if (r < 0 || r >= num_linear) return "a coupling row outside the linear rows";
  }
  if (static_cast<int>(variable_stage.size()) != n) return "variable_stage has the wrong size";
  return "";
}

PathConicView::PathConicView(const PathParameterData& data, const PathObjectiveSpec& objective,
                             PathConstraintSet constraints, int spare_row_slots)
    : data_(data), objective_(objective), constraints_(std::move(constraints)), spare_row_slots_(spare_row_slots) {
  if (std::string error; !objective_.IsValid(&error)) throw InputError("objective: " + error);
  if (spare_row_slots_ < 0) throw InputError("spare_row_slots must be >= 0");
  validatePathParameterData(data_);
  layoutOf(data_, layout_);
  placeVariables();
  selectRows(data_, true, planes_, selection_);
  next_planes_.resize(planes_.size());
  next_selection_.resize(selection_.size());
  emitRows(true);
}

PathConicView::PathConicView(const PathParameterProblem& problem, int spare_row_slots)
    : PathConicView(problem.data(), problem.objectiveSpec(), problem.pathConstraints(), spare_row_slots) {}

void PathConicView::layoutOf(const PathParameterData& data, Layout& layout) {
  layout.row_lower.clear();
  layout.row_upper.clear();
  layout.point_lower.clear();
  layout.point_upper.clear();
  layout.num_points = data.num_points;
  layout.num_joints = data.numJoints();
  layout.b_end_fixed = data.b_end.has_value();
  layout.t_catch = totalTimeLimit(constraints_, data).has_value();
  // Every interval's rows, kept for appendHalfPlanes (one pass over the constraints).
  const auto per_interval = static_cast<std::size_t>(rowsPerInterval(constraints_, data));
  rows_.resize(per_interval * static_cast<std::size_t>(std::max(data.numIntervals(), 0)));
  std::vector<IntervalRow>& rows = rows_;
  for (int i = 0; i < data.numIntervals(); ++i) {
    std::size_t k = 0;
    const std::size_t first = static_cast<std::size_t>(i) * per_interval;
    for (const auto& constraint : constraints_) {
      const int count = constraint->rowsPerInterval(data);
      if (count == 0) continue;
      const std::span<IntervalRow> span(rows.data() + first + k, static_cast<std::size_t>(count));
      constraint->intervalRows(data, i, span);
      k += static_cast<std::size_t>(count);
    }
    for (std::size_t r = first; r < first + per_interval; ++r) {
      const IntervalRow& row = rows[r];
      layout.row_lower.push_back(row.lower > -kInfinity);
      layout.row_upper.push_back(row.upper < kInfinity);
    }
  }
  for (int i = 0; i < data.num_points; ++i) {
    const PointBound bound = pointBound(constraints_, data, i);
    layout.point_lower.push_back(bound.lower > 0.0);
    layout.point_upper.push_back(bound.upper < kInfinity);
  }
}

void PathConicView::placeVariables() {
  const int N = data_.num_points;
  const bool time = objective_.timeWeight() > 0.0 || layout_.t_catch;
  const bool energy = objective_.energyWeight() > 0.0;
  b_index_.assign(static_cast<std::size_t>(N), -1);
  e_index_.assign(static_cast<std::size_t>(N), -1);
  dt_index_.assign(static_cast<std::size_t>(N - 1), -1);
  w_index_.assign(static_cast<std::size_t>(N - 1), -1);
  program_.variable_stage.clear();
  int n = 0;
  const auto place = [&](std::vector<int>& index, int i) {
    index[static_cast<std::size_t>(i)] = n++;
    program_.variable_stage.push_back(i);
  };
  for (int i = 0; i < N; ++i) {
    const bool fixed = i == 0 || (i == N - 1 && layout_.b_end_fixed);
    if (!fixed) place(b_index_, i);
    place(e_index_, i);
    if (i == N - 1) break;
    if (time) place(dt_index_, i);
    if (energy) place(w_index_, i);
  }
  program_.c.setZero(n);
  for (int i = 0; i < N - 1; ++i) {
    if (dtIndex(i) >= 0) program_.c[dtIndex(i)] = objective_.timeWeight();
    if (wIndex(i) >= 0) program_.c[wIndex(i)] = objective_.energyWeight();
  }
  const int nq = data_.numJoints();
  tau_coef_.resize(nq, 2);
  tau_offset_.resize(nq);
  for (int columns = 1; columns <= kMaxEnergyColumns; ++columns) {
    const auto c = static_cast<std::size_t>(columns - 1);
    energy_tail_[c].resize(nq, columns);
    energy_qr_[c] = Eigen::HouseholderQR<Eigen::MatrixXd>(nq, columns);  // sized once: compute() allocates nothing
  }
  pack_coef_.resize(nq, 2);
  pack_tau_.resize(nq);
}

void intervalEnergyTorque(const PathParameterData& data, int i, Eigen::Ref<Eigen::MatrixXd> coef,
                          Eigen::Ref<Eigen::VectorXd> offset) {
  // tau = m a + c (b_i + b_{i+1}) / 2 + g, a = (b_{i+1} - b_i) / (2 ds): the
  // NLP view's energy torque (path_parameter_nlp.cpp, fillInterval), plus
  // fv sqrt(b_mid) by its tangent at the midpoint reference.
  const double ds = data.ds;
  coef.col(0) = -data.m_mid.col(i) / (2.0 * ds) + 0.5 * data.c_mid.col(i);
  coef.col(1) = data.m_mid.col(i) / (2.0 * ds) + 0.5 * data.c_mid.col(i);
  offset = data.g_mid.col(i);
  if (data.hasViscousFriction()) {
    const double x_ref = 0.5 * (data.viscous_reference[i] + data.viscous_reference[i + 1]);
    const double x_hi = 0.5 * (data.viscous_trust_upper[i] + data.viscous_trust_upper[i + 1]);
    const ViscousBound tangent = viscousBound(1.0, true, x_ref, x_hi);
    coef.col(0) += 0.5 * tangent.pieces[0].slope * data.fv_mid.col(i);
    coef.col(1) += 0.5 * tangent.pieces[0].slope * data.fv_mid.col(i);
    offset += tangent.pieces[0].offset * data.fv_mid.col(i);
  }
}

void PathConicView::energyTorque(int i, Eigen::Ref<Eigen::MatrixXd> coef, Eigen::Ref<Eigen::VectorXd> offset) const {
  intervalEnergyTorque(data_, i, coef, offset);
}

// Writes the rows of G and h: while sizing, collects triplets and h; while
// refilling, writes the values into the slots found after sizing, in the
// same order.
class PathConicView::RowWriter {
 public:
  RowWriter(bool sizing, std::vector<Eigen::Triplet<double>>& triplets, const std::vector<int>& slots, double* values,
            std::vector<double>& h_sized, Eigen::VectorXd& h)
      : sizing_(sizing), triplets_(triplets), slots_(slots), values_(values), h_sized_(h_sized), h_(h) {}

  void beginRow(double rhs) {
    ++row_;
    if (sizing_) {
      h_sized_.push_back(rhs);
    } else {
      h_[row_] = rhs;
    }
  }
  void entry(int col, double value) {
    if (col < 0) return;
    if (sizing_) {
      triplets_.emplace_back(row_, col, value);
    } else {
      values_[slots_[static_cast<std::size_t>(entry_++)]] = value;
    }
  }
  /// An entry of b_i, or its constant moved into h when b_i is fixed.
  void bEntry(int col, double value, double fixed_b) {
    if (col >= 0) {
      entry(col, value);
    } else {
      rhs() -= value * fixed_b;
    }
  }
  int row() const { return row_; }

 private:
  double& rhs() { return sizing_ ? h_sized_.back() : h_[row_]; }

  bool sizing_;
  std::vector<Eigen::Triplet<double>>& triplets_;
  const std::vector<int>& slots_;
  double* values_;
  std::vector<double>& h_sized_;
  Eigen::VectorXd& h_;
  int row_ = -1, entry_ = 0;
};

namespace {
/// The box edge standing in for an absent upper bound on b: a polygon that
/// reaches it is unbounded there, and keeps every row.
constexpr double kArtificialBound = 1e9;
}  // namespace

void PathConicView::appendHalfPlanes(const PathParameterData& data, int i, std::size_t& canonical,
                                     std::vector<HalfPlane>& planes) {
  // rows_: interval i's rows of data, written by layoutOf(data).
  const std::size_t per_interval = rows_.size() / static_cast<std::size_t>(data.numIntervals());
  const std::span<const IntervalRow> rows(rows_.data() + static_cast<std::size_t>(i) * per_interval, per_interval);
  const double ds = data.ds;
  for (const IntervalRow& row : rows) {
    // a = (b_{i+1} - b_i) / (2 ds) substituted; each side scaled to unit norm
    // (coefficients of moderate size: no hypot needed against overflow).
    const double c0 = row.b0 - row.a / (2.0 * ds), c1 = row.b1 + row.a / (2.0 * ds);
    const double norm = std::sqrt(c0 * c0 + c1 * c1), scale = norm > 0.0 ? 1.0 / norm : 1.0;
    if (layout_.row_upper[canonical]) planes.push_back({scale * c0, scale * c1, scale * (row.upper - row.offset)});
    if (layout_.row_lower[canonical]) planes.push_back({-scale * c0, -scale * c1, scale * (row.offset - row.lower)});
    ++canonical;
  }
}

void PathConicView::supportingRows(const PathParameterData& data, int i, const std::vector<HalfPlane>& planes,
                                   int begin, int end) {
  supporting_.clear();
  const auto keepAll = [&] {
    for (int r = begin; r < end; ++r) supporting_.push_back(r);
  };
  // The box of the point bounds (b >= 0 from the speed cone; a fixed b a point).
  double lo[2], hi[2];
  bool artificial[2];
  for (int e = 0; e < 2; ++e) {
    const int point = i + e;
    artificial[e] = false;
    if (bIndex(point) < 0) {
      lo[e] = hi[e] = point == 0 ? data.b_init : *data.b_end;
      continue;
    }
    const PointBound bound = pointBound(constraints_, data, point);
    lo[e] = std::max(bound.lower, 0.0);
    artificial[e] = !(bound.upper < kInfinity);
    hi[e] = artificial[e] ? kArtificialBound : bound.upper;
    if (!(lo[e] <= hi[e])) return keepAll();
  }
  // Sutherland-Hodgman: the box clipped by every half-plane in turn.
  polygon_.clear();
  for (const Vertex v : {Vertex{lo[0], lo[1]}, Vertex{hi[0], lo[1]}, Vertex{hi[0], hi[1]}, Vertex{lo[0], hi[1]}}) {
    polygon_.push_back(v);
  }
  for (int r = begin; r < end; ++r) {
    const HalfPlane& plane = planes[static_cast<std::size_t>(r)];
    const auto excess = [&](const Vertex& v) { return plane.c0 * v.x0 + plane.c1 * v.x1 - plane.rhs; };
    // Most rows do not cut the polygon: then it stays as it is.
    if (std::all_of(polygon_.begin(), polygon_.end(), [&](const Vertex& v) { return excess(v) <= 0.0; })) continue;
    clipByHalfPlane(polygon_, plane.c0, plane.c1, plane.rhs, clipped_);
    std::swap(polygon_, clipped_);
    if (polygon_.empty()) return keepAll();  // infeasible here: every row, for the certificate
  }
  double extent = 1.0;
  for (const Vertex& v : polygon_) {
    if ((artificial[0] && v.x0 >= 0.5 * kArtificialBound) || (artificial[1] && v.x1 >= 0.5 * kArtificialBound)) {
      return keepAll();
    }
    extent = std::max({extent, std::abs(v.x0), std::abs(v.x1)});
  }
  // A row is kept unless strictly slack at every vertex, with a margin far
  // above the clipping's rounding.
  for (int r = begin; r < end; ++r) {
    const HalfPlane& plane = planes[static_cast<std::size_t>(r)];
    const double margin = 1e-9 * (extent + std::abs(plane.rhs));
    double worst = -kInfinity;
    for (const Vertex& v : polygon_) worst = std::max(worst, plane.c0 * v.x0 + plane.c1 * v.x1 - plane.rhs);
    if (worst >= -margin) supporting_.push_back(r);
  }
}

bool PathConicView::selectRows(const PathParameterData& data, bool sizing, std::vector<HalfPlane>& planes,
                               std::vector<int>& selection) {
  const int intervals = data.numIntervals();
  std::size_t canonical = 0, slot = 0;
  planes.clear();
  if (sizing) {
    slot_count_.assign(static_cast<std::size_t>(intervals), 0);
    selection.clear();
  }
  for (int i = 0; i < intervals; ++i) {
    const int begin = static_cast<int>(planes.size());
    appendHalfPlanes(data, i, canonical, planes);
    const int end = static_cast<int>(planes.size());
    if (sizing) {
      polygon_.reserve(2 * static_cast<std::size_t>(end - begin) + 8);
      clipped_.reserve(2 * static_cast<std::size_t>(end - begin) + 8);
      supporting_.reserve(static_cast<std::size_t>(end - begin));
    }
    supportingRows(data, i, planes, begin, end);
    const int kept = static_cast<int>(supporting_.size());
    if (sizing) slot_count_[static_cast<std::size_t>(i)] = kept + std::min(end - begin - kept, spare_row_slots_);
    const int slots = slot_count_[static_cast<std::size_t>(i)];
    if (kept > slots) return false;
    for (int s = 0; s < slots; ++s) {
      // A spare slot repeats a kept row (any row if none is needed).
      const int index = kept > 0 ? supporting_[static_cast<std::size_t>(s % kept)] : begin;
      if (sizing) {
        selection.push_back(index);
      } else {
        selection[slot] = index;
      }
      ++slot;
    }
  }
  return true;
}

void PathConicView::emitRows(bool sizing) {
  std::vector<double> h_sized;
  if (sizing) triplets_.clear();
  RowWriter w(sizing, triplets_, value_slot_, program_.G.valuePtr(), h_sized, program_.h);
  emitLinearRows(w);
  program_.num_linear = w.row() + 1;
  emitCones(w);
  if (sizing) compressRows(w.row() + 1, h_sized);
}

double PathConicView::fixedB(int i) const { return i == 0 ? data_.b_init : (data_.b_end ? *data_.b_end : 0.0); }

void PathConicView::emitLinearRows(RowWriter& w) {
  // Stage by stage: the slots of every interval (its supporting row sides,
  // the file comment of conic_program.hpp), the point bounds, e_i <= sqrt(b_i)
  // of the fixed points; then T_catch.
  const int N = data_.num_points;
  std::size_t slot = 0;
  for (int i = 0; i < N; ++i) {
    if (i < N - 1) {
      for (int s = 0; s < slot_count_[static_cast<std::size_t>(i)]; ++s, ++slot) {
        const HalfPlane& plane = planes_[static_cast<std::size_t>(selection_[slot])];
        w.beginRow(plane.rhs);
        w.bEntry(bIndex(i), plane.c0, fixedB(i));
        w.bEntry(bIndex(i + 1), plane.c1, fixedB(i + 1));
      }
    }
    if (bIndex(i) >= 0) {
      const PointBound bound = pointBound(constraints_, data_, i);
      if (layout_.point_lower[static_cast<std::size_t>(i)]) {
        w.beginRow(-bound.lower);
        w.entry(bIndex(i), -1.0);
      }
      if (layout_.point_upper[static_cast<std::size_t>(i)]) {
        w.beginRow(bound.upper);
        w.entry(bIndex(i), 1.0);
      }
    } else {
      w.beginRow(std::sqrt(std::max(fixedB(i), 0.0)));
      w.entry(eIndex(i), 1.0);
    }
  }
  program_.coupling_rows.clear();
  if (layout_.t_catch) {
    w.beginRow(*totalTimeLimit(constraints_, data_));
    for (int i = 0; i < N - 1; ++i) w.entry(dtIndex(i), 1.0);
    program_.coupling_rows.push_back(w.row());
  }
}

void PathConicView::emitCones(RowWriter& w) {
  // Stage by stage (file comment of conic_program.hpp).
  const int N = data_.num_points;
  const double k = 2.0 * std::sqrt(2.0 * data_.ds);
  program_.cone_dims.clear();
  for (int i = 0; i < N; ++i) {
    if (bIndex(i) >= 0) {  // (b + 1, b - 1, 2 e)
      w.beginRow(1.0);
      w.entry(bIndex(i), -1.0);
      w.beginRow(-1.0);
      w.entry(bIndex(i), -1.0);
      w.beginRow(0.0);
      w.entry(eIndex(i), -2.0);
      program_.cone_dims.push_back(3);
    }
    if (i == N - 1) break;
    // (u + sig, u - sig, ...) with sig = e_i + e_{i+1}, u = dt_i or w_i.
    const auto coneHead = [&](int u) {
      w.beginRow(0.0);
      w.entry(u, -1.0);
      w.entry(eIndex(i), -1.0);
      w.entry(eIndex(i + 1), -1.0);
      w.beginRow(0.0);
      w.entry(u, -1.0);
      w.entry(eIndex(i), 1.0);
      w.entry(eIndex(i + 1), 1.0);
    };
    if (dtIndex(i) >= 0) {
      coneHead(dtIndex(i));
      w.beginRow(k);
      program_.cone_dims.push_back(3);
    }
    if (wIndex(i) >= 0) {
      coneHead(wIndex(i));
      program_.cone_dims.push_back(2 + emitEnergyTail(w, i));
    }
  }
}

int PathConicView::emitEnergyTail(RowWriter& w, int i) {
  // The tail 2 sqrt(2 ds) tau_i / tau_max is affine in the free b of
  // (b_i, b_{i+1}): T y with T = [the free b's columns, the constant]
  // (nq x r, r <= 3) and y = (free b's, 1). With T = Q R (Householder QR,
  // Q^T Q = I) ||T y|| = ||R y||, so the r rows R y state the same cone in
  // r instead of nq rows (for the IRB 120 the energy cone is a Q^5, not a
  // Q^8). Each row of R is signed so that its diagonal is >= 0: the factor
  // is then unique and moves smoothly with the numbers, so a warm start's
  // dual tail, in R's row basis, stays meaningful from one sample to the next.
  const int nq = data_.numJoints();
  const double k = 2.0 * std::sqrt(2.0 * data_.ds);
  energyTorque(i, tau_coef_, tau_offset_);
  int free_columns[2], free = 0;
  for (int e = 0; e < 2; ++e) {
    if (bIndex(i + e) >= 0) free_columns[free++] = e;
  }
  const int r = free + 1;
  if (nq <= r) {  // nothing to compress: the rows as they are
    for (int j = 0; j < nq; ++j) {
      const double scale = k / data_.tau_max[j];
      w.beginRow(scale * tau_offset_[j]);
      w.bEntry(bIndex(i), -scale * tau_coef_(j, 0), fixedB(i));
      w.bEntry(bIndex(i + 1), -scale * tau_coef_(j, 1), fixedB(i + 1));
    }
    return nq;
  }
  Eigen::MatrixXd& tail = energy_tail_[static_cast<std::size_t>(r - 1)];
  for (int j = 0; j < nq; ++j) {
    const double scale = k / data_.tau_max[j];
    double constant = tau_offset_[j];
    for (int e = 0; e < 2; ++e) {
      if (bIndex(i + e) < 0) constant += tau_coef_(j, e) * fixedB(i + e);
    }
    for (int c = 0; c < free; ++c) tail(j, c) = scale * tau_coef_(j, free_columns[c]);
    tail(j, free) = scale * constant;
  }
  Eigen::HouseholderQR<Eigen::MatrixXd>& qr = energy_qr_[static_cast<std::size_t>(r - 1)];
  qr.compute(tail);
  const Eigen::MatrixXd& packed = qr.matrixQR();  // R in the upper triangle
  for (int row = 0; row < r; ++row) {
    const double sign = packed(row, row) < 0.0 ? -1.0 : 1.0;
    w.beginRow(sign * packed(row, free));  // s = R y: the constant to h, the b's to -G
    for (int c = row; c < free; ++c) w.entry(bIndex(i + free_columns[c]), -sign * packed(row, c));
  }
  return r;
}

void PathConicView::compressRows(int m, const std::vector<double>& h_sized) {
  const int n = static_cast<int>(program_.c.size());
  program_.h = Eigen::Map<const Eigen::VectorXd>(h_sized.data(), m);
  program_.G.resize(m, n);
  program_.G.setFromTriplets(triplets_.begin(), triplets_.end());
  // Every emitted entry's slot in the compressed matrix (no duplicates:
  // each row names a variable once).
  value_slot_.resize(triplets_.size());
  for (std::size_t e = 0; e < triplets_.size(); ++e) {
    const int row = triplets_[e].row(), col = triplets_[e].col();
    const int* inner = program_.G.innerIndexPtr();
    const int begin = program_.G.outerIndexPtr()[row], end = program_.G.outerIndexPtr()[row + 1];
    value_slot_[e] = static_cast<int>(std::lower_bound(inner + begin, inner + end, col) - inner);
  }
}

bool PathConicView::update(const PathParameterData& data) {
  validatePathParameterData(data);
  return updateValidated(data);
}

bool PathConicView::update(const PathParameterProblem& problem) { return updateValidated(problem.data()); }

bool PathConicView::updateValidated(const PathParameterData& data) {
  layoutOf(data, next_layout_);
  if (next_layout_ != layout_) return false;
  if (!selectRows(data, false, next_planes_, next_selection_)) return false;
  data_ = data;
  std::swap(planes_, next_planes_);
  std::swap(selection_, next_selection_);
  emitRows(false);
  return true;
}

void PathConicView::unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const {
  const int N = data_.num_points;
  b.resize(N);
  a.resize(N - 1);
  for (int i = 0; i < N; ++i) {
    b[i] = bIndex(i) >= 0 ? x[bIndex(i)] : (i == 0 ? data_.b_init : *data_.b_end);
  }
  for (int i = 0; i < N - 1; ++i) a[i] = (b[i + 1] - b[i]) / (2.0 * data_.ds);
}

void PathConicView::pack(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) const {
  const int N = data_.num_points;
  const auto root = [&](int i) { return std::sqrt(std::max(b[i], 0.0)); };
  for (int i = 0; i < N; ++i) {
    if (bIndex(i) >= 0) x[bIndex(i)] = std::max(b[i], 0.0);
    x[eIndex(i)] = root(i);
  }
  for (int i = 0; i < N - 1; ++i) {
    const double sigma = std::max(root(i) + root(i + 1), 1e-12);
    if (dtIndex(i) >= 0) x[dtIndex(i)] = 2.0 * data_.ds / sigma;
    if (wIndex(i) >= 0) x[wIndex(i)] = 2.0 * data_.ds * normalizedTorqueSquared(i, b) / sigma;
  }
}

double PathConicView::normalizedTorqueSquared(int i, const Eigen::Ref<const Eigen::VectorXd>& b) const {
  energyTorque(i, pack_coef_, pack_tau_);
  pack_tau_ += pack_coef_.col(0) * b[i] + pack_coef_.col(1) * b[i + 1];
  return pack_tau_.cwiseQuotient(data_.tau_max).squaredNorm();
}

double PathConicView::objectiveAt(const Eigen::Ref<const Eigen::VectorXd>& b) const {
  double duration = 0.0, energy = 0.0;
  for (int i = 0; i < data_.num_points - 1; ++i) {
    const double dt = 2.0 * data_.ds / (std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b[i + 1], 0.0)));
    duration += dt;
    energy += normalizedTorqueSquared(i, b) * dt;
  }
  return objective_.timeWeight() * duration + objective_.energyWeight() * energy;
}

}  // namespace catchopt
