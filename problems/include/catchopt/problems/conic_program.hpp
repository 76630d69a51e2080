#pragma once
// The conic view of the path-parameter problems: time, energy and
// time-energy, with every constraint kind of a PathConstraintSet, stated
// once as a second-order cone program (SOCP), beside the NLP view
// (path_parameter_problems.hpp) and its residual form.
//
//   min c^T x   s.t.   G x + s = h,   s in K = R^l_+ x Q^{q_1} x ... x Q^{q_p},
//   Q^q = {(u_0, u_1) in R x R^{q-1} : u_0 >= ||u_1||}.
//
// Variables, stage by stage (stage i = grid point i and interval i):
//   b_i  (free points only: b_0 = b_init and a set b_end are constants),
//   e_i  (speed, e_i <= sqrt(b_i)),
//   dt_i (interval time; with a time weight or a T_catch limit),
//   w_i  (interval energy; with an energy weight),
// and a_i = (b_{i+1} - b_i) / (2 ds) substituted, so the program has no
// equality rows. The rotated cones 2 u v >= ||r||^2 are written as
// ||(u - v, sqrt(2) r)|| <= u + v (Verscheure et al., IEEE TAC 2009, eq. 21-24):
//   speed   e_i^2 <= b_i                      (b_i + 1, b_i - 1, 2 e_i) in Q^3
//           (fixed b_i: the linear row e_i <= sqrt(b_i))
//   time    dt_i (e_i + e_{i+1}) >= 2 ds      (dt_i + sig_i, dt_i - sig_i, 2 sqrt(2 ds)) in Q^3
//   energy  w_i (e_i + e_{i+1}) >= 2 ds ||tau_i / tau_max||^2
//                                             (w_i + sig_i, w_i - sig_i, R_i y_i) in Q^(r+2)
// (sig_i = e_i + e_{i+1}; tau_i the energy's torque of the NLP view: the
// midpoint torque, with viscous data its tangent at the reference). The
// tail 2 sqrt(2 ds) tau_i / tau_max is affine in the free b of (b_i, b_{i+1}),
// = T_i y_i with y_i = (those b's, 1) and T_i nq x r (r <= 3); R_i is the
// triangular factor of T_i = Q_i R_i (Householder QR, each row signed so
// that its diagonal is >= 0), so ||R_i y_i|| = ||T_i y_i||: the same cone in
// r tail rows instead of nq (a Q^5 instead of a Q^8 for six joints; the
// nq rows themselves when nq <= r). The
// objective is alpha sum dt_i + beta sum w_i. Every stage's rows touch
// only the variables of stages i and i + 1 (the band), except the one
// T_catch row sum dt_i <= T_catch, listed in coupling_rows: a backend
// treats it as a rank-one term. At the optimum e_i = sqrt(b_i) and
// dt_i, w_i equal the NLP view's interval time and energy, so both views
// have one optimum (tests/problems/test_conic_view.cpp).
//
// The linear rows: each side of each canonical interval row (constraint.hpp)
// in (b_i, b_{i+1}), scaled to unit coefficient norm, and the point bounds
// lower <= b_i <= upper of the free points. Which rows exist depends on
// which limits are finite, so update() compares that too.
//
// Redundant rows are dropped: on interval i every linear row lives in the
// plane (b_i, b_{i+1}), so the rows of all kinds (16 per joint in the safe
// scheme) cut one polygon P out of the box of the point bounds (b >= 0 is
// implied by the speed cone). A row whose slack is strictly positive at
// every vertex of P is slack on all of P, and dropping any set of such rows
// leaves P unchanged (a point just outside P would violate a kept row, by
// continuity and convexity): the program's feasible set and optimum are the
// same. An empty P, or one that reaches the artificial box of an absent
// upper bound, keeps every row. Each interval holds a fixed number of row
// slots (the supporting rows at construction plus spare_row_slots); a slot
// not needed repeats a kept row (the same half-plane twice), so G's pattern
// does not change with the numbers, and update() reports a new structure
// only if an interval needs more slots than it has. Spare slots are for a
// view that is updated (a session's re-solves, whose supporting rows change
// with the grid); every pass of a solve walks them, so a view solved once
// is built without (spare_row_slots 0: about a fifth fewer instructions per
// cold solve of the reference problem at N = 50, docs/backends.md).

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/SparseCore>
#include <array>
#include <string>
#include <vector>

#include "catchopt/problems/constraint.hpp"
#include "catchopt/problems/half_plane_polygon.hpp"
#include "catchopt/problems/path_objective.hpp"
#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

class PathParameterProblem;

/// min c^T x s.t. G x + s = h, s in R^l_+ x Q^{cone_dims[0]} x ...;
/// rows of G: the l linear rows first, then the cones in order.
struct ConicProgram {
  Eigen::VectorXd c, h;
  /// Row-major, so that a backend can walk each row (each cone) in place.
  Eigen::SparseMatrix<double, Eigen::RowMajor> G;
  int num_linear = 0;          ///< l
  std::vector<int> cone_dims;  ///< q_1 .. q_p, each >= 2
  /// Linear rows that couple every stage (the T_catch row): the rest of G
  /// is banded in the variable order.
  std::vector<int> coupling_rows;
  /// Stage of every variable (non-decreasing).
  std::vector<int> variable_stage;

  int numVariables() const { return static_cast<int>(c.size()); }
  int numRows() const { return static_cast<int>(h.size()); }
  /// Cone degree: l plus the number of second-order cones.
  int degree() const { return num_linear + static_cast<int>(cone_dims.size()); }
  /// Why the program is malformed (sizes, non-finite numbers), empty if fine.
  std::string invalidReason() const;
};

/// The energy's torque on interval i as an affine map of (b_i, b_{i+1}):
/// tau = coef.col(0) b_i + coef.col(1) b_{i+1} + offset (the NLP view's
/// midpoint torque, path_parameter_nlp.cpp; with viscous data its tangent at
/// the midpoint reference). coef: nq x 2, offset: nq. The one statement of it
/// for every view and backend that writes the energy in b.
void intervalEnergyTorque(const PathParameterData& data, int i, Eigen::Ref<Eigen::MatrixXd> coef,
                          Eigen::Ref<Eigen::VectorXd> offset);

/// The conic view of one path-parameter problem: built once for a
/// structure, its numbers replaced by update() without allocating.
class PathConicView {
 public:
  /// Spare row slots per interval of a view that is updated (the file comment).
  static constexpr int kDefaultSpareRowSlots = 4;

  /// Throws InputError for data that validatePathParameterData rejects or
  /// a negative spare_row_slots.
  PathConicView(const PathParameterData& data, const PathObjectiveSpec& objective,
                PathConstraintSet constraints = defaultPathConstraints(),
                int spare_row_slots = kDefaultSpareRowSlots);
  /// The view of problem's data, objective and constraint kinds.
  explicit PathConicView(const PathParameterProblem& problem, int spare_row_slots = kDefaultSpareRowSlots);

  /// Replaces every number with data's. Returns false (the view unchanged)
  /// if the structure differs: N, nq, which rows and bounds exist. Allocates
  /// nothing.
  bool update(const PathParameterData& data);
  /// update(problem.data()) without validating the data again: a
  /// PathParameterProblem validates its data when built and on each update
  /// (a session's re-solve would otherwise check every number twice).
  bool update(const PathParameterProblem& problem);

  const ConicProgram& program() const { return program_; }
  const PathParameterData& data() const { return data_; }
  const PathObjectiveSpec& objectiveSpec() const { return objective_; }

  /// b (dim N, constants included) and a (dim N - 1) from x.
  void unpack(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& a, Eigen::VectorXd& b) const;
  /// x from b (dim N; its fixed entries are ignored): e = sqrt(b), dt and w
  /// at their cone's boundary (the point the NLP view means by b).
  /// Allocates nothing; one view serves one thread at a time.
  void pack(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) const;
  /// The objective alpha T + beta E of the NLP view at b (dim N).
  double objectiveAt(const Eigen::Ref<const Eigen::VectorXd>& b) const;

  /// Variable indices (-1: absent; a fixed b_i).
  int bIndex(int i) const { return b_index_[static_cast<std::size_t>(i)]; }
  int eIndex(int i) const { return e_index_[static_cast<std::size_t>(i)]; }
  int dtIndex(int i) const { return dt_index_[static_cast<std::size_t>(i)]; }
  int wIndex(int i) const { return w_index_[static_cast<std::size_t>(i)]; }

  /// Spare row slots per interval beyond the supporting rows found at
  /// construction (the file comment).
  int spareRowSlots() const { return spare_row_slots_; }

 private:
  /// update() on data already validated.
  bool updateValidated(const PathParameterData& data);
  /// One present side of an interval row: c0 b_i + c1 b_{i+1} <= rhs, unit norm.
  struct HalfPlane {
    double c0 = 0.0, c1 = 0.0, rhs = 0.0;
  };
  using Vertex = PlaneVertex;
  /// Which rows exist: the structure update() must find unchanged.
  struct Layout {
    int num_points = 0, num_joints = 0;
    bool b_end_fixed = false, t_catch = false;
    std::vector<char> row_lower, row_upper;      ///< per canonical interval row (interval-major): side finite
    std::vector<char> point_lower, point_upper;  ///< per grid point: bound row present
    bool operator==(const Layout&) const = default;
  };
  /// data's layout into out and data's interval rows into rows_ (capacity
  /// kept: no allocation once sized).
  void layoutOf(const PathParameterData& data, Layout& out);
  void placeVariables();
  class RowWriter;
  /// Writes every row: sizing (triplets collected) or refilling (values in
  /// place). The one place the rows are stated: the linear rows, then the cones.
  void emitRows(bool sizing);
  void emitLinearRows(RowWriter& w);
  void emitCones(RowWriter& w);
  /// G compressed from the triplets (m rows) and each triplet's value slot.
  void compressRows(int m, const std::vector<double>& h_sized);
  /// The constant b_i of a fixed point (b_init, b_end).
  double fixedB(int i) const;
  /// The present sides of interval i's rows (data's numbers), appended to planes.
  void appendHalfPlanes(const PathParameterData& data, int i, std::size_t& canonical, std::vector<HalfPlane>& planes);
  /// Which of planes[begin, end) (interval i's) support its polygon, into
  /// supporting_ (every one if the polygon is empty or unbounded).
  void supportingRows(const PathParameterData& data, int i, const std::vector<HalfPlane>& planes, int begin, int end);
  /// The half-planes of every interval into planes and the slots of each
  /// (slot_count_ of them, padded) into selection; false if an interval
  /// needs more slots than it has. sizing: sets slot_count_ (allocates).
  bool selectRows(const PathParameterData& data, bool sizing, std::vector<HalfPlane>& planes,
                  std::vector<int>& selection);
  void energyTorque(int i, Eigen::Ref<Eigen::MatrixXd> coef, Eigen::Ref<Eigen::VectorXd> offset) const;
  /// Interval i's energy-cone tail rows (the file comment); returns how many.
  int emitEnergyTail(RowWriter& w, int i);
  /// ||tau_i / tau_max||^2 of the energy's torque at b (pack's scratch).
  double normalizedTorqueSquared(int i, const Eigen::Ref<const Eigen::VectorXd>& b) const;

  PathParameterData data_;
  PathObjectiveSpec objective_;
  PathConstraintSet constraints_;
  int spare_row_slots_ = kDefaultSpareRowSlots;
  Layout layout_, next_layout_;
  ConicProgram program_;
  std::vector<int> b_index_, e_index_, dt_index_, w_index_;
  std::vector<IntervalRow> rows_;  ///< canonical rows of every interval (interval-major), all kinds
  std::vector<HalfPlane> planes_, next_planes_;  ///< every interval's, in order
  std::vector<Vertex> polygon_, clipped_;
  std::vector<int> supporting_;
  std::vector<int> slot_count_;                  ///< row slots per interval
  std::vector<int> selection_, next_selection_;  ///< every interval's slots: index into planes_
  std::vector<Eigen::Triplet<double>> triplets_;
  std::vector<int> value_slot_;     ///< refill: k-th emitted entry -> G value index
  Eigen::MatrixXd tau_coef_;        ///< nq x 2, the energy torque's coefficients of (b_i, b_{i+1})
  Eigen::VectorXd tau_offset_;
  /// The energy tail's columns: the free b's of an interval and the constant.
  static constexpr int kMaxEnergyColumns = 3;
  std::array<Eigen::MatrixXd, kMaxEnergyColumns> energy_tail_;  ///< nq x r, by r = 1 .. 3
  std::array<Eigen::HouseholderQR<Eigen::MatrixXd>, kMaxEnergyColumns> energy_qr_;
  mutable Eigen::MatrixXd pack_coef_;  ///< pack() and objectiveAt(): no allocation
  mutable Eigen::VectorXd pack_tau_;
};

}  // namespace catchopt
