// Box statistics against hand-computed quartiles (linear interpolation, R type 7 / numpy's
// default) and Tukey's fences.
#include "bench/verdicts/distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smoothbench {
namespace {

TEST(Distribution, QuartilesByLinearInterpolation) {
  const auto box = boxStatistics({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
  ASSERT_TRUE(box);
  // Positions 0.25·9 = 2.25, 4.5, 6.75 in 1..10.
  EXPECT_DOUBLE_EQ(box->q1, 3.25);
  EXPECT_DOUBLE_EQ(box->median, 5.5);
  EXPECT_DOUBLE_EQ(box->q3, 7.75);
  EXPECT_DOUBLE_EQ(box->whisker_low, 1);
  EXPECT_DOUBLE_EQ(box->whisker_high, 10);
  EXPECT_TRUE(box->outliers.empty());
}

TEST(Distribution, OutliersBeyondOneAndAHalfIqr) {
  // Sorted −5 1 2 3 4 100: Q1 = 1.25, Q3 = 3.75, IQR = 2.5, fences −2.5 and 7.5.
  const auto box = boxStatistics({1, 2, 3, 4, 100, -5});
  ASSERT_TRUE(box);
  EXPECT_EQ(box->count, 6u);
  EXPECT_DOUBLE_EQ(box->q1, 1.25);  // position 0.25 · 5
  EXPECT_DOUBLE_EQ(box->q3, 3.75);
  EXPECT_EQ(box->outliers, (std::vector<double>{-5, 100}));
  EXPECT_DOUBLE_EQ(box->whisker_low, 1);
  EXPECT_DOUBLE_EQ(box->whisker_high, 4);
}

TEST(Distribution, NonFiniteValuesAreNotSummarized) {
  EXPECT_FALSE(boxStatistics({}));
  EXPECT_FALSE(boxStatistics({HUGE_VAL, NAN}));
  const auto one = boxStatistics({2.0, HUGE_VAL});
  ASSERT_TRUE(one);
  EXPECT_EQ(one->count, 1u);
  EXPECT_EQ(one->median, 2.0);
}

TEST(Distribution, SuccessRateWithWilsonInterval) {
  const SuccessRate rate = successRate(8, 10);
  ASSERT_TRUE(rate.interval);
  // Wilson 95 % for 8/10: [0.4902, 0.9433].
  EXPECT_NEAR(rate.interval->low, 0.4902, 1e-4);
  EXPECT_NEAR(rate.interval->high, 0.9433, 1e-4);
  EXPECT_FALSE(successRate(0, 0).interval);
}

}  // namespace
}  // namespace smoothbench
