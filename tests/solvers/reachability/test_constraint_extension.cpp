// A constraint kind of the test's own, defined here and nowhere else, is
// honoured by the NLP (rows, derivatives, a backend's optimum), the verifier
// and the reachability analysis: adding a kind is one class
// (docs/extending.md, "Adding a constraint").
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "catchopt/test_support/synthetic_data.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"
#include "catchopt/solvers/reachability_solver.hpp"

namespace catchopt {
namespace {

// A speed floor on some intervals: (b_i + b_{i+1}) / 2 >= floor for
// first <= i < last, one canonical row (A_a, A_b0, A_b1) = (0, 1/2, 1/2).
class SpeedFloorConstraint final : public PathConstraint {
 public:
  SpeedFloorConstraint(double floor, int first, int last) : floor_(floor), first_(first), last_(last) {}
  std::string_view name() const override { return "speed_floor"; }
  int rowsPerInterval(const PathParameterData& /*data*/) const override { return 1; }
  void intervalRows(const PathParameterData& /*data*/, int i, std::span<IntervalRow> rows) const override {
    IntervalRow& row = rows[0];
    row = IntervalRow{};
    row.b0 = row.b1 = 0.5;
    row.lower = (i >= first_ && i < last_) ? floor_ : -kInfinity;
    row.lower_source = {LimitKind::kOther, -1, name()};
  }

 private:
  double floor_;
  int first_, last_;
};

PathConstraintSet withFloor(double floor, int first, int last) {
  PathConstraintSet set = defaultPathConstraints();
  set.push_back(std::make_shared<SpeedFloorConstraint>(floor, first, last));
  return set;
}

// The one-joint line (catchopt/test_support/synthetic_data.hpp): path a_max = 5,
// ds = 0.05 on 21 points.
PathParameterData line() { return testing::lineData(21, 0.8, 0.5, 2.0); }

double minimumMidSpeed(const PathParameterProblem& problem, const SolveResult& result, int first, int last) {
  Eigen::VectorXd a, b;
  problem.unpack(result.x, a, b);
  double least = 1e300;
  for (int i = first; i < last; ++i) least = std::min(least, 0.5 * (b[i] + b[i + 1]));
  return least;
}

TEST(ConstraintExtension, TheNlpAndTheVerifierHonourAKindOfTheTestsOwn) {
  PathParameterData data = line();
  data.t_catch = 2.0;  // slow: the energy optimum stays below the floor mid-path
  const PathObjectiveSpec energy{PathObjective::kEnergy};
  const auto plain = makePathParameterProblem(data, energy);
  const auto floored = makePathParameterProblem(data, energy, withFloor(1.0, 5, 15));
  EXPECT_EQ(floored->numConstraints(), plain->numConstraints() + data.numIntervals());
  InteriorPointSolver solver;

  SolveResult free_result = solver.solve(*plain);
  ASSERT_EQ(free_result.status, SolveStatus::kOptimal) << free_result.message;
  ASSERT_LT(minimumMidSpeed(*plain, free_result, 5, 15), 0.9) << "the floor would not be active";

  SolveResult result = solver.solve(*floored);
  const PathVerification verification = verifyAndDowngrade(*floored, result);
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_GE(minimumMidSpeed(*floored, result, 5, 15), 1.0 - 1e-7);
  EXPECT_GT(result.objective_value, free_result.objective_value);  // the floor costs energy
  EXPECT_EQ(verification.figures().count("max_relative_speed_floor_violation"), 1u);

  // The verifier, with the kind in its set, fails the solution that ignores it.
  free_result.status = SolveStatus::kOptimal;
  const SolveResult unchecked = free_result;
  verifyAndDowngrade(*plain, free_result);
  EXPECT_EQ(free_result.status, SolveStatus::kOptimal);
  SolveResult checked = unchecked;
  const PathVerification failing = verifyAndDowngrade(*floored, checked);
  EXPECT_EQ(checked.status, SolveStatus::kVerificationFailed);
  EXPECT_NE(failing.failure.find("speed_floor"), std::string::npos) << failing.failure;
}

TEST(ConstraintExtension, ReachabilityHonoursAKindOfTheTestsOwn) {
  const PathParameterData data = line();
  // Braking from (b_{N-2} + 0) / 2 >= 0.5 to b_end = 0 in one interval needs
  // |a| >= 0.5 / ds = 10 > a_max = 5: infeasible.
  const PathConstraintSet impossible = withFloor(0.5, 19, 20);
  EXPECT_TRUE(analyzeReachability(data).feasible);
  const ReachabilityReport report = analyzeReachability(impossible, data);
  EXPECT_FALSE(report.feasible);
  EXPECT_NE(report.message.find("speed_floor"), std::string::npos) << report.message;

  // A floor within reach shrinks the controllable sets: b_10 + b_11 >= 9
  // with b_11 <= 4.5 (braking to rest) needs b_10 >= 4.5, so b_5 >= 4.5 - 5 *
  // (2 a_max ds) = 2 (without the floor K_5 starts at 0).
  const ReachabilityReport shrunk = analyzeReachability(withFloor(4.5, 10, 11), data);
  EXPECT_TRUE(shrunk.feasible) << shrunk.message;
  EXPECT_NEAR(shrunk.controllable[5].lower, 2.0, 1e-9);
  EXPECT_EQ(analyzeReachability(data).controllable[5].lower, 0.0);

  // The backend reads the problem's set: it refuses the impossible floor the NLP cannot meet either.
  const auto problem = makePathParameterProblem(data, {PathObjective::kTime}, impossible);
  EXPECT_EQ(ReachabilitySolver().solve(*problem).status, SolveStatus::kInfeasible);
  SolveResult nlp = InteriorPointSolver().solve(*problem);
  verifyAndDowngrade(*problem, nlp);
  EXPECT_NE(nlp.status, SolveStatus::kOptimal) << nlp.message;
}

}  // namespace
}  // namespace catchopt
