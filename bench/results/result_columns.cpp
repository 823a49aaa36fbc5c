#include "bench/results/result_columns.hpp"

#include <algorithm>

namespace smoothbench {
namespace {

template <class T>
std::optional<double> asDouble(const std::optional<T>& value) {
  if (!value) return std::nullopt;
  return static_cast<double>(*value);
}

}  // namespace

const std::vector<std::string>& numericResultColumns() {
  static const std::vector<std::string> names = {"length",
                                                 "max_curvature",
                                                 "max_curvature_t",
                                                 "bending_energy",
                                                 "total_curvature",
                                                 "e1",
                                                 "e2",
                                                 "e3",
                                                 "min_speed",
                                                 "curvature_jumps",
                                                 "max_curvature_jump",
                                                 "max_tangent_jump_deg",
                                                 "max_join_gap",
                                                 "start_position_error",
                                                 "goal_position_error",
                                                 "start_heading_error_deg",
                                                 "goal_heading_error_deg",
                                                 "iterations",
                                                 "time_median_us",
                                                 "time_min_us",
                                                 "time_max_us",
                                                 "repetitions"};
  return names;
}

bool isNumericResultColumn(std::string_view name) {
  const auto& names = numericResultColumns();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::optional<double> numericResultValue(const ResultRow& row, std::string_view name) {
  if (name == "length") return row.length;
  if (name == "max_curvature") return row.max_curvature;
  if (name == "max_curvature_t") return row.max_curvature_t;
  if (name == "bending_energy") return row.bending_energy;
  if (name == "total_curvature") return row.total_curvature;
  if (name == "e1") return row.e1;
  if (name == "e2") return row.e2;
  if (name == "e3") return row.e3;
  if (name == "min_speed") return row.min_speed;
  if (name == "curvature_jumps") return asDouble(row.curvature_jumps);
  if (name == "max_curvature_jump") return row.max_curvature_jump;
  if (name == "max_tangent_jump_deg") return row.max_tangent_jump_deg;
  if (name == "max_join_gap") return row.max_join_gap;
  if (name == "start_position_error") return row.start_position_error;
  if (name == "goal_position_error") return row.goal_position_error;
  if (name == "start_heading_error_deg") return row.start_heading_error_deg;
  if (name == "goal_heading_error_deg") return row.goal_heading_error_deg;
  if (name == "iterations") return asDouble(row.iterations);
  if (name == "time_median_us") return row.time_median_us;
  if (name == "time_min_us") return row.time_min_us;
  if (name == "time_max_us") return row.time_max_us;
  if (name == "repetitions") return static_cast<double>(row.repetitions);
  return std::nullopt;
}

}  // namespace smoothbench
