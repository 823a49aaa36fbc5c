#include "bench/verdicts/distribution.hpp"

#include <algorithm>
#include <cmath>

namespace smoothbench {

std::optional<double> sampleQuantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nullopt;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

std::optional<BoxStatistics> boxStatistics(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  BoxStatistics box;
  box.count = values.size();
  box.q1 = *sampleQuantile(values, 0.25);
  box.median = *sampleQuantile(values, 0.5);
  box.q3 = *sampleQuantile(values, 0.75);
  const double reach = 1.5 * (box.q3 - box.q1);
  const double low_fence = box.q1 - reach, high_fence = box.q3 + reach;
  box.whisker_low = box.q1;
  box.whisker_high = box.q3;
  for (const double v : values) {
    if (v < low_fence || v > high_fence) {
      box.outliers.push_back(v);
      continue;
    }
    box.whisker_low = std::min(box.whisker_low, v);
    box.whisker_high = std::max(box.whisker_high, v);
  }
  return box;
}

SuccessRate successRate(long successes, long trials) {
  return {successes, trials, wilsonInterval(successes, trials)};
}

}  // namespace smoothbench
