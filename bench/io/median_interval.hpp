// A distribution-free confidence interval of a median from a sample's order statistics: with n
// samples, sorted x(1) ≤ … ≤ x(n), the interval [x(k), x(n+1−k)] covers the population median
// with probability 1 − 2·P(B ≤ k − 1), B ~ Binomial(n, 1/2), for any continuous distribution.
// k is the largest rank whose coverage is still at least the confidence asked for. It exists from
// n = 6 on at 95 % (n = 6: [x(1), x(6)], coverage 1 − 2/64 = 96.9 %; n = 5 reaches 93.75 % only).
#pragma once

#include <optional>
#include <vector>

namespace smoothbench {

struct MedianInterval {
  double low = 0.0;
  double high = 0.0;
  double coverage = 0.0;  // the interval's exact coverage, ≥ the confidence asked for
  std::size_t rank = 0;   // k: low = x(k), high = x(n + 1 − k), 1-based
};

/// Empty when the sample is too small for any interval of that confidence (at 95 %: n < 6) or
/// confidence is not in (0, 1). NaN values sort unpredictably: callers pass finite values.
std::optional<MedianInterval> medianInterval(std::vector<double> values,
                                             double confidence = 0.95);

/// The smallest sample size with an interval at `confidence` (6 at 95 %).
std::size_t minimumSamplesForMedianInterval(double confidence = 0.95);

}  // namespace smoothbench
