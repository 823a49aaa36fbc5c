// Result rows for tests: an ok row with the metrics a test cares about, a failed row, and a row
// with a distinct value in every column (for round trips and for cells read back by name).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "bench/io/path_json.hpp"
#include "bench/results/results.hpp"

namespace smoothbench::testing {

/// An ok row of (scenario, solver, params) with the given length and maximum curvature, every
/// other metric 0 (e1..e3, min_speed absent as for a path that is not all Bézier), dim 2.
inline ResultRow okRow(std::string scenario, std::string solver, std::string params, double length,
                       double max_curvature) {
  ResultRow row;
  row.scenario = std::move(scenario);
  row.solver = std::move(solver);
  row.params = std::move(params);
  row.status = "ok";
  row.dim = 2;
  row.metrics.emplace();
  row.metrics->length = length;
  row.metrics->max_curvature = max_curvature;
  return row;
}

/// A failed row (no metrics) with a status and message.
inline ResultRow failedRow(std::string scenario, std::string solver, std::string params,
                           std::string status, std::string message) {
  ResultRow row;
  row.scenario = std::move(scenario);
  row.solver = std::move(solver);
  row.params = std::move(params);
  row.status = std::move(status);
  row.message = std::move(message);
  row.dim = 2;
  return row;
}

/// A path read from its JSON text (the test's input, so a parse error is a bug of the test).
inline Path pathOf(std::string_view json_text) {
  auto path = parsePathJson(json_text);
  if (!path) throw std::runtime_error(path.error());
  return std::move(*path);
}

/// An ok row in which every metric, summary and timing column holds a different value, none of
/// them 0 or a round number, so that a column read from the wrong field shows.
inline ResultRow distinctValuesRow() {
  ResultRow row;
  row.scenario = "paper-ex1";
  row.solver = "composite";
  row.params = "w1=0.2;w2=0.8";
  row.setting = "scenario[1]";
  row.status = "ok";
  row.message = "converged";
  row.dim = 2;
  row.degree = 6;
  row.tags = "paper example1";
  row.trial = 3;
  PathMetrics& m = row.metrics.emplace();
  m.length = 6.283185307179586;
  m.length_error_estimate = 3.5e-15;
  m.collision_free = true;  // clearance stays +inf: no obstacles
  m.discrete_max_curvature = 0.375;
  m.max_curvature = 0.1;  // not exactly representable: the text must still read back exactly
  m.max_curvature_t = 0.5;
  m.bending_energy = 1e-300;
  m.total_curvature = 3.25;
  m.e1 = 1.0 / 3.0;
  m.e2 = 2.5e10;
  m.e3 = 7.75;
  m.min_speed = 4.125;
  m.curvature_jumps = 2;
  m.max_curvature_jump = 0.0625;
  m.max_tangent_jump_deg = 1e-9;
  m.max_join_gap = 2.5e-7;
  m.start_position_error = 1.5e-12;
  m.goal_position_error = 2.220446049250313e-16;
  m.start_heading_error_deg = 0.03125;
  m.goal_heading_error_deg = 0.0078125;
  row.summary.iterations = 12;
  row.summary.evaluations = 34;
  row.summary.objective = 0.5625;
  row.summary.path_kind = PathKind::kAnswer;
  row.time_median_us = 1.25;
  row.time_min_us = 1.0625;
  row.time_max_us = 3.5;
  row.repetitions = 101;
  row.time_ci_low_us = 1.125;
  row.time_ci_high_us = 1.375;
  row.planning_time_us = 1234.5;
  row.diagnostics.set("iterations", std::int64_t{12});
  row.diagnostics.set("objective", 0.5);
  row.diagnostics.set("library", std::string("nlopt"));
  row.path = pathOf(R"([{"type":"bezier","control_points":[[0.0,0.0],[1.0,2.0]]}])");
  return row;
}

}  // namespace smoothbench::testing
