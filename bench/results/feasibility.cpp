#include "bench/results/feasibility.hpp"

#include <cmath>
#include <numbers>

#include "bench/measure/constraint_check.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {

bool isFeasible(const ResultRow& row) {
  if (row.status != "ok") return false;
  return !row.metrics || row.metrics->collision_free.value_or(true);
}

bool definesMetric(const ResultRow& row, std::string_view metric) {
  const ResultColumn* column = findResultColumn(metric);
  if (column && column->source == ColumnSource::kMetric && !row.metrics) return false;
  if (metric != "max_curvature" && metric != "bending_energy") return true;
  constexpr double kKinkDeg = kHeadingToleranceRad * 180.0 / std::numbers::pi;
  // NaN (unknown) counts as a kink: nothing vouches for the curvature there.
  return row.metrics && row.metrics->max_tangent_jump_deg <= kKinkDeg;
}

std::optional<double> comparableValue(const ResultRow& row, std::string_view metric) {
  if (!isFeasible(row) || !definesMetric(row, metric)) return std::nullopt;
  const auto value = resultNumber(row, metric);
  if (!value || std::isnan(*value)) return std::nullopt;
  return value;
}

}  // namespace smoothbench
