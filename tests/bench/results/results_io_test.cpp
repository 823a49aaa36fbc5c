// results.csv / results.json: every cell under its header name against values written out here
// by hand (not through the writer's own column mapping), every PathMetrics field reaching the CSV
// and the JSON, exact round trips, RFC 4180 quoting, absent values and non-finite numbers, the
// schema written into results.json, the committed reference read back, and atomic writes.
#include "bench/results/results_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/io/atomic_write.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"
#include "support/result_rows.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

using nlohmann::json;
using testing::distinctValuesRow;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ResultRow failedRow() {
  ResultRow row = testing::failedRow("weird, \"name\"", "dubins", "radius=2", "internal_error",
                                     "dubins threw: bad value, \"quoted\"\nsecond line\r\nthird");
  row.setting = "table3:Dubins, rho = 1/kappa";
  row.dim = 3;
  row.degree = 7;
  return row;  // every metric absent
}

// The header names and data cells of a one-row CSV whose fields hold no comma, quote or newline
// (split here by hand, independently of the reader).
std::map<std::string, std::string> cellsByHeader(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, data;
  std::getline(in, header);
  std::getline(in, data);
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields(1);
    for (char c : line) {
      if (c == ',') {
        fields.emplace_back();
      } else {
        fields.back() += c;
      }
    }
    return fields;
  };
  const auto names = split(header), cells = split(data);
  EXPECT_EQ(names.size(), cells.size());
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) out[names[i]] = cells[i];
  EXPECT_EQ(out.size(), names.size()) << "a header name appears twice";
  return out;
}

// distinctValuesRow()'s cells, written out by hand from the values set there.
const std::map<std::string, std::string> kDistinctCells = {
    {"scenario", "paper-ex1"},
    {"solver", "composite"},
    {"params", "w1=0.2;w2=0.8"},
    {"status", "ok"},
    {"message", "converged"},
    {"length", "6.283185307179586"},
    {"max_curvature", "0.1"},
    {"bending_energy", "1e-300"},
    {"e1", "0.3333333333333333"},
    {"e2", "2.5e+10"},
    {"e3", "7.75"},
    {"curvature_jumps", "2"},
    {"iterations", "12"},
    {"time_median_us", "1.25"},
    {"time_min_us", "1.0625"},
    {"time_max_us", "3.5"},
    {"repetitions", "101"},
    {"setting", "scenario[1]"},
    {"max_curvature_t", "0.5"},
    {"total_curvature", "3.25"},
    {"min_speed", "4.125"},
    {"max_curvature_jump", "0.0625"},
    {"max_tangent_jump_deg", "1e-09"},
    {"max_join_gap", "2.5e-07"},
    {"start_position_error", "1.5e-12"},
    {"goal_position_error", "2.220446049250313e-16"},
    {"start_heading_error_deg", "0.03125"},
    {"goal_heading_error_deg", "0.0078125"},
    {"dim", "2"},
    {"degree", "6"},
    {"tags", "paper example1"},
    {"evaluations", "34"},
    {"objective", "0.5625"},
    {"length_error_estimate", "3.5e-15"},
    {"inaccuracy", ""},
    {"clearance", "inf"},
    {"collision_free", "1"},
    {"discrete_max_curvature", "0.375"},
    {"planning_time_us", "1234.5"},
    {"feasible", "1"},
    {"trial", "3"},
    {"time_ci_low_us", "1.125"},
    {"time_ci_high_us", "1.375"},
};

TEST(ResultsCsv, HeaderHasTheContractColumnsFirstInOrderAndExtensionsAfter) {
  const std::vector<std::string> expected = {
      // The contract, in order.
      "scenario", "solver", "params", "status", "message", "length", "max_curvature",
      "bending_energy", "e1", "e2", "e3", "curvature_jumps", "iterations", "time_median_us",
      "time_min_us", "time_max_us", "repetitions",
      // The extensions, in the order they were added.
      "setting", "max_curvature_t", "total_curvature", "min_speed", "max_curvature_jump",
      "max_tangent_jump_deg", "max_join_gap", "start_position_error", "goal_position_error",
      "start_heading_error_deg", "goal_heading_error_deg", "dim", "degree", "tags", "evaluations",
      "objective", "length_error_estimate", "inaccuracy", "clearance", "collision_free",
      "discrete_max_curvature", "planning_time_us", "feasible", "trial", "time_ci_low_us",
      "time_ci_high_us"};
  EXPECT_EQ(resultCsvColumns(), expected);
  const std::string csv = formatResultsCsv({});
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find("scenario,solver,params,status,message,length,"),
            0u);
}

TEST(ResultsCsv, EveryCellUnderItsHeaderNameHoldsTheKnownValue) {
  const auto cells = cellsByHeader(formatResultsCsv({distinctValuesRow()}));
  EXPECT_EQ(cells.size(), kDistinctCells.size());
  for (const auto& [name, text] : kDistinctCells) {
    ASSERT_TRUE(cells.count(name)) << "no column " << name;
    EXPECT_EQ(cells.at(name), text) << "column " << name;
  }
}

TEST(ResultsJson, EveryKeyOfARowHoldsTheKnownValue) {
  ResultSet set;
  set.rows = {distinctValuesRow()};
  const json document = json::parse(formatResultsJson(set));
  const json& row = document["rows"][0];
  for (const auto& [name, text] : kDistinctCells) {
    ASSERT_TRUE(row.contains(name)) << "no key " << name;
    const json& value = row[name];
    const std::string shown = value.is_string()           ? value.get<std::string>()
                              : value.is_number_integer() ? std::to_string(value.get<long>())
                                                          : formatNumber(value.get<double>());
    EXPECT_EQ(shown, text) << "key " << name;
    // Text columns are strings, numeric ones numbers (non-finite reals: "nan", "inf", "-inf").
    const bool non_finite = text == "nan" || text == "inf" || text == "-inf";
    EXPECT_EQ(value.is_string(), findResultColumn(name)->type == ColumnType::kText || non_finite)
        << name;
  }
  EXPECT_EQ(row["diagnostics"],
            json::parse(R"({"iterations":12,"objective":0.5,"library":"nlopt"})"));
  EXPECT_EQ(row["path"], json::parse(R"([{"type":"bezier","control_points":[[0,0],[1,2]]}])"));
  EXPECT_EQ(row["path_kind"], "answer");
  EXPECT_EQ(row["planned_path"], json::array());
  EXPECT_EQ(row["obstacles"], json::array());
  EXPECT_EQ(row.size(), kDistinctCells.size() + 5);
}

// Every PathMetrics field must reach the row, results.csv, results.json and `solve`'s metrics
// object. The structured binding names every field in declaration order: adding a field to
// PathMetrics stops this test from compiling until it is listed here, and then the test fails
// until the schema has a column for it.
TEST(ResultSchema, EveryPathMetricsFieldReachesTheCsvAndTheJson) {
  PathMetrics metrics;
  auto& [length, length_error_estimate, max_curvature, max_curvature_t, bending_energy,
         total_curvature, e1, e2, e3, min_speed, curvature_jumps, max_curvature_jump,
         max_tangent_jump_deg, max_join_gap, start_position_error, goal_position_error,
         start_heading_error_deg, goal_heading_error_deg, inaccuracy, clearance, collision_free,
         discrete_max_curvature] = metrics;
  // Distinct values, each exactly representable and written in full by formatNumber.
  double next = 1.0;
  const auto set = [&](auto& field) { field = (next += 0.125); };
  set(length), set(length_error_estimate), set(max_curvature), set(max_curvature_t),
      set(bending_energy), set(total_curvature), set(e1), set(e2), set(e3), set(min_speed);
  curvature_jumps = 17;
  set(max_curvature_jump), set(max_tangent_jump_deg), set(max_join_gap), set(start_position_error),
      set(goal_position_error), set(start_heading_error_deg), set(goal_heading_error_deg);
  set(clearance);
  collision_free = false;
  set(discrete_max_curvature);
  const std::vector<std::pair<std::string, double>> expected = {
      {"length", length},
      {"length_error_estimate", length_error_estimate},
      {"max_curvature", max_curvature},
      {"max_curvature_t", max_curvature_t},
      {"bending_energy", bending_energy},
      {"total_curvature", total_curvature},
      {"e1", *e1},
      {"e2", *e2},
      {"e3", *e3},
      {"min_speed", *min_speed},
      {"curvature_jumps", curvature_jumps},
      {"max_curvature_jump", max_curvature_jump},
      {"max_tangent_jump_deg", max_tangent_jump_deg},
      {"max_join_gap", max_join_gap},
      {"start_position_error", start_position_error},
      {"goal_position_error", goal_position_error},
      {"start_heading_error_deg", start_heading_error_deg},
      {"goal_heading_error_deg", goal_heading_error_deg},
      {"clearance", clearance},
      {"collision_free", *collision_free ? 1.0 : 0.0},
      {"discrete_max_curvature", *discrete_max_curvature}};
  inaccuracy = "max_curvature = 1e+20 on segment 0: near-cusp";

  ResultRow row = testing::okRow("s", "composite", "", 0.0, 0.0);
  row.metrics = metrics;
  const auto cells = cellsByHeader(formatResultsCsv({row}));
  ResultSet set_of_one;
  set_of_one.rows = {row};
  const json row_json = json::parse(formatResultsJson(set_of_one))["rows"][0];
  const OutputJson solve_metrics = metricsToJson(metrics);
  for (const auto& [name, value] : expected) {
    ASSERT_TRUE(cells.count(name)) << "results.csv has no column " << name;
    EXPECT_EQ(cells.at(name), formatNumber(value)) << name;
    EXPECT_EQ(row_json.at(name).get<double>(), value) << name;
    EXPECT_EQ(solve_metrics.at(name).get<double>(), value) << name;
    EXPECT_EQ(resultNumber(row, name), value) << name;
    EXPECT_TRUE(isNumericResultColumn(name)) << name;
  }
  // And the schema has no metric column beyond these.
  std::size_t metric_columns = 0;
  for (const auto& column : resultColumns()) {
    metric_columns += column.source == ColumnSource::kMetric ? 1 : 0;
  }
  // The one text metric.
  EXPECT_EQ(cells.at("inaccuracy"), inaccuracy);
  EXPECT_EQ(row_json.at("inaccuracy"), inaccuracy);
  EXPECT_EQ(solve_metrics.at("inaccuracy"), inaccuracy);
  EXPECT_EQ(metric_columns, expected.size() + 1);
  EXPECT_EQ(solve_metrics.size(), expected.size() + 1);
}

TEST(ResultsCsv, QuotesFieldsWithCommasQuotesAndLineBreaks) {
  const std::string csv = formatResultsCsv({failedRow()});
  const std::string line = csv.substr(csv.find('\n') + 1);
  // Expected by RFC 4180: quoted, inner quotes doubled; absent metrics are empty cells (11 of
  // them: length ... e3, curvature_jumps, iterations, the three times), then repetitions 0.
  const std::string expected_start =
      "\"weird, \"\"name\"\"\",dubins,radius=2,internal_error,"
      "\"dubins threw: bad value, \"\"quoted\"\"\nsecond line\r\nthird\",,,,,,,,,,,,0,"
      "\"table3:Dubins, rho = 1/kappa\",";
  EXPECT_EQ(line.substr(0, expected_start.size()), expected_start);
  // ..., dim, degree, tags (empty), evaluations, objective, length_error_estimate, inaccuracy,
  // clearance, collision_free, discrete_max_curvature, planning_time_us (absent), feasible 0,
  // trial and the time interval (absent).
  EXPECT_EQ(line.substr(line.size() - 19), ",3,7,,,,,,,,,,0,,,\n");
}

std::vector<ResultRow> roundTripRows() {
  ResultRow nan_row = distinctValuesRow();
  nan_row.scenario = "nan-row";
  nan_row.metrics->length = kNaN;
  nan_row.metrics->max_curvature = kInf;
  nan_row.metrics->bending_energy = -kInf;
  nan_row.metrics->e2.reset();
  nan_row.summary = SolveSummary{};
  return {distinctValuesRow(), failedRow(), nan_row};
}

TEST(ResultsCsv, RoundTripIsExact) {
  const auto rows = roundTripRows();
  const std::string csv = formatResultsCsv(rows);
  const auto back = parseResultsCsv(csv, "test.csv");
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->rows.size(), rows.size());
  EXPECT_TRUE(back->missing_columns.empty());
  EXPECT_EQ(formatResultsCsv(back->rows), csv);
  EXPECT_EQ(back->rows[0].metrics->max_curvature, 0.1);
  EXPECT_EQ(back->rows[0].metrics->e1, 1.0 / 3.0);
  EXPECT_EQ(back->rows[0].summary.evaluations, 34);
  EXPECT_FALSE(back->rows[1].metrics.has_value());
  EXPECT_FALSE(back->rows[1].summary.iterations.has_value());
  EXPECT_TRUE(std::isnan(back->rows[2].metrics->length));
  EXPECT_EQ(back->rows[2].metrics->max_curvature, kInf);
  EXPECT_EQ(back->rows[2].metrics->bending_energy, -kInf);
  EXPECT_FALSE(back->rows[2].metrics->e2.has_value());
}

TEST(ResultsCsv, AcceptsCrLfAndReordersByHeaderName) {
  const std::string csv = "status,solver,scenario,params,unknown_extra\r\nok,dubins,a,,x\r\n";
  const auto set = parseResultsCsv(csv, "x.csv");
  ASSERT_TRUE(set.ok()) << set.error();
  ASSERT_EQ(set->rows.size(), 1u);
  EXPECT_EQ(set->rows[0].scenario, "a");
  EXPECT_EQ(set->rows[0].solver, "dubins");
  EXPECT_EQ(set->rows[0].status, "ok");
  EXPECT_FALSE(set->rows[0].metrics.has_value());
  EXPECT_EQ(set->missing_columns.size(), resultColumns().size() - 4);
}

TEST(ResultsCsv, RejectsBadInputWithAMessage) {
  const auto unclosed = parseResultsCsv("scenario,solver,params,status\n\"a,b,c,d\n", "u.csv");
  ASSERT_FALSE(unclosed.ok());
  EXPECT_NE(unclosed.error().find("u.csv"), std::string::npos);
  const auto short_record = parseResultsCsv("scenario,solver,params,status\na,b\n", "s.csv");
  ASSERT_FALSE(short_record.ok());
  EXPECT_NE(short_record.error().find("2 fields"), std::string::npos);
  const auto bad_number =
      parseResultsCsv("scenario,solver,params,status,length\na,b,,ok,12abc\n", "n.csv");
  ASSERT_FALSE(bad_number.ok());
  EXPECT_NE(bad_number.error().find("'length' = '12abc'"), std::string::npos);
  const auto no_status = parseResultsCsv("scenario,solver,params\n", "h.csv");
  ASSERT_FALSE(no_status.ok());
  EXPECT_NE(no_status.error().find("'status'"), std::string::npos);
  // A measured row must say how many curvature jumps it has: no integer means "unknown".
  const auto no_jumps = parseResultsCsv(
      "scenario,solver,params,status,length,curvature_jumps\na,b,,ok,1.5,\n", "j.csv");
  ASSERT_FALSE(no_jumps.ok());
  EXPECT_NE(no_jumps.error().find("column 'curvature_jumps'"), std::string::npos)
      << no_jumps.error();
}

ResultSet headerAndRows() {
  ResultSet set;
  set.header.tool_version = "0.1.0";
  set.header.git_revision = "abc1234-dirty";
  set.header.build_type = "Release";
  set.header.compiler = "GNU 12.2.0";
  set.header.cpu = "Some CPU \"quoted\"";
  set.header.date_utc = "2025-01-02T03:04:05Z";
  set.header.corpus_version = "sha256:0123456789abcdef";
  set.header.command_line = "smoothbench run --jobs 2";
  set.header.timing_method = "steady_clock";
  set.header.shard = "1/2";
  set.header.skipped_files = {"a/typo.json: line 1: expected ':'", "b.json: unreadable"};
  set.header.solvers = {{"composite", "w1·E1 + w2·E2 \"quoted\""}, {"dubins", "the length"}};
  set.rows = roundTripRows();
  return set;
}

TEST(ResultsJson, RoundTripIsExactIncludingHeaderDiagnosticsPathsAndNonFinite) {
  ResultSet set = headerAndRows();
  set.rows[2].diagnostics.set("residual", kNaN);
  set.rows[2].diagnostics.set("bound", -kInf);
  set.rows[2].path =
      testing::pathOf(R"([{"type":"line","start":[0,0],"end":[1,"nan"]},)"
                      R"({"type":"arc","center":[1,0],"radius":"inf","start_angle":0,"sweep":1}])");
  const std::string text = formatResultsJson(set);
  const auto back = parseResultsJson(text, "r.json");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->header.git_revision, set.header.git_revision);
  EXPECT_EQ(back->header.cpu, set.header.cpu);
  EXPECT_EQ(back->header.shard, "1/2");
  EXPECT_EQ(back->header.corpus_version, set.header.corpus_version);
  EXPECT_EQ(back->header.skipped_files, set.header.skipped_files);
  ASSERT_EQ(back->header.solvers.size(), 2u);
  EXPECT_EQ(back->header.solvers[0].name, "composite");
  EXPECT_EQ(back->header.solvers[0].minimizes, set.header.solvers[0].minimizes);
  EXPECT_EQ(back->header.solvers[1].name, "dubins");
  // A file written before the two lists has neither.
  const auto old_file = parseResultsJson(R"({"header": {"shard": ""}, "rows": []})", "old.json");
  ASSERT_TRUE(old_file.ok()) << old_file.error();
  EXPECT_TRUE(old_file->header.skipped_files.empty() && old_file->header.solvers.empty());
  const auto bad = parseResultsJson(R"({"header": {"skipped_files": "x"}, "rows": []})", "b.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("skipped_files"), std::string::npos) << bad.error();
  ASSERT_EQ(back->rows.size(), 3u);
  EXPECT_TRUE(back->missing_columns.empty());
  EXPECT_EQ(formatResultsJson(*back), text);
  EXPECT_TRUE(std::isnan(back->rows[2].metrics->length));
  EXPECT_EQ(back->rows[0].summary.path_kind, PathKind::kAnswer);
  ASSERT_EQ(back->rows[2].path.segments.size(), 2u);
  EXPECT_TRUE(std::isnan(std::get<LineSegment>(back->rows[2].path.segments[0]).end[1]));
  EXPECT_EQ(std::get<ArcSegment>(back->rows[2].path.segments[1]).radius, kInf);
  // One convention for numbers that are not finite, in rows, diagnostics and paths alike; null
  // only for an absent value.
  EXPECT_NE(text.find(R"("length":"nan","max_curvature":"inf","bending_energy":"-inf")"),
            std::string::npos);
  EXPECT_NE(text.find(R"("residual":"nan","bound":"-inf")"), std::string::npos);
  EXPECT_NE(text.find(R"("end":[1.0,"nan"])"), std::string::npos);
  EXPECT_NE(text.find(R"("radius":"inf")"), std::string::npos);
  EXPECT_NE(text.find(R"("e2":null)"), std::string::npos);
  // Diagnostics are embedded as JSON (not a string), in the solver's order.
  EXPECT_NE(text.find(R"("diagnostics":{"iterations":12,"objective":0.5,"library":"nlopt"})"),
            std::string::npos);
}

TEST(ResultsJson, CarriesTheSchemaAndTheStatuses) {
  const json document = json::parse(formatResultsJson(headerAndRows()));
  const json& schema = document["schema"];
  ASSERT_TRUE(schema["columns"].is_array());
  const auto names = resultCsvColumns();
  ASSERT_EQ(schema["columns"].size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const json& column = schema["columns"][i];
    EXPECT_EQ(column["name"], names[i]);
    EXPECT_TRUE(column["type"] == "text" || column["type"] == "real" || column["type"] == "integer")
        << column;
    EXPECT_TRUE(column["description"].is_string());
  }
  EXPECT_EQ(schema["columns"][5]["name"], "length");
  EXPECT_EQ(schema["columns"][5]["unit"], "m");
  EXPECT_EQ(schema["columns"][5]["source"], "metric");
  EXPECT_EQ(schema["columns"][13]["unit"], "us");
  EXPECT_EQ(schema["columns"][13]["source"], "timing");
  std::vector<std::string> statuses;
  for (const auto& status : schema["statuses"]) statuses.push_back(status["name"]);
  for (const SolveStatus status : kAllSolveStatuses) {
    EXPECT_NE(std::find(statuses.begin(), statuses.end(), statusName(status)), statuses.end())
        << statusName(status);
  }
  EXPECT_NE(std::find(statuses.begin(), statuses.end(), "error"), statuses.end());
  // The harness's own statuses, beside the solvers' (error is checked above).
  const std::vector<std::string> harness_statuses = {
      "inaccurate_metric", "planning_failed", "crashed", "memory_limit", "constraint_violation"};
  for (const std::string& harness : harness_statuses) {
    EXPECT_NE(std::find(statuses.begin(), statuses.end(), harness), statuses.end()) << harness;
  }
  EXPECT_EQ(statuses.size(), std::size(kAllSolveStatuses) + harness_statuses.size() + 1)
      << "a status without a solver enum (or one missing from this list)";
  EXPECT_EQ(schema["json_only_fields"].size(), 5u);
}

// A results.json written before some columns were appended (they are simply absent from its
// rows) reads back: those columns are listed as missing, a missing real metric is unknown (NaN), a
// missing optional one empty, and everything else is as written.
TEST(ResultsJson, ReadsAFileWrittenBeforeTheAppendedColumns) {
  const std::vector<std::string> appended = {
      "evaluations", "objective",      "length_error_estimate",  "inaccuracy",
      "clearance",   "collision_free", "discrete_max_curvature", "planning_time_us",
      "feasible",    "trial"};
  ResultSet set;
  set.rows = {distinctValuesRow()};
  json old = json::parse(formatResultsJson(set));
  for (auto& row : old["rows"]) {
    for (const auto& name : appended) row.erase(name);
    row.erase("planned_path");  // JSON-only fields added with planning_time_us
    row.erase("obstacles");
  }
  const auto back = parseResultsJson(old.dump(), "old.json");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->missing_columns, appended);
  ASSERT_EQ(back->rows.size(), 1u);
  const ResultRow& row = back->rows[0];
  ASSERT_TRUE(row.metrics.has_value());
  EXPECT_TRUE(std::isnan(row.metrics->length_error_estimate));
  EXPECT_TRUE(std::isnan(row.metrics->clearance));
  EXPECT_FALSE(row.metrics->collision_free.has_value());
  EXPECT_FALSE(row.metrics->discrete_max_curvature.has_value());
  EXPECT_FALSE(row.planning_time_us.has_value());
  EXPECT_FALSE(row.trial.has_value());
  EXPECT_FALSE(row.summary.evaluations.has_value());
  EXPECT_EQ(row.metrics->length, distinctValuesRow().metrics->length);
}

TEST(ResultsJson, PlannedPathAndObstaclesRoundTrip) {
  ResultSet set;
  set.rows = {distinctValuesRow()};
  Path polyline;
  polyline.dim = 2;
  Point a(2), b(2), c(2);
  a << 0, 0;
  b << 1.5, 0.25;
  c << 3, 1;
  polyline.segments = {LineSegment{a, b}, LineSegment{b, c}};
  set.rows[0].planned_path = polyline;
  set.rows[0].obstacles = {Obstacle{b, 0.125}, Obstacle{c, 2.5}};
  const auto back = parseResultsJson(formatResultsJson(set), "plan.json");
  ASSERT_TRUE(back.ok()) << back.error();
  const ResultRow& row = back->rows.at(0);
  ASSERT_EQ(row.planned_path.segments.size(), 2u);
  EXPECT_EQ(std::get<LineSegment>(row.planned_path.segments[1]).end, c);
  ASSERT_EQ(row.obstacles.size(), 2u);
  EXPECT_EQ(row.obstacles[0].center, b);
  EXPECT_EQ(row.obstacles[1].radius, 2.5);
  EXPECT_EQ(row.planning_time_us, 1234.5);
}

TEST(ResultsJson, ReadsTheCommittedReference) {
  const auto reference =
      readResultSet(std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "reports/reference");
  ASSERT_TRUE(reference.ok()) << reference.error();
  ASSERT_FALSE(reference->rows.empty());
  for (const auto& row : reference->rows) {
    // Measured rows: ok, and the not-ok statuses that keep the measured values.
    const bool measured = row.status == "ok" || row.status == "inaccurate_metric" ||
                          row.status == "constraint_violation";
    EXPECT_EQ(row.metrics.has_value(), measured) << row.scenario << " " << row.solver;
    if (!row.metrics) continue;
    EXPECT_GT(row.metrics->length, 0.0);
    EXPECT_FALSE(row.path.empty());
  }
}

TEST(ResultsJson, RejectsMalformedDocuments) {
  EXPECT_FALSE(parseResultsJson("", "a.json").ok());
  EXPECT_FALSE(parseResultsJson("[]", "a.json").ok());
  EXPECT_FALSE(parseResultsJson(R"({"header": {}, "rows": {}})", "a.json").ok());
  const auto bad = parseResultsJson(R"({"header": {}, "rows": [{"length": [1]}]})", "b.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("b.json: field 'rows[0].length' = [1]: must be a number"),
            std::string::npos)
      << bad.error();
  const auto bad_point = parseResultsJson(
      R"({"header": {}, "rows": [{"status": "ok", "path": [{"type": "line", "start": [0, 0],
          "end": [1, 2, 3]}]}]})",
      "p.json");
  ASSERT_FALSE(bad_point.ok());
  EXPECT_NE(bad_point.error().find("field 'rows[0].path[0].end' = [1,2,3]"), std::string::npos)
      << bad_point.error();
}

TEST(ResultFiles, WriteThenReadAndOverwriteAtomically) {
  const testing::ScopedTempDir temp("results-io");
  const auto dir = temp / "out";
  ResultSet set;
  set.header.corpus_version = "sha256:1";
  set.rows = {distinctValuesRow()};
  ASSERT_TRUE(writeResultFiles(dir, set).ok());
  set.rows.push_back(failedRow());
  ASSERT_TRUE(writeResultFiles(dir, set).ok());
  const auto back = readResultSet(dir);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->rows.size(), 2u);
  const auto csv = readWholeFile(dir / "results.csv");
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(*csv, formatResultsCsv(set.rows));
  // No temporary file is left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);
  std::filesystem::remove_all(dir);
}

TEST(ResultFiles, FailedWriteLeavesThePreviousFileIntact) {
  const testing::ScopedTempDir temp("atomic");
  const auto dir = temp / "out";
  ASSERT_TRUE(writeFileAtomically(dir / "report.md", "good").ok());
  // A directory in the way of the rename makes the write fail after the temporary was written.
  std::filesystem::create_directories(dir / "blocked" / "inner");
  const auto status = writeFileAtomically(dir / "blocked", "new");
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(*readWholeFile(dir / "report.md"), "good");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);  // report.md and blocked/, no temporary
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smoothbench
