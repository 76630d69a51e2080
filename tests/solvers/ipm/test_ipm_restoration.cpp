// The ipm backend's feasibility restoration phase (WB06 eq. 30) on its own:
// the known minimal violation of an infeasible problem, and a feasible
// point recovered from a violated start.
#include <gtest/gtest.h>

#include <cmath>

#include "ipm_internal.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt {
namespace {
namespace ipm = detail::ipm;

// x^2 + y^2 <= 1 and x + y >= 2 cannot both hold: the smallest l1 violation
// is on the diagonal at the disc's edge, x = y = 1 / sqrt(2), where only the
// second row is violated, by 2 - sqrt(2).
TEST(IpmRestoration, InfeasibleDiscEndsAtTheMinimalViolation) {
  const testing::InfeasibleDisc problem;
  const Eigen::VectorXd start = (Eigen::VectorXd(2) << 0.1, 0.2).finished();
  ipm::IpmSettings settings;
  const ipm::RestorationOutcome outcome =
      ipm::restoreFeasibility(problem, Eigen::VectorXd::Ones(2), start, 0.1, settings);
  ASSERT_EQ(outcome.kind, ipm::RestorationOutcome::Kind::kLocallyInfeasible) << outcome.message;
  EXPECT_NEAR(outcome.violation, 2.0 - std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(outcome.x[0], 1.0 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(outcome.x[1], 1.0 / std::sqrt(2.0), 1e-3);
}

// HS071's start (1, 5, 5, 1) violates the equality x.x = 40 by 12: the
// restoration returns a point that satisfies both rows within the bounds.
TEST(IpmRestoration, ViolatedStartOfAFeasibleProblemIsRestored) {
  const testing::Hs071 problem;
  Eigen::VectorXd start(4);
  problem.startingPoint(start);
  ASSERT_GT(ipm::rowViolation(problem, start), 1.0);
  ipm::IpmSettings settings;
  const ipm::RestorationOutcome outcome =
      ipm::restoreFeasibility(problem, Eigen::VectorXd::Ones(2), start, 0.1, settings);
  ASSERT_EQ(outcome.kind, ipm::RestorationOutcome::Kind::kFeasiblePoint) << outcome.message;
  EXPECT_LE(outcome.violation, settings.options.constraint_violation_tolerance);
  Eigen::VectorXd lower(4), upper(4);
  problem.variableBounds(lower, upper);
  EXPECT_TRUE(((outcome.x - lower).array() >= 0.0).all() && ((upper - outcome.x).array() >= 0.0).all());
}

}  // namespace
}  // namespace catchopt
