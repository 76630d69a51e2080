// Wilson interval and McNemar test against hand-computed cases.
#include <gtest/gtest.h>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/catch_statistics.hpp"

namespace catchopt::experiments {
namespace {

TEST(CatchStatistics, WilsonIntervalMatchesHandComputedCases) {
  // 8 of 10 at 95 %: centre (0.8 + 0.19208) / 1.38416, half 1.96 sqrt(0.025604) / 1.38416.
  const ProportionInterval eight = wilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(eight.estimate, 0.8);
  EXPECT_NEAR(eight.lower, 0.490162, 1e-6);
  EXPECT_NEAR(eight.upper, 0.943318, 1e-6);
  // None of 10: the interval starts at 0 and reaches z^2 / (n + z^2).
  const ProportionInterval none = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 3.841459 / 13.841459, 1e-6);
  // All of 200: the lower end a 90 % target is judged by.
  const ProportionInterval all = wilsonInterval(200, 200);
  EXPECT_NEAR(all.lower, 200.0 / 203.841459, 1e-6);
  EXPECT_DOUBLE_EQ(all.upper, 1.0);
  const ProportionInterval empty = wilsonInterval(0, 0);
  EXPECT_DOUBLE_EQ(empty.lower, 0.0);
  EXPECT_DOUBLE_EQ(empty.upper, 1.0);
  EXPECT_THROW(wilsonInterval(11, 10), InputError);
  EXPECT_THROW(wilsonInterval(1, 10, 0.0), InputError);
}

TEST(CatchStatistics, McNemarMatchesHandComputedCases) {
  // b = 10, c = 2: chi^2 = (8 - 1)^2 / 12; p = 2 (1 + 12 + 66) / 2^12.
  const McNemarResult r = mcNemarTest(10, 2);
  EXPECT_NEAR(r.chi_square, 49.0 / 12.0, 1e-12);
  EXPECT_NEAR(r.p_exact, 158.0 / 4096.0, 1e-12);
  EXPECT_NEAR(mcNemarTest(2, 10).p_exact, r.p_exact, 1e-12);  // symmetric
  EXPECT_DOUBLE_EQ(mcNemarTest(5, 5).p_exact, 1.0);
  EXPECT_DOUBLE_EQ(mcNemarTest(0, 0).p_exact, 1.0);
  // b = 7, c = 0: p = 2 / 2^7.
  EXPECT_NEAR(mcNemarTest(7, 0).p_exact, 2.0 / 128.0, 1e-12);
  EXPECT_THROW(mcNemarTest(-1, 2), InputError);
}

}  // namespace
}  // namespace catchopt::experiments
