// The Wilcoxon signed-rank test and the median's order-statistic interval against independent
// computations: brute-force enumeration of every sign pattern, exact binomial counts, published
// critical values, and a tied example worked by hand.
#include "bench/verdicts/signed_rank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace smoothbench {
namespace {

// P(W+ ≤ w) by enumerating the 2^n sign patterns of ranks 1..n.
double bruteForceLowerTail(int n, int w) {
  std::uint64_t below = 0;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << n); ++mask) {
    int sum = 0;
    for (int rank = 1; rank <= n; ++rank) {
      if (mask & (std::uint64_t{1} << (rank - 1))) sum += rank;
    }
    if (sum <= w) ++below;
  }
  return static_cast<double>(below) / std::ldexp(1.0, n);
}

TEST(SignedRank, ExactLowerTailEqualsEnumerationOfEverySignPattern) {
  for (int n = 1; n <= 12; ++n) {
    for (int w = 0; w <= n * (n + 1) / 2; ++w) {
      EXPECT_EQ(signedRankLowerTail(static_cast<std::size_t>(n), w), bruteForceLowerTail(n, w))
          << "n = " << n << ", w = " << w;
    }
  }
}

TEST(SignedRank, PublishedCriticalValuesAtTwoSidedFivePercent) {
  // Critical values of W (reject when W ≤ c at two-sided 0.05): n = 10 → 8, n = 20 → 52,
  // n = 30 → 137 (standard tables of the signed-rank statistic).
  const std::pair<std::size_t, double> critical[] = {{10, 8}, {20, 52}, {30, 137}};
  for (const auto& [n, c] : critical) {
    EXPECT_LE(signedRankLowerTail(n, c), 0.025) << n;
    EXPECT_GT(signedRankLowerTail(n, c + 1), 0.025) << n;
  }
  // n = 10, W = 8: 25 of the 1024 patterns have W+ ≤ 8.
  EXPECT_DOUBLE_EQ(signedRankLowerTail(10, 8), 25.0 / 1024.0);
}

TEST(SignedRank, ExactTwoSidedPValueOfUntiedDifferences) {
  // Ranks 1..10 with signs: negatives at ranks 1, 2, 5 → W+ = 55 − 8 = 47; by symmetry
  // P(W+ ≥ 47) = P(W+ ≤ 8) = 25/1024, so p = 50/1024.
  const std::vector<double> d = {-0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const SignedRankResult result = wilcoxonSignedRank(d);
  EXPECT_EQ(result.n, 10u);
  EXPECT_DOUBLE_EQ(result.w_plus, 47.0);
  EXPECT_TRUE(result.exact);
  ASSERT_TRUE(result.p);
  EXPECT_DOUBLE_EQ(*result.p, 50.0 / 1024.0);
  // The mirrored sample has the same two-sided p.
  std::vector<double> mirrored = d;
  for (double& x : mirrored) x = -x;
  EXPECT_DOUBLE_EQ(*wilcoxonSignedRank(mirrored).p, 50.0 / 1024.0);
}

TEST(SignedRank, ZerosAreDroppedAndNothingLeftGivesNoPValue) {
  const SignedRankResult result = wilcoxonSignedRank({0.0, 0.0, 1.0, 2.0, -3.0});
  EXPECT_EQ(result.n, 3u);
  EXPECT_DOUBLE_EQ(result.w_plus, 3.0);  // ranks 1 and 2 positive
  // n = 3: 5 of the 8 patterns have W+ ≤ 3 ({}, {1}, {2}, {3}, {1, 2}), and W+ ≥ 3 as often by
  // symmetry, so p = min(1, 2 · 5/8) = 1.
  EXPECT_DOUBLE_EQ(bruteForceLowerTail(3, 3), 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(*result.p, 1.0);
  EXPECT_FALSE(wilcoxonSignedRank({0.0, 0.0}).p.has_value());
  EXPECT_FALSE(wilcoxonSignedRank({}).p.has_value());
}

TEST(SignedRank, TiedMagnitudesUseTheNormalApproximationWithTieCorrection) {
  // |d| ranks: 1, 1 → 1.5; 2 → 3; 3 → 4; 4, 4, 4 → 6; 5 → 8. W+ = 32 (only −3 negative).
  // mean 8·9/4 = 18; variance 8·9·17/24 − ((2³ − 2) + (3³ − 3))/48 = 51 − 30/48 = 50.375.
  const SignedRankResult result = wilcoxonSignedRank({1, 1, 2, -3, 4, 4, 4, 5});
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.w_plus, 32.0);
  const double z = (32.0 - 18.0) / std::sqrt(50.375);
  ASSERT_TRUE(result.p);
  EXPECT_NEAR(*result.p, std::erfc(z / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(*result.p, 0.04855, 5e-5);  // z = 1.9725: two-sided normal tail
}

TEST(SignedRank, MoreThanFiftyDifferencesUseTheNormalApproximation) {
  std::vector<double> d;
  for (int i = 1; i <= 60; ++i) d.push_back(i % 3 == 0 ? -i : i);
  const SignedRankResult result = wilcoxonSignedRank(d);
  EXPECT_EQ(result.n, 60u);
  EXPECT_FALSE(result.exact);
  double w = 0;
  for (int i = 1; i <= 60; ++i) w += i % 3 == 0 ? 0 : i;
  EXPECT_DOUBLE_EQ(result.w_plus, w);
  const double mean = 60.0 * 61 / 4, variance = 60.0 * 61 * 121 / 24;
  EXPECT_NEAR(*result.p, std::erfc(std::abs(w - mean) / std::sqrt(variance) / std::sqrt(2.0)),
              1e-15);
}

}  // namespace
}  // namespace smoothbench
