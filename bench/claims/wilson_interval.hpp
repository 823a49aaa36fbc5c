// The Wilson score interval of a binomial proportion: for `successes` out of `trials`, the set of
// proportions p whose normal-approximation test at level z does not reject the observed fraction,
//   centre = (p̂ + z²/2n) / (1 + z²/n),  half width = z / (1 + z²/n) · √(p̂(1 − p̂)/n + z²/4n²).
// Unlike p̂ ± z√(p̂(1 − p̂)/n) it stays inside [0, 1] and is not empty at 0 or n successes, which
// matters for claims that hold almost everywhere.
#pragma once

#include <optional>

namespace smoothbench {

/// z of a two-sided 95 % interval: the 0.975 quantile of the standard normal.
inline constexpr double kWilsonZ95 = 1.959963984540054;

struct ProportionInterval {
  double low = 0.0;
  double high = 0.0;
};

/// The interval for successes / trials at `z` (default 95 %); empty when trials < 1 or successes
/// is outside [0, trials] (there is no proportion to bound).
std::optional<ProportionInterval> wilsonInterval(long successes, long trials,
                                                 double z = kWilsonZ95);

}  // namespace smoothbench
