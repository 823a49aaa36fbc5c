// The median of a sample, the one definition used for timing (time_median_us) and in the report
// (median time ratios): the middle value of the sorted sample, or for an even count the mean of
// the two middle values (1, 2, 3, 4 -> 2.5).
#pragma once

#include <optional>
#include <vector>

namespace smoothbench {

/// Empty for an empty sample. NaN values sort unpredictably: callers pass finite values.
std::optional<double> median(std::vector<double> values);

}  // namespace smoothbench
