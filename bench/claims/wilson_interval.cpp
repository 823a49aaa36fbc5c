#include "bench/claims/wilson_interval.hpp"

#include <algorithm>
#include <cmath>

namespace smoothbench {

std::optional<ProportionInterval> wilsonInterval(long successes, long trials, double z) {
  if (trials < 1 || successes < 0 || successes > trials) return std::nullopt;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 (n) successes the lower (upper) end is exactly 0 (1); rounding would leave it a few ulps
  // off, possibly outside [0, 1].
  const double low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return ProportionInterval{low, high};
}

}  // namespace smoothbench
