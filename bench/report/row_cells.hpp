// How a result row's values and status appear in the report's tables (paper tables, sweeps):
// numbers of ok rows only, a metric the path does not define (bench/results/feasibility.hpp) as
// absent ("—"), and an ok row that is not feasible marked in its status.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "bench/results/results.hpp"

namespace smoothbench {

/// `column` of an ok row whose path defines it; empty otherwise (and for no row).
std::optional<double> shownValue(const ResultRow* row, std::string_view column);

/// "missing" for no row; the status, with ", not feasible: collides" for an ok row that is not
/// feasible; with `with_message`, ": <message>" after a status that is not ok.
std::string statusText(const ResultRow* row, bool with_message = false);

/// Timing precision: a row's time is "imprecise" when its 95 % interval of the median reaches
/// further than this fraction of the median on either side.
inline constexpr double kImpreciseTimeFraction = 0.10;

/// The larger distance from time_median_us to an end of its interval, over the median; empty
/// without a timed median or an interval.
std::optional<double> timeIntervalHalfWidth(const ResultRow& row);

/// The median time as shown in tables: "12.34", or "12.34 (±17%)" when the interval is wider than
/// ±10 % of the median; "—" untimed.
std::string timeCell(const ResultRow& row);

/// The interval of a ratio of two timed rows' medians, numerator / denominator, from their
/// intervals: [low_n / high_d, high_n / low_d]. Each interval covers its median with ≥ 95 %, so
/// the pair (independent samples) covers the ratio with ≥ 90 %. Empty without both intervals.
struct RatioInterval {
  double low = 0.0;
  double high = 0.0;
};
std::optional<RatioInterval> timeRatioInterval(const ResultRow& numerator,
                                               const ResultRow& denominator);

}  // namespace smoothbench
