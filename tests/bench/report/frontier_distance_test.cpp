// The frontier in the report (issue 11 item 2): tables of kind "distance" (row fields series,
// timed, excess_over), the frontier series in the trade-off figure, and the excess length
// against an independent computation: on the degree-4 family with one free point, the runner
// runs the composite settings and the bounded-curvature rows derived from their κmax, and the
// table's excess length must match 100 (L_composite / L_frontier − 1) with both lengths and the
// composite κmax computed by the test's own code (Simpson, dense sampling) and the frontier by
// brute force over the free point (tests/support/quartic_frontier.hpp). Rows a distance table
// shares with another table keep that table's label.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/report/distance_table.hpp"
#include "bench/report/reporter.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/run/runner.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/parameters.hpp"
#include "support/quartic_frontier.hpp"
#include "support/result_rows.hpp"
#include "support/table_parsing.hpp"

namespace smoothbench {
namespace {

using testing::parseError;
using testing::parseOk;

// The committed data/tables/frontier-table3.json's shape, on the quartic, without time limits.
const char* kDistanceTable = R"({
  "id": "frontier-test", "kind": "distance", "title": "Distance to the frontier, test",
  "notes": "n", "scenarios": ["quartic"], "columns": ["length", "max_curvature"],
  "rows": [
    {"label": "E1", "solver": "composite", "params": {"w1": 1, "w2": 0},
     "excess_over": ["Frontier at E1", "Dubins at E1"]},
    {"label": "Frontier at E1", "solver": "bounded-curvature",
     "params": {"max_time_s": 86400,
                "kappa_max": {"from_row": "E1", "metric": "max_curvature"}},
     "excess_over": ["Dubins at E1"], "timed": false},
    {"label": "Dubins at E1", "solver": "dubins",
     "params": {"radius": {"from_row": "E1", "metric": "max_curvature",
                           "transform": "reciprocal"}}},
    {"label": "E2", "solver": "composite", "params": {"w1": 0, "w2": 1},
     "excess_over": ["Frontier at E2"]},
    {"label": "Frontier at E2", "solver": "bounded-curvature",
     "params": {"max_time_s": 86400,
                "kappa_max": {"from_row": "E2", "metric": "max_curvature"}},
     "timed": false}
  ]})";

TEST(DistanceTableDefinition, ParsesSeriesTimedAndExcessOver) {
  const TableDefinition table = parseOk(kDistanceTable);
  EXPECT_EQ(table.kind, "distance");
  ASSERT_EQ(table.rows.size(), 5u);
  EXPECT_EQ(table.rows[0].excess_over,
            (std::vector<std::string>{"Frontier at E1", "Dubins at E1"}));
  EXPECT_TRUE(table.rows[0].timed);
  EXPECT_FALSE(table.rows[1].timed);
  EXPECT_EQ(table.rows[1].derived.at("kappa_max").transform, "identity");
  EXPECT_TRUE(table.rows[0].series.empty());
  const TableDefinition sweep = parseOk(R"({"id": "s", "kind": "sweep", "scenarios": ["x"],
      "columns": ["length"], "rows": [
        {"label": "a", "solver": "composite", "params": {"w1": 1, "w2": 0}},
        {"label": "K = 1", "solver": "bounded-curvature", "params": {"kappa_max": 1},
         "series": "frontier", "timed": false}]})");
  EXPECT_EQ(sweep.rows[1].series, "frontier");
  EXPECT_FALSE(sweep.rows[1].timed);
  EXPECT_TRUE(sweep.rows[0].timed);
}

TEST(DistanceTableDefinition, BadFieldsNameTheFieldAndTheRule) {
  const std::string text = kDistanceTable;
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string out = text;
    const auto pos = out.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return out.replace(pos, from.size(), to);
  };
  EXPECT_NE(parseError(variant("\"Frontier at E1\", \"Dubins at E1\"]", "\"Nowhere\"]"))
                .find("field 'rows[0].excess_over[0]' = \"Nowhere\": no row of this table"),
            std::string::npos);
  EXPECT_NE(
      parseError(variant("\"excess_over\": [\"Frontier at E2\"]", "\"excess_over\": [\"E2\"]"))
          .find("a row cannot be measured over itself"),
      std::string::npos);
  EXPECT_NE(parseError(variant("\"kind\": \"distance\"", "\"kind\": \"table\""))
                .find("is for tables of kind \"distance\" only"),
            std::string::npos);
  EXPECT_NE(parseError(variant("\"timed\": false}", "\"series\": \"f\"}"))
                .find("field 'rows[1].series' = \"f\": is for tables of kind \"sweep\" only"),
            std::string::npos);
  const std::string timed = parseError(variant("\"timed\": false}", "\"timed\": 0}"));
  EXPECT_NE(timed.find("field 'rows[1].timed' = 0: must be true or false"), std::string::npos)
      << timed;
  EXPECT_NE(parseError(variant("\"kind\": \"distance\"", "\"kind\": \"distances\""))
                .find("must be \"table\", \"sweep\" or \"distance\""),
            std::string::npos);
}

// Hand-made rows of the distance table on one scenario: the excess of each pair, and "—" where a
// row failed.
TEST(DistanceTable, ExcessOfEachPairFromTheRowsFound) {
  const TableDefinition table = parseOk(kDistanceTable);
  const double k1 = 2.0 / 3.0, k2 = 0.4;
  std::vector<ResultRow> rows = {
      testing::okRow("quartic", "composite", "w1=1;w2=0", 6.3, k1),
      testing::okRow("quartic", "bounded-curvature",
                     formatParams({{"kappa_max", k1}, {"max_time_s", 86400.0}}), 6.0, k1),
      testing::okRow("quartic", "dubins", formatParams({{"radius", 1.0 / k1}}), 5.0, k1),
      testing::okRow("quartic", "composite", "w1=0;w2=1", 7.0, k2),
      testing::failedRow("quartic", "bounded-curvature",
                         formatParams({{"kappa_max", k2}, {"max_time_s", 86400.0}}), "infeasible",
                         "no curve")};
  const auto lines = excessLines(table, "quartic", rows);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].row->label, "E1");
  EXPECT_EQ(lines[0].reference->label, "Frontier at E1");
  EXPECT_NEAR(*lines[0].excess_pct, 5.0, 1e-12);  // 6.3 / 6.0
  EXPECT_EQ(lines[1].reference->label, "Dubins at E1");
  EXPECT_NEAR(*lines[1].excess_pct, 26.0, 1e-12);  // 6.3 / 5.0
  EXPECT_EQ(lines[2].row->label, "Frontier at E1");
  EXPECT_NEAR(*lines[2].excess_pct, 20.0, 1e-12);  // 6.0 / 5.0
  EXPECT_EQ(lines[3].reference_result, &rows[4]);
  EXPECT_FALSE(lines[3].excess_pct);

  std::vector<OutputFile> files;
  std::string md;
  writeDistanceTable(table, {"quartic"}, rows, files, md);
  EXPECT_NE(md.find("| E1 | w1=1;w2=0 | 0.6667 | 6.3 | Frontier at E1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| +5 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| — | ok; over: infeasible: no curve |"), std::string::npos) << md;
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].relative, "frontier-test.csv");
  EXPECT_NE(files[0].content.find(",6.3,6,"), std::string::npos) << files[0].content;
}

// A sweep with a frontier series: its points are joined in κmax order (whatever the row order),
// drawn dashed, with one legend entry; the output is the same twice.
TEST(DistanceTable, FrontierSeriesInTheTradeoffFigureIsSortedAndDeterministic) {
  const TableDefinition sweep = parseOk(R"({"id": "sw", "kind": "sweep", "scenarios": ["s"],
      "columns": ["length", "max_curvature"], "rows": [
        {"label": "w1 = 1", "solver": "composite", "params": {"w1": 1, "w2": 0}},
        {"label": "w1 = 0", "solver": "composite", "params": {"w1": 0, "w2": 1}},
        {"label": "K = 2", "solver": "bounded-curvature", "params": {"kappa_max": 2},
         "series": "frontier", "timed": false},
        {"label": "K = 1", "solver": "bounded-curvature", "params": {"kappa_max": 1},
         "series": "frontier", "timed": false},
        {"label": "K = 0.5", "solver": "bounded-curvature", "params": {"kappa_max": 0.5},
         "series": "frontier", "timed": false}]})");
  ResultSet results;
  results.rows = {testing::okRow("s", "composite", "w1=1;w2=0", 6.0, 2.0),
                  testing::okRow("s", "composite", "w1=0;w2=1", 7.0, 0.5),
                  testing::okRow("s", "bounded-curvature", "kappa_max=2", 5.9, 2.0),
                  testing::okRow("s", "bounded-curvature", "kappa_max=1", 6.2, 1.0),
                  testing::okRow("s", "bounded-curvature", "kappa_max=0.5", 6.8, 0.5)};
  const auto first = renderReport(results, {sweep});
  const auto second = renderReport(results, {sweep});
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].relative, second[i].relative);
    EXPECT_EQ(first[i].content, second[i].content) << first[i].relative;
  }
  const auto figure = std::find_if(first.begin(), first.end(), [](const OutputFile& f) {
    return f.relative == "figures/sw-s-tradeoff.svg";
  });
  ASSERT_NE(figure, first.end());
  EXPECT_NE(figure->content.find(">frontier</text>"), std::string::npos) << figure->content;
  // The dashed polyline of the series: x increasing along it (κmax order, not row order).
  const auto dashed = figure->content.find("stroke-dasharray");
  ASSERT_NE(dashed, std::string::npos);
  const auto start = figure->content.rfind("points=\"", dashed) + 8;
  const std::string points =
      figure->content.substr(start, figure->content.find('"', start) - start);
  std::vector<double> xs;
  for (std::size_t pos = 0; pos < points.size();) {
    xs.push_back(std::stod(points.substr(pos)));
    pos = points.find(' ', pos);
    if (pos == std::string::npos) break;
    ++pos;
  }
  ASSERT_EQ(xs.size(), 3u) << points;
  EXPECT_TRUE(std::is_sorted(xs.begin(), xs.end())) << points;
  EXPECT_LT(xs.front(), xs.back());
}

// Runner, derived rows and report on the quartic, against the test's own numbers.
TEST(DistanceTable, ExcessLengthMatchesAnIndependentComputationOnTheQuartic) {
  Problem problem = testing::quarticProblem();
  problem.weights = {{1.0, 0.0}, {0.0, 1.0}};
  const TableDefinition table = parseOk(kDistanceTable);
  RunOptions options;
  options.solvers = {"composite", "bounded-curvature", "dubins"};
  options.repetitions = 1;
  options.min_time_ms = 0.0;
  options.tables = {table};
  auto output = runBench(builtinSolvers(), {problem}, options);
  ASSERT_TRUE(output) << output.error();
  const auto lines = excessLines(table, "quartic", output->rows);
  ASSERT_EQ(lines.size(), 4u);
  for (const auto& line : lines) {
    ASSERT_TRUE(line.row_result && line.reference_result) << line.row->label;
    ASSERT_EQ(line.row_result->status, "ok") << line.row_result->message;
    ASSERT_EQ(line.reference_result->status, "ok") << line.reference_result->message;
    ASSERT_TRUE(line.excess_pct);
  }
  // The frontier rows are solved and measured but not timed; the composite rows are timed.
  EXPECT_EQ(lines[0].reference_result->repetitions, 0);
  EXPECT_FALSE(lines[0].reference_result->time_median_us);
  EXPECT_GE(lines[0].row_result->repetitions, 1);
  EXPECT_TRUE(lines[0].row_result->time_median_us);

  for (std::size_t i : {std::size_t{0}, std::size_t{3}}) {
    const ResultRow& composite = *lines[i].row_result;
    SCOPED_TRACE(composite.params);
    ASSERT_EQ(composite.path.segments.size(), 1u);
    const auto& cp = std::get<BezierSegment>(composite.path.segments.front()).curve.controlPoints();
    const testing::Quartic curve = testing::quarticWith(cp(2, 0), cp(2, 1));
    const double kappa = curve.kappaMax(2000);
    const double length = curve.length(4000);
    EXPECT_NEAR(*resultNumber(composite, "max_curvature"), kappa, 1e-9 * kappa);
    // The frontier row's bound is that κmax, taken from the composite row.
    EXPECT_NE(lines[i].reference_result->params.find(
                  "kappa_max=" + formatNumber(*resultNumber(composite, "max_curvature"))),
              std::string::npos);
    const double frontier = testing::shortestWithBound(kappa).length;
    const double expected = 100.0 * (length / frontier - 1.0);
    // Lengths agree to ~1e-6 relative (the solver meets K(1 + 1e-6)): 1e-4 percentage points.
    EXPECT_NEAR(*lines[i].excess_pct, expected, 2e-4) << "frontier brute force " << frontier;
    EXPECT_GT(*lines[i].excess_pct, -1e-4);
  }
  // The Dubins bound is below both (the shortest of all curves with κ ≤ κmax).
  EXPECT_GE(*lines[1].excess_pct, 0.0);
  EXPECT_GE(*lines[2].excess_pct, 0.0);
  EXPECT_GE(*lines[1].excess_pct, *lines[0].excess_pct);

  // The report's CSV carries the same numbers, and is the same twice.
  ResultSet results;
  results.rows = output->rows;
  const auto files = renderReport(results, {table});
  const auto csv = std::find_if(files.begin(), files.end(), [](const OutputFile& f) {
    return f.relative == "frontier-test.csv";
  });
  ASSERT_NE(csv, files.end());
  EXPECT_NE(csv->content.find(formatNumber(*lines[0].excess_pct)), std::string::npos)
      << csv->content;
  const auto again = renderReport(results, {table});
  ASSERT_EQ(files.size(), again.size());
  for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(files[i].content, again[i].content);
}

// A row a distance table shares with another table keeps the other table's label, whatever the
// order of the tables (distance tables' items come last in the work list).
TEST(DistanceTable, SharedRowsKeepTheLabelOfTheOtherTable) {
  Problem problem = testing::quarticProblem();
  problem.weights = {{0.0, 1.0}};
  const TableDefinition distance = parseOk(R"({"id": "d", "kind": "distance",
      "scenarios": ["quartic"], "columns": ["length"], "rows": [
        {"label": "E1 here", "solver": "composite", "params": {"w1": 1, "w2": 0},
         "excess_over": ["E2 here"]},
        {"label": "E2 here", "solver": "composite", "params": {"w1": 0, "w2": 1}}]})");
  const TableDefinition sweep = parseOk(R"({"id": "sw", "kind": "sweep",
      "scenarios": ["quartic"], "columns": ["length"], "rows": [
        {"label": "E1 there", "solver": "composite", "params": {"w1": 1, "w2": 0}}]})");
  RunOptions options;
  options.solvers = {"composite"};
  options.repetitions = 0;
  options.tables = {distance, sweep};
  auto output = runBench(builtinSolvers(), {problem}, options);
  ASSERT_TRUE(output) << output.error();
  ASSERT_EQ(output->rows.size(), 2u);
  for (const auto& row : output->rows) {
    EXPECT_EQ(row.setting, row.params == "w1=1;w2=0" ? "sw:E1 there" : "scenario[0]") << row.params;
  }
  const auto lines = excessLines(distance, "quartic", output->rows);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_TRUE(lines[0].excess_pct);
  EXPECT_LT(*lines[0].excess_pct, 0.0);  // the E1 curve is the shorter one
}

}  // namespace
}  // namespace smoothbench
