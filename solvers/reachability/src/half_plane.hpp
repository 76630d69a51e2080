#pragma once
// Internal: the stage half-planes alpha b_i + beta b_{i+1} <= gamma of
// catchopt's midpoint collocation (from the constraint objects' canonical
// rows) and their one-variable projection.

#include <vector>

#include "catchopt/problems/path_parameter_data.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt::detail::reachability {

/// alpha x + beta y <= gamma with (x, y) = (b_i, b_{i+1}), scaled so that
/// max(|alpha|, |beta|) == 1 (or both 0: a constant row 0 <= gamma).
struct HalfPlane {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
  LimitRef source;
};

/// Own bounds of grid point i: b_i >= 0, the velocity limits and the fixed
/// boundary values, each end tagged with the limit that sets it.
struct PointBounds {
  BInterval interval;
  LimitRef lower_source{LimitKind::kNonNegative, -1};
  LimitRef upper_source{LimitKind::kNonNegative, -1};
};

/// The kinds of one analysis and the scratch of their rows.
struct StageConstraints {
  StageConstraints(const PathConstraintSet& set, const PathParameterData& data);
  const PathConstraintSet& constraints;
  std::vector<IntervalRow> canonical;  ///< one interval's canonical rows (sized once)
  std::vector<HalfPlane> rows;         ///< their half-planes (capacity 2 per canonical row)
};

/// Fills stage.rows with the half-planes of interval i: each finite side of
/// each canonical row, upper then lower, kind by kind. zero_tolerance:
/// scaled coefficients below it are set to 0. Allocates nothing.
void stageHalfPlanes(const PathParameterData& data, int i, double zero_tolerance, StageConstraints& stage);

/// point i's bounds (0 <= b_i and every kind's); with_boundary: include
/// b_0 = b_init (i = 0) and b_{N-1} = b_end (i = N-1, if fixed).
PointBounds pointBounds(const PathConstraintSet& constraints, const PathParameterData& data, int i,
                        bool with_boundary);

/// The result of projecting a stage polygon onto one of its axes.
struct Projection {
  BInterval interval;
  bool empty = false;
  /// The limits behind the lower and the upper end (at most three each: two
  /// Fourier-Motzkin rows, or one row, or a box bound).
  std::vector<LimitRef> lower_sources, upper_sources;
  /// Set when a pair of parallel rows (or a constant row) contradicts itself.
  std::vector<LimitRef> contradiction_sources;
};

/// One row after dividing by the eliminated variable's |coefficient|:
/// +-u + coefficient v <= rhs.
struct EliminationRow {
  double coefficient = 0.0;
  double rhs = 0.0;
  const LimitRef* source = nullptr;
};

/// Scratch space of projectStage, reused across stages (no allocation once
/// grown to 2 nq + 1 rows per side).
struct ProjectionWorkspace {
  std::vector<EliminationRow> upper;  ///< rows u <= rhs - coefficient v
  std::vector<EliminationRow> lower;  ///< rows -u <= rhs - coefficient v
};

/// Projects { (x, y) : rows, x in x_box, y in y_box } onto x (keep_x) or
/// onto y, by Fourier-Motzkin elimination of the other variable (exact for a
/// convex polygon). tolerance: as ReachabilityOptions::interval_tolerance.
/// The source lists of out are filled only when the projection is empty.
void projectStage(const std::vector<HalfPlane>& rows, const PointBounds& x_box, const PointBounds& y_box, bool keep_x,
                  double zero_tolerance, double tolerance, ProjectionWorkspace& workspace, Projection& out);

}  // namespace catchopt::detail::reachability
