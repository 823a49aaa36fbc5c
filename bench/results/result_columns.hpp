// Numeric result columns by their CSV name (see bench/results.hpp), so that table definitions
// and the reporter can name a metric as data ("max_curvature", "time_median_us", ...).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"

namespace smoothbench {

/// Names of the ResultRow columns that hold a number (metrics, timing, counts).
const std::vector<std::string>& numericResultColumns();

/// True when `name` is one of numericResultColumns().
bool isNumericResultColumn(std::string_view name);

/// The value of numeric column `name` in `row`; empty when the column is unknown or the row has
/// no value there (e.g. a failed solve, or e1 for a Dubins path).
std::optional<double> numericResultValue(const ResultRow& row, std::string_view name);

}  // namespace smoothbench
