// Distributions over repeated instances (the trials of a planned scenario, the scenarios of a
// family): success rates with Wilson intervals and box-plot statistics.
//
// Box plot (Tukey): quartiles by linear interpolation between order statistics (the sample
// quantile at q of sorted x_0..x_{n−1} is x at position q·(n − 1); R's type 7, numpy's default);
// whiskers at the most extreme values within [Q1 − 1.5 IQR, Q3 + 1.5 IQR]; values beyond them
// are outliers. Only finite values are summarized; the caller counts the failures apart.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "bench/claims/wilson_interval.hpp"

namespace smoothbench {

/// The sample quantile at q ∈ [0, 1] of sorted values (see above); empty for no values.
std::optional<double> sampleQuantile(const std::vector<double>& sorted, double q);

struct BoxStatistics {
  std::size_t count = 0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double whisker_low = 0.0, whisker_high = 0.0;
  std::vector<double> outliers;  // sorted
};

/// Tukey's box of the finite values (any order); empty when there are none.
std::optional<BoxStatistics> boxStatistics(std::vector<double> values);

struct SuccessRate {
  long successes = 0, trials = 0;
  std::optional<ProportionInterval> interval;  // 95 % Wilson
};

SuccessRate successRate(long successes, long trials);

}  // namespace smoothbench
