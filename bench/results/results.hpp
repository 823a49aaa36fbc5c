// The results of a bench run: one ResultRow per scenario × solver × parameter setting, plus a
// RunHeader describing where and how the run was made. results.csv and results.json hold these;
// other tools read the CSV column names, so they are a contract: extend, never rename.
//
// CSV columns, in order (empty cell = not available, e.g. e1 for a Dubins path):
//   scenario, solver, params, status, message, length, max_curvature, bending_energy, e1, e2,
//   e3, curvature_jumps, iterations, time_median_us, time_min_us, time_max_us, repetitions,
//   then the extensions: setting, max_curvature_t, total_curvature, min_speed,
//   max_curvature_jump, max_tangent_jump_deg, max_join_gap, start_position_error,
//   goal_position_error, start_heading_error_deg, goal_heading_error_deg, dim, degree, tags
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace smoothbench {

struct ResultRow {
  std::string scenario;
  std::string solver;
  std::string params;   // formatParams() of the setting used, e.g. "w1=0.2;w2=0.8"
  std::string setting;  // label of the setting (table row id or "scenario[i]"), "" if none
  std::string status;   // statusName(): "ok", "not_converged", ... ; "error" for a runner error
  std::string message;
  // Metrics, present only when status == "ok" or "inaccurate_metric" (an ok path whose metrics
  // are not all accurate: values kept, not vouched for, see PathMetrics::inaccuracy).
  std::optional<double> length, max_curvature, max_curvature_t, bending_energy, total_curvature;
  std::optional<double> e1, e2, e3, min_speed;
  std::optional<int> curvature_jumps;
  std::optional<double> max_curvature_jump, max_tangent_jump_deg, max_join_gap;
  std::optional<double> start_position_error, goal_position_error;
  std::optional<double> start_heading_error_deg, goal_heading_error_deg;
  std::optional<long> iterations;  // from the solver's diagnostics, when it iterates
  // Timing of solve() alone, microseconds; absent when timing was not requested.
  std::optional<double> time_median_us, time_min_us, time_max_us;
  int repetitions = 0;
  int dim = 0;
  int degree = 0;
  std::string tags;              // scenario tags joined with ' '
  std::string diagnostics_json;  // the solver's diagnostics as a JSON object (results.json only)
  std::string path_json;         // the path's segments as JSON (results.json only, for figures)
};

struct RunHeader {
  std::string tool_version;
  std::string git_revision;
  std::string build_type;
  std::string compiler;
  std::string cpu;
  std::string date_utc;        // ISO 8601
  std::string corpus_version;  // content hash of the scenario files
  std::string command_line;
  std::string timing_method;
  std::string shard;  // "K/N" or "" for an unsharded run
};

struct ResultSet {
  RunHeader header;
  std::vector<ResultRow> rows;
};

}  // namespace smoothbench
