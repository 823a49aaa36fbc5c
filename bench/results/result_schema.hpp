// The results schema: every column of results.csv and results.json, in file order, with its type,
// unit, where its value comes from, and how it is read from and written into a ResultRow. This one
// table drives the CSV writer and reader, the JSON writer and reader, the metrics' JSON form
// (`solve`), the measuring of a solve into a row (which metrics must not be NaN), `compare`, and
// the table validator (which names are numeric columns); results.json carries it too ("schema":
// the columns with type, unit and source, the JSON-only row fields, the statuses and their
// meaning).
//
// The first 17 columns are a contract that other tools read by name and position:
//   scenario, solver, params, status, message, length, max_curvature, bending_energy, e1, e2,
//   e3, curvature_jumps, iterations, time_median_us, time_min_us, time_max_us, repetitions
// Then the extensions: setting, max_curvature_t, total_curvature, min_speed,
//   max_curvature_jump, max_tangent_jump_deg, max_join_gap, start_position_error,
//   goal_position_error, start_heading_error_deg, goal_heading_error_deg, dim, degree, tags,
//   evaluations, objective, length_error_estimate, inaccuracy, clearance, collision_free,
//   discrete_max_curvature, planning_time_us, feasible, trial.
// New columns go at the end; a column is never renamed or moved.
//
// Adding a metric: a PathMetrics field and its computation (bench/measure/metrics.hpp), then one
// line in result_schema.cpp. Nothing else names metrics.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bench/io/json_output.hpp"
#include "bench/measure/metrics.hpp"
#include "bench/results/results.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

enum class ColumnType {
  kText,     // a string; an empty cell is the empty string
  kReal,     // a double, possibly NaN or ±inf; may be absent
  kInteger,  // an integer; may be absent
};

enum class ColumnSource {
  kIdentity,  // what was run: scenario, solver, parameter setting, scenario facts
  kSolver,    // the solver's result: status, message, SolveSummary fields
  kMetric,    // measured by the harness on the path (PathMetrics), present only when status is ok
  kTiming,    // the timing pass
};

/// One cell: absent, or a value of the column's type (text, real, integer).
using CellValue = std::variant<std::monostate, std::string, double, long>;

struct ResultColumn {
  std::string_view name;
  ColumnType type;
  std::string_view unit;  // "m", "1/m", "deg", "us", ...; "" for counts, text and pure numbers
  ColumnSource source;
  std::string_view description;
  /// Metric columns: a NaN here means the measurement went wrong, and the row becomes an error
  /// (other metrics may be NaN by definition, e.g. a heading error where the tangent vanishes).
  bool nan_is_failure = false;
  /// The row's value (absent for a metric of a row without metrics).
  CellValue (*get)(const ResultRow& row) = nullptr;
  /// Stores a value of the column's type, or absent. A metric column writes into row.metrics,
  /// which must exist; an absent real metric is NaN (unknown), an absent integer one an error.
  Status (*set)(ResultRow& row, const CellValue& value) = nullptr;
  /// What a report calls the column ("κmax"); empty: its name. See columnTitle().
  std::string_view title = {};
};

/// Every column, in file order.
const std::vector<ResultColumn>& resultColumns();
/// The column called `name`, or nullptr.
const ResultColumn* findResultColumn(std::string_view name);

/// The column's title in a report: its title (or name) and its unit in parentheses, e.g.
/// "κmax (1/m)", "time median (µs)", "curvature jumps".
std::string columnTitle(const ResultColumn& column);
/// columnTitle of the column called `name`; `name` itself when there is none.
std::string columnTitle(std::string_view name);

/// Numeric result columns are the real and integer columns that are not run identity (metrics,
/// solver counts, timing): what tables may show and derive parameters from.
bool isNumericResultColumn(std::string_view name);
std::vector<std::string_view> numericResultColumnNames();
/// A numeric column's value as a double; empty when absent, unknown or not numeric.
std::optional<double> resultNumber(const ResultRow& row, std::string_view column);

/// Fields of a results.json row that are not CSV columns: "diagnostics", "path", "path_kind".
struct JsonOnlyField {
  std::string_view name;
  std::string_view description;
};
const std::vector<JsonOnlyField>& jsonOnlyRowFields();

/// Every value the status column takes, with what it means.
struct StatusMeaning {
  std::string_view name;
  std::string_view meaning;
};
const std::vector<StatusMeaning>& resultStatuses();

std::string_view columnTypeName(ColumnType type);        // "text", "real", "integer"
std::string_view columnSourceName(ColumnSource source);  // "identity", "solver", "metric", "timing"

/// A cell as CSV text: "" when absent; reals in shortest round-trip form ("nan", "inf", "-inf").
std::string cellText(const CellValue& value);
/// A cell as JSON (bench/io/json_output.hpp): null when absent, non-finite reals as strings.
OutputJson cellJson(const CellValue& value);
/// Parses CSV text for `column` ("" is absent for reals and integers); the error names the
/// column, the text and the rule.
Expected<CellValue> cellFromText(const ResultColumn& column, const std::string& text);

/// Every metric column of `metrics` under its name, in column order (`solve`'s "metrics").
OutputJson metricsToJson(const PathMetrics& metrics);
/// Name of the first metric column whose value is NaN where NaN means a failed measurement, or "".
std::string_view failedMetric(const PathMetrics& metrics);

/// The schema as written into results.json: {"non_finite_numbers", "columns", "json_only_fields",
/// "statuses"}.
OutputJson resultSchemaToJson();

}  // namespace smoothbench
