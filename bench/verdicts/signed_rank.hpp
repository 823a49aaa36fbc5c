// Distribution-free statistics of paired samples: the two-sided Wilcoxon signed-rank test (the
// order-statistic confidence interval of a median is bench/io/median_interval.hpp).
//
// Wilcoxon signed-rank (two-sided), on differences d_i: zero differences are dropped (the
// caller decides what counts as zero); the remaining n are ranked by |d_i| (ties share the mean
// rank) and W+ = Σ ranks of the positive d_i.
//  - n ≤ kExactSignedRankLimit and no tied |d_i|: the exact null distribution of W+ (every sign
//    pattern equally likely, 2^n of them, counted by dynamic programming over the rank sums):
//    p = min(1, 2 · min(P(W+ ≤ w), P(W+ ≥ w)));
//  - otherwise the normal approximation with the tie correction and no continuity correction:
//    mean n(n+1)/4, variance n(n+1)(2n+1)/24 − Σ_t (t³ − t)/48 over the groups of t tied
//    |d_i|, z = (W+ − mean)/√variance, p = erfc(|z|/√2) (p = 1 when the variance is 0).
//  - no p-value (empty) when no difference is left.

#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace smoothbench {

inline constexpr std::size_t kExactSignedRankLimit = 50;

struct SignedRankResult {
  std::size_t n = 0;        // differences left after dropping zeros
  double w_plus = 0.0;      // sum of the ranks of the positive differences
  bool exact = false;       // exact null distribution (else the normal approximation)
  std::optional<double> p;  // two-sided p-value; empty when n = 0
};

/// The test on `differences` (non-zero ones; zeros are dropped here too: exactly 0.0).
SignedRankResult wilcoxonSignedRank(const std::vector<double>& differences);

/// P(W+ ≤ w) under the null for n untied ranks 1..n, exactly (n ≤ kExactSignedRankLimit).
double signedRankLowerTail(std::size_t n, double w);

}  // namespace smoothbench
