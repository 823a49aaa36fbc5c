// The one median (timing medians and the report's median time ratios): the middle value, or the
// mean of the two middle values of an even count, whatever the input order.
#include "bench/io/median.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace smoothbench {
namespace {

TEST(Median, OddAndEvenCounts) {
  EXPECT_FALSE(median({}).has_value());
  EXPECT_EQ(median({7.0}), 7.0);
  EXPECT_EQ(median({1.0, 2.0, 3.0, 4.0}), 2.5);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median({2.0, 2.0, 9.0, 1.0}), 2.0);
}

TEST(Median, AgreesWithSortingOnShuffledSamples) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 100.0);
  for (int n = 1; n <= 40; ++n) {
    std::vector<double> values(static_cast<std::size_t>(n));
    for (auto& v : values) v = uniform(rng);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size() / 2;
    const double expected = n % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
    EXPECT_EQ(median(values), expected) << n;
  }
}

}  // namespace
}  // namespace smoothbench
