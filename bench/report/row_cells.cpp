#include "bench/report/row_cells.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bench/report/report_text.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {

std::optional<double> shownValue(const ResultRow* row, std::string_view column) {
  if (!row || row->status != "ok" || !definesMetric(*row, column)) return std::nullopt;
  return resultNumber(*row, column);
}

std::string statusText(const ResultRow* row, bool with_message) {
  if (!row) return "missing";
  std::string text = row->status;
  if (row->status == "ok" && !isFeasible(*row)) {
    text += ", not feasible: collides";
    if (row->metrics) text += " (clearance " + formatReportNumber(row->metrics->clearance) + " m)";
  }
  if (with_message && row->status != "ok" && !row->message.empty()) text += ": " + row->message;
  return text;
}

std::optional<double> timeIntervalHalfWidth(const ResultRow& row) {
  if (!row.time_median_us || !row.time_ci_low_us || !row.time_ci_high_us ||
      !(*row.time_median_us > 0)) {
    return std::nullopt;
  }
  const double median = *row.time_median_us;
  return std::max(median - *row.time_ci_low_us, *row.time_ci_high_us - median) / median;
}

std::string timeCell(const ResultRow& row) {
  std::string text = formatReportNumber(row.time_median_us);
  if (const auto half = timeIntervalHalfWidth(row); half && *half > kImpreciseTimeFraction) {
    text += fmt::format(" (±{:.0f}%)", std::ceil(*half * 100.0));
  }
  return text;
}

std::optional<RatioInterval> timeRatioInterval(const ResultRow& numerator,
                                               const ResultRow& denominator) {
  if (!numerator.time_ci_low_us || !numerator.time_ci_high_us || !denominator.time_ci_low_us ||
      !denominator.time_ci_high_us || !(*denominator.time_ci_low_us > 0) ||
      !(*denominator.time_ci_high_us > 0)) {
    return std::nullopt;
  }
  return RatioInterval{*numerator.time_ci_low_us / *denominator.time_ci_high_us,
                       *numerator.time_ci_high_us / *denominator.time_ci_low_us};
}

}  // namespace smoothbench
