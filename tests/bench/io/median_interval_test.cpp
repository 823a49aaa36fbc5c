// The timing rows' 95 % interval of the median from order statistics: the rank k against exact
// integer binomial sums, the textbook ranks, the smallest sample with an interval, a large sample
// against the normal approximation, and the coverage of an actual skewed population by simulation.
#include "bench/io/median_interval.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

namespace smoothbench {
namespace {

// The largest k with 2·Σ_{j<k} C(n, j) ≤ 0.05·2^n, in exact integers: Σ C(n, j) ≤ ⌊2^n / 40⌋
// (n ≤ 62: every partial sum below 2^62).
std::size_t exactRank(std::size_t n) {
  const std::uint64_t allowed = (std::uint64_t{1} << n) / 40;
  std::uint64_t choose = 1;  // C(n, j)
  std::uint64_t sum = 0;
  std::size_t best = 0;
  for (std::size_t k = 1; 2 * k <= n + 1; ++k) {
    const std::size_t j = k - 1;
    if (j > 0) choose = choose * (n - j + 1) / j;
    sum += choose;
    if (sum > allowed) break;
    best = k;
  }
  return best;
}

// Coverage of [x(k), x(n+1−k)]: 1 − 2·P(B ≤ k − 1), B ~ Binomial(n, 1/2), from exact counts.
double exactCoverage(std::size_t n, std::size_t k) {
  double below = 0, choose = 1;
  for (std::size_t j = 0; j < k; ++j) {
    below += choose;
    choose = choose * static_cast<double>(n - j) / static_cast<double>(j + 1);
  }
  return 1.0 - 2.0 * below / std::ldexp(1.0, static_cast<int>(n));
}

std::vector<double> ascending(std::size_t n) {
  std::vector<double> values(n);
  std::iota(values.begin(), values.end(), 1.0);
  return values;
}

TEST(MedianInterval, RankMatchesExactBinomialSums) {
  for (std::size_t n = 1; n <= 62; ++n) {
    const auto interval = medianInterval(ascending(n));
    const std::size_t k = exactRank(n);
    if (k == 0) {
      EXPECT_FALSE(interval.has_value()) << "n = " << n;
      continue;
    }
    ASSERT_TRUE(interval.has_value()) << "n = " << n;
    EXPECT_EQ(interval->rank, k) << "n = " << n;
    EXPECT_EQ(interval->low, static_cast<double>(k)) << "n = " << n;
    EXPECT_EQ(interval->high, static_cast<double>(n + 1 - k)) << "n = " << n;
    EXPECT_GE(interval->coverage, 0.95) << "n = " << n;
    EXPECT_NEAR(interval->coverage, exactCoverage(n, k), 1e-12) << "n = " << n;
  }
}

TEST(MedianInterval, TextbookRanksAndTheSmallestSample) {
  EXPECT_EQ(minimumSamplesForMedianInterval(0.95), 6u);
  EXPECT_FALSE(medianInterval(ascending(5)).has_value());
  const auto six = medianInterval(ascending(6));
  ASSERT_TRUE(six.has_value());
  EXPECT_EQ(six->rank, 1u);
  EXPECT_DOUBLE_EQ(six->coverage, 1.0 - 2.0 / 64.0);
  // n = 10: [x(2), x(9)], coverage 1 − 2·11/1024; n = 20: [x(6), x(15)].
  EXPECT_EQ(medianInterval(ascending(10))->rank, 2u);
  EXPECT_DOUBLE_EQ(medianInterval(ascending(10))->coverage, 1.0 - 22.0 / 1024.0);
  EXPECT_EQ(medianInterval(ascending(20))->rank, 6u);
  // Other confidences: 90 % at n = 5 exists ([x(1), x(5)], 93.75 %), 99 % needs n = 8.
  EXPECT_EQ(medianInterval(ascending(5), 0.90)->rank, 1u);
  EXPECT_EQ(minimumSamplesForMedianInterval(0.99), 8u);
  EXPECT_FALSE(medianInterval(ascending(10), 1.0).has_value());
  EXPECT_FALSE(medianInterval(ascending(10), 0.0).has_value());
}

TEST(MedianInterval, OrderOfTheSampleDoesNotMatter) {
  std::vector<double> values = {9.0, 3.0, 7.0, 1.0, 5.0, 8.0, 2.0, 6.0, 4.0, 10.0};
  const auto interval = medianInterval(values);
  ASSERT_TRUE(interval.has_value());
  EXPECT_EQ(interval->low, 2.0);
  EXPECT_EQ(interval->high, 9.0);
}

TEST(MedianInterval, LargeSampleAgreesWithTheNormalApproximation) {
  // k ≈ n/2 − 1.96·√n/2 (+ 1/2 continuity), within two ranks at n = 10⁴; 0.5^n underflows here.
  const std::size_t n = 10000;
  const auto interval = medianInterval(ascending(n));
  ASSERT_TRUE(interval.has_value());
  const double approx = n / 2.0 - 1.959964 * std::sqrt(static_cast<double>(n)) / 2.0 + 0.5;
  EXPECT_NEAR(static_cast<double>(interval->rank), approx, 2.0);
  EXPECT_NEAR(interval->coverage, 0.95, 0.002);
  EXPECT_GE(interval->coverage, 0.95);
}

TEST(MedianInterval, CoversASkewedPopulationsMedianAsOftenAsStated) {
  // Exponential(1): median ln 2. n = 20 → coverage 1 − 2·P(B ≤ 5) = 0.9586.
  std::mt19937 rng(11);
  std::exponential_distribution<double> exponential(1.0);
  const int trials = 4000;
  int covered = 0;
  double coverage = 0.0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> sample(20);
    for (auto& v : sample) v = exponential(rng);
    const auto interval = medianInterval(sample);
    ASSERT_TRUE(interval.has_value());
    coverage = interval->coverage;
    covered += interval->low <= std::log(2.0) && std::log(2.0) <= interval->high ? 1 : 0;
  }
  // Binomial standard error at 4000 trials: 0.0031; four of them.
  EXPECT_NEAR(static_cast<double>(covered) / trials, coverage, 0.0125);
}

}  // namespace
}  // namespace smoothbench
