#include "bench/io/median_interval.hpp"

#include <algorithm>
#include <cmath>

namespace smoothbench {
namespace {

// The largest k ≥ 1 with 1 − 2·P(B ≤ k − 1) ≥ confidence, B ~ Binomial(n, 1/2), and that
// coverage; 0 when even k = 1 falls short. The probabilities are summed in log space (lgamma):
// 0.5^n underflows for n > 1074, and timing rows can have thousands of samples.
std::pair<std::size_t, double> largestRank(std::size_t n, double confidence) {
  const double tail_allowed = (1.0 - confidence) / 2.0;
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  const auto log_choose = [n](std::size_t j) {
    return std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(j) + 1.0) -
           std::lgamma(static_cast<double>(n - j) + 1.0);
  };
  double tail = 0.0;  // P(B ≤ k − 1) for the k being tried
  std::size_t best = 0;
  double best_coverage = 0.0;
  for (std::size_t k = 1; 2 * k <= n + 1; ++k) {
    tail += std::exp(log_choose(k - 1) + log_half_n);
    // A relative allowance for the sum's rounding: a coverage of exactly 95 % must not be
    // refused by one ulp.
    if (tail > tail_allowed * (1.0 + 1e-12)) break;
    best = k;
    best_coverage = 1.0 - 2.0 * tail;
  }
  return {best, best_coverage};
}

}  // namespace

std::optional<MedianInterval> medianInterval(std::vector<double> values, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0) || values.empty()) return std::nullopt;
  const std::size_t n = values.size();
  const auto [k, coverage] = largestRank(n, confidence);
  if (k == 0) return std::nullopt;
  std::sort(values.begin(), values.end());
  return MedianInterval{values[k - 1], values[n - k], coverage, k};
}

std::size_t minimumSamplesForMedianInterval(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) return 0;
  for (std::size_t n = 1;; ++n) {
    if (largestRank(n, confidence).first > 0) return n;
  }
}

}  // namespace smoothbench
