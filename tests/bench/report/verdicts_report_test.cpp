// The report's verdicts end to end, on a small corpus of the kind a new user writes: a path
// through an obstacle never wins, a polyline's κmax is never compared (nor printed as 0), an
// unsupported answer is not a win, the reference is chosen as asked, derived rows are no
// baselines, and the CSV files have the columns the issue's contract names.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "bench/io/csv.hpp"
#include "bench/report/reporter.hpp"
#include "support/table_parsing.hpp"
#include "support/verdict_rows.hpp"

namespace smoothbench {
namespace {

using testing::collidingRow;
using testing::failedRow;
using testing::kinkedRow;
using testing::verdictRow;

std::map<std::string, std::string> filesOf(const std::vector<OutputFile>& files) {
  std::map<std::string, std::string> out;
  for (const auto& file : files) out[file.relative.string()] = file.content;
  return out;
}

std::vector<std::map<std::string, std::string>> csvRecords(const std::string& text) {
  auto rows = splitCsv(text, "test");
  EXPECT_TRUE(rows.ok());
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t r = 1; r < rows->size(); ++r) {
    std::map<std::string, std::string> record;
    for (std::size_t c = 0; c < rows->front().size(); ++c) {
      record[rows->front()[c]] = c < (*rows)[r].size() ? (*rows)[r][c] : "";
    }
    out.push_back(record);
  }
  return out;
}

std::vector<std::string> csvHeader(const std::string& text) {
  auto rows = splitCsv(text, "test");
  return rows.ok() && !rows->empty() ? rows->front() : std::vector<std::string>{};
}

ResultSet userCorpus() {
  ResultSet results;
  results.header.solvers = {
      {"composite", ""}, {"dubins", ""}, {"polyline", ""}, {"exact-bending", ""}};
  ResultRow ours = verdictRow("obstacle", "composite", "w1=0;w2=1", 10, 0.5, 1.0);
  ours.metrics->clearance = 0.2;
  ResultRow through = collidingRow("obstacle", "dubins", 8.5);  // shorter, but collides
  through.params = "radius=1";
  results.rows = {ours,
                  through,
                  kinkedRow("obstacle", "polyline", 9.0),
                  failedRow("obstacle", "exact-bending", "", "unsupported", "no obstacles"),
                  verdictRow("free", "composite", "w1=0;w2=1", 5, 0.2, 1.0),
                  verdictRow("free", "dubins", "radius=1", 5.5, 1.0, 0.5),
                  kinkedRow("free", "polyline", 4.9),
                  verdictRow("free", "exact-bending", "", 5.2, 0.1, 900.0)};
  return results;
}

TEST(VerdictsReport, ACollidingShorterPathIsABaselineFailureNotAWin) {
  const auto files = filesOf(renderReport(userCorpus(), {}));
  const auto paired = csvRecords(files.at("paired.csv"));
  bool seen = false;
  for (const auto& row : paired) {
    if (row.at("scenario") != "obstacle" || row.at("baseline") != "dubins") continue;
    seen = true;
    EXPECT_EQ(row.at("length_outcome"), "baseline_failed");
    EXPECT_EQ(row.at("curvature_outcome"), "baseline_failed");
    EXPECT_EQ(row.at("bending_outcome"), "baseline_failed");
    EXPECT_EQ(row.at("reference_feasible"), "1");
    EXPECT_EQ(row.at("baseline_feasible"), "0");
  }
  EXPECT_TRUE(seen);
  // The per-scenario table shows clearance and collision-free for the obstacle scenario only.
  const std::string& md = files.at("report.md");
  const auto obstacle = md.find("### `obstacle`");
  const auto free = md.find("### `free`");
  ASSERT_NE(obstacle, std::string::npos);
  ASSERT_NE(free, std::string::npos);
  const std::string free_section = md.substr(free, md.find("### `obstacle`") - free);
  const std::string obstacle_section = md.substr(obstacle, md.find("##", obstacle + 5) - obstacle);
  EXPECT_NE(obstacle_section.find("clearance (m)"), std::string::npos);
  EXPECT_NE(obstacle_section.find("collision-free"), std::string::npos);
  EXPECT_EQ(free_section.find("clearance (m)"), std::string::npos);
}

TEST(VerdictsReport, APolylineKappaIsNotComparableAndNeverPrintedAsZero) {
  const auto files = filesOf(renderReport(userCorpus(), {}));
  for (const auto& row : csvRecords(files.at("paired.csv"))) {
    if (row.at("baseline") != "polyline") continue;
    EXPECT_EQ(row.at("curvature_outcome"), "not_comparable");
    EXPECT_EQ(row.at("bending_outcome"), "not_comparable");
    EXPECT_EQ(row.at("baseline_max_curvature"), "");  // never 0
    EXPECT_NE(row.at("length_outcome"), "not_comparable");
  }
  const std::string& md = files.at("report.md");
  // The polyline's row in the scenario table (`free` first, name order): length 4.9, κmax "—",
  // discrete κmax 0.8 beside it, ∫κ²ds "—".
  const auto line = md.find("| polyline |");
  ASSERT_NE(line, std::string::npos);
  const std::string row = md.substr(line, md.find('\n', line) - line);
  EXPECT_NE(row.find("| 4.9 | — | 0.8 | — |"), std::string::npos) << row;
}

TEST(VerdictsReport, UnsupportedIsNotApplicableNotAWin) {
  const auto files = filesOf(renderReport(userCorpus(), {}));
  for (const auto& row : csvRecords(files.at("paired.csv"))) {
    if (row.at("scenario") == "obstacle" && row.at("baseline") == "exact-bending") {
      EXPECT_EQ(row.at("length_outcome"), "not_applicable");
    }
  }
}

TEST(VerdictsReport, TheReferenceIsChosenAndNamed) {
  ResultSet results = userCorpus();
  ReportOptions options;
  options.reference = "dubins";
  const auto files = filesOf(renderReport(results, {}, options));
  for (const auto& row : csvRecords(files.at("paired.csv")))
    EXPECT_EQ(row.at("reference"), "dubins");
  EXPECT_NE(files.at("report.md").find("Reference: **dubins** (chosen with `--reference`)"),
            std::string::npos);
  // Recorded by the run.
  results.header.reference = "polyline";
  const auto recorded = filesOf(renderReport(results, {}));
  EXPECT_NE(recorded.at("report.md").find("Reference: **polyline** (recorded by the run"),
            std::string::npos);
  // Neither: composite, when it is in the run.
  results.header.reference.clear();
  EXPECT_NE(filesOf(renderReport(results, {})).at("report.md").find("Reference: **composite**"),
            std::string::npos);
}

TEST(VerdictsReport, DerivedRowsAreNotBaselines) {
  const TableDefinition table = testing::parseOk(R"({
    "id": "t", "title": "T", "scenarios": ["free"], "columns": ["length"],
    "rows": [
      {"label": "P", "solver": "composite", "params": {"w1": 0, "w2": 1}},
      {"label": "D", "solver": "dubins",
       "params": {"radius": {"from_row": "P", "metric": "max_curvature",
                             "transform": "reciprocal"}}}
    ]})");
  ResultSet results = userCorpus();
  ResultRow derived = verdictRow("free", "dubins", "radius=5", 5.01, 0.2, 0.4);
  derived.setting = "t:D";
  results.rows.push_back(derived);
  const auto files = filesOf(renderReport(results, {table}));
  for (const auto& row : csvRecords(files.at("paired.csv"))) {
    EXPECT_NE(row.at("baseline_params"), "radius=5");
  }
  for (const auto& row : csvRecords(files.at("ranks.csv"))) EXPECT_NE(row.at("params"), "radius=5");
}

TEST(VerdictsReport, TheCsvFilesHaveTheContractColumns) {
  const auto files = filesOf(renderReport(userCorpus(), {}));
  const std::vector<std::string> paired = csvHeader(files.at("paired.csv"));
  const std::vector<std::string> paired_start = {"scenario",
                                                 "reference",
                                                 "baseline",
                                                 "baseline_params",
                                                 "reference_params",
                                                 "reference_status",
                                                 "baseline_status",
                                                 "reference_length",
                                                 "baseline_length",
                                                 "length_outcome",
                                                 "reference_max_curvature",
                                                 "baseline_max_curvature",
                                                 "curvature_outcome",
                                                 "reference_time_median_us",
                                                 "baseline_time_median_us",
                                                 "time_ratio"};
  ASSERT_GE(paired.size(), paired_start.size());
  EXPECT_EQ(std::vector<std::string>(paired.begin(), paired.begin() + 16), paired_start);
  for (const char* column : {"reference_feasible", "baseline_feasible", "bending_outcome"}) {
    EXPECT_NE(std::find(paired.begin(), paired.end(), column), paired.end()) << column;
  }
  const auto starts = [&](const std::string& file, std::vector<std::string> columns) {
    const auto header = csvHeader(files.at(file));
    ASSERT_GE(header.size(), columns.size()) << file;
    EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + columns.size()), columns)
        << file;
  };
  starts("ranks.csv", {"scenario", "metric", "solver", "params", "rank"});
  starts("win_matrix.csv", {"metric", "row_solver", "row_params", "column_solver", "column_params",
                            "wins", "losses", "ties", "pairs"});
  starts("profiles.csv", {"metric", "solver", "params", "tau", "fraction", "scenarios"});
  starts("paired_tests.csv", {"reference", "reference_params", "baseline", "baseline_params",
                              "metric", "n", "median_ratio", "ci_low", "ci_high", "wilcoxon_p"});
}

TEST(VerdictsReport, TheIndexIsGeneratedFromTheSectionList) {
  const std::string md = filesOf(renderReport(userCorpus(), {})).at("report.md");
  for (const char* anchor : {"run", "solvers", "scenarios", "verdicts", "paired", "ranks",
                             "profiles", "paired-tests", "trials", "failures"}) {
    EXPECT_NE(md.find(fmt::format("](#{})", anchor)), std::string::npos) << anchor;
    EXPECT_NE(md.find(fmt::format("<a id=\"{}\"></a>", anchor)), std::string::npos) << anchor;
  }
  // No paper table in this corpus: no such section, no index entry.
  EXPECT_EQ(md.find("#paper-tables"), std::string::npos);
}

}  // namespace
}  // namespace smoothbench
