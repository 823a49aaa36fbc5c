#include "bench/results/result_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>

#include "bench/results/feasibility.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T>
struct Unwrapped {
  using Type = T;
};
template <class T>
struct Unwrapped<std::optional<T>> {
  using Type = T;
};

template <class Pointer>
struct MemberOf;
template <class Class, class Field>
struct MemberOf<Field Class::*> {
  using Type = Field;
};

template <auto Member>
using FieldOf = typename MemberOf<decltype(Member)>::Type;

template <class Field>
constexpr ColumnType typeOf() {
  using Value = typename Unwrapped<Field>::Type;
  if constexpr (std::is_same_v<Value, std::string>) {
    return ColumnType::kText;
  } else if constexpr (std::is_floating_point_v<Value>) {
    return ColumnType::kReal;
  } else {
    static_assert(std::is_integral_v<Value>, "a result column holds text, a real or an integer");
    return ColumnType::kInteger;
  }
}

template <class Field>
CellValue toCell(const Field& field) {
  if constexpr (IsOptional<Field>::value) {
    return field ? toCell(*field) : CellValue{};
  } else if constexpr (std::is_same_v<Field, std::string>) {
    return field;
  } else if constexpr (std::is_floating_point_v<Field>) {
    return static_cast<double>(field);
  } else {
    return static_cast<long>(field);
  }
}

// Stores `cell` into `field`. An absent cell gives the field's default (empty text, 0, an empty
// optional), or, with `unknown_if_absent` (a metric of a measured row): NaN for a real, an error
// for an integer (there is no integer that says "unknown").
template <class Field>
Status assign(Field& field, const CellValue& cell, bool unknown_if_absent) {
  const bool absent = std::holds_alternative<std::monostate>(cell);
  if constexpr (IsOptional<Field>::value) {
    if (absent) {
      field.reset();
      return okStatus();
    }
    typename Field::value_type value{};
    if (auto status = assign(value, cell, false); !status) return status;
    field = value;
  } else if constexpr (std::is_same_v<Field, std::string>) {
    if (absent) {
      field.clear();
    } else if (const auto* text = std::get_if<std::string>(&cell)) {
      field = *text;
    } else {
      return Error{"must be text"};
    }
  } else if constexpr (std::is_floating_point_v<Field>) {
    if (absent) {
      field = unknown_if_absent ? std::numeric_limits<Field>::quiet_NaN() : Field{};
    } else if (const auto* real = std::get_if<double>(&cell)) {
      field = *real;
    } else if (const auto* integer = std::get_if<long>(&cell)) {
      field = static_cast<Field>(*integer);
    } else {
      return Error{"must be a number"};
    }
  } else {
    if (absent) {
      if (unknown_if_absent) return Error{"must be an integer (the row has metrics)"};
      field = Field{};
      return okStatus();
    }
    const auto* integer = std::get_if<long>(&cell);
    if (!integer) return Error{"must be an integer"};
    if (*integer < static_cast<long>(std::numeric_limits<Field>::min()) ||
        *integer > static_cast<long>(std::numeric_limits<Field>::max())) {
      return Error{"is out of range"};
    }
    field = static_cast<Field>(*integer);
  }
  return okStatus();
}

template <auto Member>
CellValue getRowField(const ResultRow& row) {
  return toCell(row.*Member);
}
template <auto Member>
Status setRowField(ResultRow& row, const CellValue& cell) {
  return assign(row.*Member, cell, false);
}

template <auto Member>
CellValue getMetric(const ResultRow& row) {
  return row.metrics ? toCell((*row.metrics).*Member) : CellValue{};
}
template <auto Member>
Status setMetric(ResultRow& row, const CellValue& cell) {
  if (!row.metrics) {
    // Absent, or an empty text (a CSV cannot tell them apart): nothing to store.
    const auto* text = std::get_if<std::string>(&cell);
    if (std::holds_alternative<std::monostate>(cell) || (text && text->empty())) {
      return okStatus();
    }
    return Error{"has a value, but the row has no metrics"};
  }
  return assign((*row.metrics).*Member, cell, true);
}

template <auto Member>
CellValue getSummary(const ResultRow& row) {
  return toCell(row.summary.*Member);
}
template <auto Member>
Status setSummary(ResultRow& row, const CellValue& cell) {
  return assign(row.summary.*Member, cell, false);
}

using enum ColumnSource;

template <auto Member>
ResultColumn rowColumn(std::string_view name, std::string_view unit, ColumnSource source,
                       std::string_view description) {
  return {name,
          typeOf<FieldOf<Member>>(),
          unit,
          source,
          description,
          false,
          &getRowField<Member>,
          &setRowField<Member>};
}

enum class Nan { kAllowed, kIsFailure };

template <auto Member>
ResultColumn metricColumn(std::string_view name, std::string_view unit,
                          std::string_view description, Nan nan = Nan::kAllowed) {
  return {name,
          typeOf<FieldOf<Member>>(),
          unit,
          kMetric,
          description,
          nan == Nan::kIsFailure,
          &getMetric<Member>,
          &setMetric<Member>};
}

template <auto Member>
ResultColumn summaryColumn(std::string_view name, std::string_view description) {
  return {name,
          typeOf<FieldOf<Member>>(),
          "",
          kSolver,
          description,
          false,
          &getSummary<Member>,
          &setSummary<Member>};
}

ResultColumn titled(ResultColumn column, std::string_view title) {
  column.title = title;
  return column;
}

// `feasible` is derived from the row (bench/results/feasibility.hpp), never stored: reading
// checks that the file's value is the one its status and collision_free give.
CellValue getFeasible(const ResultRow& row) {
  return isFeasible(row) ? 1L : 0L;
}
Status setFeasible(ResultRow& row, const CellValue& cell) {
  if (std::holds_alternative<std::monostate>(cell)) return okStatus();
  const auto* value = std::get_if<long>(&cell);
  if (!value || (*value != 0 && *value != 1)) return Error{"must be 0 or 1"};
  if ((*value == 1) != isFeasible(row)) {
    return Error{"must be 1 exactly when status is ok and collision_free is not 0 (status '" +
                 row.status + "')"};
  }
  return okStatus();
}

ResultColumn feasibleColumn() {
  return {"feasible",
          ColumnType::kInteger,
          "",
          kSolver,
          "1 when status is ok and the path is collision-free, else 0: what every comparison "
          "counts as an answer",
          false,
          &getFeasible,
          &setFeasible,
          "feasible"};
}

// The schema. Definitions of the metrics: bench/measure/metrics.hpp.
const std::vector<ResultColumn>& columns() {
  using M = PathMetrics;
  using S = SolveSummary;
  using R = ResultRow;
  static const std::vector<ResultColumn> table = {
      // The contract columns, in their order.
      rowColumn<&R::scenario>("scenario", "", kIdentity, "scenario name"),
      rowColumn<&R::solver>("solver", "", kIdentity, "solver name"),
      rowColumn<&R::params>("params", "", kIdentity,
                            "parameter setting as name=value;... (names sorted)"),
      rowColumn<&R::status>("status", "", kSolver, "outcome, one of the statuses"),
      rowColumn<&R::message>("message", "", kSolver, "what happened, in words"),
      titled(metricColumn<&M::length>("length", "m", "arc length", Nan::kIsFailure), "length"),
      titled(metricColumn<&M::max_curvature>("max_curvature", "1/m",
                                             "maximum curvature over the path", Nan::kIsFailure),
             "κmax"),
      titled(metricColumn<&M::bending_energy>("bending_energy", "1/m",
                                              "bending energy, integral of "
                                              "curvature squared over arc length",
                                              Nan::kIsFailure),
             "∫κ²ds"),
      metricColumn<&M::e1>("e1", "m^2",
                           "E1 = integral of |P'(t)|^2 dt over Bezier segments "
                           "(absent when a segment is not Bezier)"),
      metricColumn<&M::e2>("e2", "m^2", "E2 = integral of |P''(t)|^2 dt (as e1)"),
      metricColumn<&M::e3>("e3", "m^2", "E3 = integral of |P'''(t)|^2 dt (as e1)"),
      titled(metricColumn<&M::curvature_jumps>(
                 "curvature_jumps", "", "joins where the curvature vector jumps (G2 breaks)"),
             "curvature jumps"),
      summaryColumn<&S::iterations>("iterations",
                                    "iterations of the method itself (empty for a direct one)"),
      titled(rowColumn<&R::time_median_us>("time_median_us", "us", kTiming,
                                           "median time of one solve() over the samples"),
             "time median"),
      rowColumn<&R::time_min_us>("time_min_us", "us", kTiming, "fastest sample, per solve"),
      rowColumn<&R::time_max_us>("time_max_us", "us", kTiming, "slowest sample, per solve"),
      rowColumn<&R::repetitions>("repetitions", "", kTiming, "number of timing samples"),
      // Extensions, in the order they were added.
      rowColumn<&R::setting>("setting", "", kIdentity,
                             "label of the setting: scenario[i] or <table id>:<row label>"),
      metricColumn<&M::max_curvature_t>("max_curvature_t", "",
                                        "where max_curvature occurs: segment index + local t"),
      titled(
          metricColumn<&M::total_curvature>(
              "total_curvature", "rad", "integral of |curvature| over arc length", Nan::kIsFailure),
          "∫|κ|ds"),
      metricColumn<&M::min_speed>("min_speed", "m",
                                  "minimum |P'(t)| over Bezier segments (absent without one)"),
      metricColumn<&M::max_curvature_jump>("max_curvature_jump", "1/m",
                                           "largest jump of the curvature vector at a join"),
      metricColumn<&M::max_tangent_jump_deg>("max_tangent_jump_deg", "deg",
                                             "largest angle between tangents at a join (G1)"),
      metricColumn<&M::max_join_gap>("max_join_gap", "m", "largest position gap at a join",
                                     Nan::kIsFailure),
      metricColumn<&M::start_position_error>("start_position_error", "m",
                                             "distance from the path's start to the start pose",
                                             Nan::kIsFailure),
      metricColumn<&M::goal_position_error>("goal_position_error", "m",
                                            "distance from the path's end to the goal pose",
                                            Nan::kIsFailure),
      metricColumn<&M::start_heading_error_deg>("start_heading_error_deg", "deg",
                                                "angle between the start tangent and heading"),
      metricColumn<&M::goal_heading_error_deg>("goal_heading_error_deg", "deg",
                                               "angle between the end tangent and goal heading"),
      rowColumn<&R::dim>("dim", "", kIdentity, "scenario dimension, 2 or 3"),
      rowColumn<&R::degree>("degree", "", kIdentity, "scenario Bezier degree"),
      rowColumn<&R::tags>("tags", "", kIdentity, "scenario tags, separated by spaces"),
      summaryColumn<&S::evaluations>("evaluations",
                                     "evaluations of the objective (with or without gradient)"),
      summaryColumn<&S::objective>("objective",
                                   "final value of the solver's own objective, in its own terms"),
      metricColumn<&M::length_error_estimate>("length_error_estimate", "m",
                                              "quadrature error estimate of length"),
      metricColumn<&M::inaccuracy>("inaccuracy", "",
                                   "empty when every metric meets its stated accuracy, else "
                                   "which metric is not and why (status inaccurate_metric)"),
      titled(metricColumn<&M::clearance>("clearance", "m",
                                         "least distance from the path to an obstacle's surface "
                                         "(negative inside; inf without obstacles)",
                                         Nan::kIsFailure),
             "clearance"),
      titled(metricColumn<&M::collision_free>(
                 "collision_free", "", "1 when clearance > 0 (touching is a collision), else 0"),
             "collision-free"),
      titled(
          metricColumn<&M::discrete_max_curvature>(
              "discrete_max_curvature", "1/m",
              "polylines only (paths made only of line segments): largest curvature of the circle "
              "through three consecutive vertices; empty for other paths (not max_curvature)"),
          "discrete κmax"),
      titled(
          rowColumn<&R::planning_time_us>("planning_time_us", "us", kTiming,
                                          "time to plan the scenario's waypoints (RRT*), once per "
                                          "scenario, apart from the solve; empty without a plan"),
          "planning time"),
      feasibleColumn(),
      rowColumn<&R::trial>("trial", "", kIdentity,
                           "which planning of a scenario with a plan block (0-based; each trial "
                           "plans with seed + trial); empty without a plan"),
      titled(rowColumn<&R::time_ci_low_us>("time_ci_low_us", "us", kTiming,
                                           "low end of a 95% distribution-free confidence "
                                           "interval of time_median_us (order statistics of the "
                                           "samples); empty below 6 samples"),
             "time CI low"),
      titled(rowColumn<&R::time_ci_high_us>("time_ci_high_us", "us", kTiming,
                                            "high end of that interval; empty below 6 samples"),
             "time CI high"),
  };
  return table;
}

std::optional<double> parseReal(const std::string& text) {
  if (const auto special = nonFiniteFromText(text)) return special;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<long> parseInteger(const std::string& text) {
  long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

}  // namespace

const std::vector<ResultColumn>& resultColumns() {
  return columns();
}

const ResultColumn* findResultColumn(std::string_view name) {
  for (const auto& column : columns()) {
    if (column.name == name) return &column;
  }
  return nullptr;
}

std::string columnTitle(const ResultColumn& column) {
  std::string title(column.title.empty() ? column.name : column.title);
  if (column.unit.empty()) return title;
  return title + " (" + (column.unit == "us" ? std::string("µs") : std::string(column.unit)) + ")";
}

std::string columnTitle(std::string_view name) {
  const ResultColumn* column = findResultColumn(name);
  return column ? columnTitle(*column) : std::string(name);
}

bool isNumericResultColumn(std::string_view name) {
  const ResultColumn* column = findResultColumn(name);
  return column && column->type != ColumnType::kText && column->source != kIdentity;
}

std::vector<std::string_view> numericResultColumnNames() {
  std::vector<std::string_view> names;
  for (const auto& column : columns()) {
    if (isNumericResultColumn(column.name)) names.push_back(column.name);
  }
  return names;
}

std::optional<double> resultNumber(const ResultRow& row, std::string_view name) {
  const ResultColumn* column = findResultColumn(name);
  if (!column || column->type == ColumnType::kText) return std::nullopt;
  const CellValue cell = column->get(row);
  if (const auto* real = std::get_if<double>(&cell)) return *real;
  if (const auto* integer = std::get_if<long>(&cell)) return static_cast<double>(*integer);
  return std::nullopt;
}

const std::vector<JsonOnlyField>& jsonOnlyRowFields() {
  static const std::vector<JsonOnlyField> fields = {
      {"diagnostics", "the solver's other facts: an object of integers, numbers and strings"},
      {"path", "the path as the solver returned it: an array of segments (data/README.md)"},
      {"path_kind",
       "what the path is: \"answer\", \"last_iterate\" (a failed iterative run's "
       "last iterate, not measured) or \"none\""},
      {"planned_path",
       "the scenario's planned polyline (plan block, RRT*) as line segments; [] without a plan"},
      {"obstacles", "the scenario's obstacles: an array of {\"center\": [..], \"radius\": r}"},
  };
  return fields;
}

const std::vector<StatusMeaning>& resultStatuses() {
  static const std::vector<StatusMeaning> statuses = {
      {statusName(SolveStatus::kOk), "the path is the solver's answer and was measured"},
      {statusName(SolveStatus::kInvalidInput),
       "the problem or parameters break a rule of this solver (the message says which)"},
      {statusName(SolveStatus::kSingular), "the minimizer is not unique (singular system)"},
      {statusName(SolveStatus::kNotConverged),
       "an iterative method stopped without meeting its tolerance"},
      {statusName(SolveStatus::kIterationLimit), "the iteration or evaluation limit was reached"},
      {statusName(SolveStatus::kTimeLimit),
       "the time limit was reached: the solver's own, or (isolated run) --solve-timeout, when "
       "the worker process was killed"},
      {statusName(SolveStatus::kUnsupported), "the solver cannot handle this kind of problem"},
      {statusName(SolveStatus::kNumericalFailure),
       "NaN or infinity met, or an internal numerical breakdown"},
      {statusName(SolveStatus::kInternalError), "a library threw, or the solver returned nothing"},
      {statusName(SolveStatus::kInfeasible),
       "no answer meets the problem's constraints (e.g. the curvature bound); the message gives "
       "the "
       "closest reached"},
      {statusName(SolveStatus::kCollision),
       "the path meets an obstacle and the solver's avoidance could not fix it (the message says "
       "which)"},
      {"inaccurate_metric",
       "the path is the solver's answer, but a metric could not be computed to its stated "
       "accuracy (the message says which and why); the values are kept, not vouched for"},
      {"constraint_violation",
       "the solver said ok but its path misses a constraint of the scenario (an end position, "
       "heading or speed, a waypoint, a fixed control point) beyond the tolerances of "
       "data/README.md; the message lists the errors; the metrics are kept"},
      {"crashed",
       "isolated run: the worker process solving or measuring this row died (a signal such as "
       "SIGSEGV or SIGABRT, or an exit); the message names the signal or the exit code"},
      {"memory_limit",
       "isolated run: the worker process passed --solve-memory-mb (an allocation failed, or its "
       "resident size went over) and was ended"},
      {"error",
       "the harness could not use the answer: the solver said ok but the path is malformed or "
       "non-finite, a metric is NaN, measuring threw, or a derived parameter could not be "
       "computed"},
      {"planning_failed",
       "the scenario's plan block could not be planned (RRT* found no path within its budget; "
       "the message says why), so no solver ran on it"},
  };
  return statuses;
}

std::string_view columnTypeName(ColumnType type) {
  switch (type) {
    case ColumnType::kText:
      return "text";
    case ColumnType::kReal:
      return "real";
    case ColumnType::kInteger:
      return "integer";
  }
  return "text";
}

std::string_view columnSourceName(ColumnSource source) {
  switch (source) {
    case kIdentity:
      return "identity";
    case kSolver:
      return "solver";
    case kMetric:
      return "metric";
    case kTiming:
      return "timing";
  }
  return "identity";
}

std::string cellText(const CellValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  if (const auto* real = std::get_if<double>(&value)) return formatNumber(*real);
  if (const auto* integer = std::get_if<long>(&value)) return std::to_string(*integer);
  return "";
}

OutputJson cellJson(const CellValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  if (const auto* real = std::get_if<double>(&value)) return numberToJson(*real);
  if (const auto* integer = std::get_if<long>(&value)) return *integer;
  return nullptr;
}

Expected<CellValue> cellFromText(const ResultColumn& column, const std::string& text) {
  const auto bad = [&](const char* rule) {
    return Error{"column '" + std::string(column.name) + "' = '" + text + "': " + rule};
  };
  switch (column.type) {
    case ColumnType::kText:
      return CellValue{text};
    case ColumnType::kReal: {
      if (text.empty()) return CellValue{};
      const auto value = parseReal(text);
      if (!value) return bad("must be a number, nan, inf, -inf or empty");
      return CellValue{*value};
    }
    case ColumnType::kInteger: {
      if (text.empty()) return CellValue{};
      const auto value = parseInteger(text);
      if (!value) return bad("must be an integer or empty");
      return CellValue{*value};
    }
  }
  return bad("has an unknown type");
}

OutputJson metricsToJson(const PathMetrics& metrics) {
  ResultRow row;
  row.metrics = metrics;
  OutputJson out = OutputJson::object();
  for (const auto& column : columns()) {
    if (column.source == kMetric) out[std::string(column.name)] = cellJson(column.get(row));
  }
  return out;
}

std::string_view failedMetric(const PathMetrics& metrics) {
  ResultRow row;
  row.metrics = metrics;
  for (const auto& column : columns()) {
    if (!column.nan_is_failure) continue;
    const auto value = resultNumber(row, column.name);
    if (value && std::isnan(*value)) return column.name;
  }
  return "";
}

OutputJson resultSchemaToJson() {
  OutputJson schema = OutputJson::object();
  schema["non_finite_numbers"] =
      "numbers that are not finite are the strings \"nan\", \"inf\", \"-inf\"; null is a value "
      "that is absent";
  schema["columns"] = OutputJson::array();
  for (const auto& column : columns()) {
    OutputJson entry = OutputJson::object();
    entry["name"] = column.name;
    entry["type"] = columnTypeName(column.type);
    entry["unit"] = column.unit;
    entry["source"] = columnSourceName(column.source);
    entry["description"] = column.description;
    schema["columns"].push_back(std::move(entry));
  }
  schema["json_only_fields"] = OutputJson::array();
  for (const auto& field : jsonOnlyRowFields()) {
    schema["json_only_fields"].push_back(
        {{"name", field.name}, {"description", field.description}});
  }
  schema["statuses"] = OutputJson::array();
  for (const auto& status : resultStatuses()) {
    schema["statuses"].push_back({{"name", status.name}, {"meaning", status.meaning}});
  }
  return schema;
}

}  // namespace smoothbench
