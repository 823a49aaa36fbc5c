// The results of a bench run: one ResultRow per scenario × solver × parameter setting, plus a
// RunHeader describing where and how the run was made. results.csv and results.json hold these;
// their columns (names, order, types, units, where each value comes from) are the results schema,
// bench/results/result_schema.hpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/measure/metrics.hpp"
#include "solvers/path.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

/// The clause a row's message ends with when the answer leaves a pose quantity free (the
/// solver's summary declares it: e.g. the Dubins airplane's end pitch, optimized PH end speeds);
/// measureResult writes it, the report marks such rows.
inline constexpr std::string_view kLeftFreeClause = "not checked, left free by the solver: ";

struct ResultRow {
  // Run identity.
  std::string scenario;
  std::string solver;
  std::string params;   // formatParams() of the setting used, e.g. "w1=0.2;w2=0.8"
  std::string setting;  // label of the setting (table row id or "scenario[i]"), "" if none
  int dim = 0;
  int degree = 0;
  std::string tags;  // scenario tags joined with ' '
  /// Which planning of the scenario this row solved: 0 .. trials − 1 of its `plan` block (each
  /// trial plans with seed + trial); empty for a scenario without a plan.
  std::optional<int> trial;

  // The solve: statusName() ("ok", "not_converged", ...), "constraint_violation" or
  // "inaccurate_metric" (bench/run/measure_result.hpp), or "error" when the harness could not
  // measure the answer; the message in words; the solver's typed summary and its other facts.
  std::string status;
  std::string message;
  SolveSummary summary;
  Diagnostics diagnostics;
  /// The path as the solver returned it (results.json only, for figures); measured only when ok.
  Path path;

  /// What the harness measured on the path; present only when status is "ok",
  /// "inaccurate_metric" (an ok path whose metrics are not all accurate: values kept, not vouched
  /// for; PathMetrics::inaccuracy says which) or "constraint_violation" (an ok path that misses a
  /// constraint of the scenario: values kept, the message lists the errors).
  std::optional<PathMetrics> metrics;

  // Timing of solve() alone, microseconds per solve; absent when the row was not timed.
  std::optional<double> time_median_us, time_min_us, time_max_us;
  int repetitions = 0;  // timing samples
  // The 95 % distribution-free interval of time_median_us (bench/io/median_interval.hpp): empty
  // when untimed or with fewer than 6 samples.
  std::optional<double> time_ci_low_us, time_ci_high_us;
  /// Every timing column back to "not timed" (what a quality-only run leaves).
  void clearTiming() {
    time_median_us = time_min_us = time_max_us = time_ci_low_us = time_ci_high_us = std::nullopt;
    repetitions = 0;
  }

  // The scenario's planning stage (bench/plan), the same on every row of the scenario.
  /// Wall-clock time of planning the scenario's waypoints, microseconds; absent without a plan.
  std::optional<double> planning_time_us;
  /// The planned polyline start → goal as line segments (results.json only; empty without a plan).
  Path planned_path;
  /// The scenario's obstacles (results.json only, for figures).
  std::vector<Obstacle> obstacles;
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
  /// The solver the run's comparisons are made against (`run --reference`, else the first of
  /// --solvers, else composite); "" in files written before it was recorded.
  std::string reference;
  /// Corpus files that could not be loaded and were skipped, each "<file>: <reason>" as reported
  /// on stderr, in the order met (results.json "skipped_files").
  std::vector<std::string> skipped_files;
  /// The solvers selected for the run, in registration order, with the sentence of their
  /// capabilities saying what each minimizes (results.json "solvers"): the report describes the
  /// methods from this, never by naming them itself.
  struct SolverEntry {
    std::string name;
    std::string minimizes;
  };
  std::vector<SolverEntry> solvers;
};

struct ResultSet {
  RunHeader header;
  std::vector<ResultRow> rows;
  /// Columns of the schema that the file this set was read from does not have (a file written
  /// before they were added); empty for a set made by a run. Their values read as absent (real
  /// metrics of a measured row as NaN), and `compare` skips them.
  std::vector<std::string> missing_columns;
};

}  // namespace smoothbench
