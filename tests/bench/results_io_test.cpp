// results.csv / results.json: exact round trips, RFC 4180 quoting, absent values and NaN, and
// atomic writes. The expected CSV text is written out by hand from the RFC rules, not produced by
// the code under test.
#include "bench/results/results_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "bench/io/atomic_write.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

ResultRow fullRow() {
  ResultRow row;
  row.scenario = "paper-ex1";
  row.solver = "composite";
  row.params = "w1=0.2;w2=0.8";
  row.setting = "scenario[1]";
  row.status = "ok";
  row.message = "";
  row.length = 6.283185307179586;
  row.max_curvature = 0.1;  // not exactly representable: the text must still read back exactly
  row.max_curvature_t = 0.5;
  row.bending_energy = 1e-300;
  row.total_curvature = 3.0;
  row.e1 = 1.0 / 3.0;
  row.e2 = 2.5e10;
  row.e3 = 0.0;
  row.min_speed = 4.0;
  row.curvature_jumps = 0;
  row.max_curvature_jump = 0.0;
  row.max_tangent_jump_deg = 1e-9;
  row.max_join_gap = 0.0;
  row.start_position_error = 0.0;
  row.goal_position_error = 2.220446049250313e-16;
  row.start_heading_error_deg = 0.0;
  row.goal_heading_error_deg = 0.0;
  row.iterations = 12;
  row.time_median_us = 1.25;
  row.time_min_us = 1.0;
  row.time_max_us = 3.0;
  row.repetitions = 101;
  row.dim = 2;
  row.degree = 6;
  row.tags = "paper example1";
  row.diagnostics_json = R"({"iterations":12,"objective":0.5,"library":"nlopt"})";
  row.path_json = R"([{"type":"bezier","control_points":[[0.0,0.0],[1.0,2.0]]}])";
  return row;
}

ResultRow failedRow() {
  ResultRow row;
  row.scenario = "weird, \"name\"";
  row.solver = "dubins";
  row.params = "radius=2";
  row.setting = "table3:Dubins, rho = 1/kappa";
  row.status = "internal_error";
  row.message = "dubins threw: bad value, \"quoted\"\nsecond line\r\nthird";
  row.dim = 3;
  row.degree = 7;
  return row;  // every metric absent
}

void expectSameRow(const ResultRow& a, const ResultRow& b, bool with_json_fields) {
  for (const auto& column : resultCsvColumns()) {
    EXPECT_EQ(*resultCellText(a, column), *resultCellText(b, column)) << "column " << column;
  }
  if (with_json_fields) {
    EXPECT_EQ(a.diagnostics_json, b.diagnostics_json);
    EXPECT_EQ(a.path_json, b.path_json);
  }
}

TEST(ResultsCsv, HeaderHasTheContractColumnsFirstInOrder) {
  const std::vector<std::string> contract = {"scenario",
                                             "solver",
                                             "params",
                                             "status",
                                             "message",
                                             "length",
                                             "max_curvature",
                                             "bending_energy",
                                             "e1",
                                             "e2",
                                             "e3",
                                             "curvature_jumps",
                                             "iterations",
                                             "time_median_us",
                                             "time_min_us",
                                             "time_max_us",
                                             "repetitions"};
  const auto& columns = resultCsvColumns();
  ASSERT_GE(columns.size(), contract.size());
  for (std::size_t i = 0; i < contract.size(); ++i) EXPECT_EQ(columns[i], contract[i]);
  EXPECT_EQ(columns.back(), "tags");
  const std::string csv = formatResultsCsv({});
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find("scenario,solver,params,status,message,length,"),
            0u);
}

TEST(ResultsCsv, QuotesFieldsWithCommasQuotesAndLineBreaks) {
  const std::string csv = formatResultsCsv({failedRow()});
  const std::string line = csv.substr(csv.find('\n') + 1);
  // Expected by RFC 4180: quoted, inner quotes doubled; absent metrics are empty cells.
  const std::string expected_start =
      "\"weird, \"\"name\"\"\",dubins,radius=2,internal_error,"
      "\"dubins threw: bad value, \"\"quoted\"\"\nsecond line\r\nthird\",,,,,,,,,,,,0,"
      "\"table3:Dubins, rho = 1/kappa\",";
  EXPECT_EQ(line.substr(0, expected_start.size()), expected_start);
  EXPECT_EQ(line.substr(line.size() - 6), ",3,7,\n");
}

TEST(ResultsCsv, RoundTripIsExact) {
  ResultRow nan_row = fullRow();
  nan_row.scenario = "nan-row";
  nan_row.length = std::numeric_limits<double>::quiet_NaN();
  nan_row.max_curvature = std::numeric_limits<double>::infinity();
  nan_row.bending_energy = -std::numeric_limits<double>::infinity();
  const std::vector<ResultRow> rows = {fullRow(), failedRow(), nan_row};
  const std::string csv = formatResultsCsv(rows);
  const auto back = parseResultsCsv(csv, "test.csv");
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) expectSameRow(rows[i], (*back)[i], false);
  EXPECT_EQ((*back)[0].max_curvature, 0.1);
  EXPECT_EQ((*back)[0].e1, 1.0 / 3.0);
  EXPECT_FALSE((*back)[1].length.has_value());
  EXPECT_FALSE((*back)[1].iterations.has_value());
  EXPECT_TRUE(std::isnan(*(*back)[2].length));
  EXPECT_EQ(*(*back)[2].max_curvature, std::numeric_limits<double>::infinity());
  EXPECT_EQ(*(*back)[2].bending_energy, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(formatResultsCsv(*back), csv);
}

TEST(ResultsCsv, AcceptsCrLfAndReordersByHeaderName) {
  const std::string csv = "status,solver,scenario,params,unknown_extra\r\nok,dubins,a,,x\r\n";
  const auto rows = parseResultsCsv(csv, "x.csv");
  ASSERT_TRUE(rows.ok()) << rows.error();
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].scenario, "a");
  EXPECT_EQ((*rows)[0].solver, "dubins");
  EXPECT_EQ((*rows)[0].status, "ok");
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
}

TEST(ResultsJson, RoundTripIsExactIncludingHeaderDiagnosticsAndNan) {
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
  ResultRow nan_row = fullRow();
  nan_row.e2 = std::numeric_limits<double>::quiet_NaN();
  nan_row.diagnostics_json = "";
  set.rows = {fullRow(), failedRow(), nan_row};
  const std::string text = formatResultsJson(set);
  const auto back = parseResultsJson(text, "r.json");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->header.git_revision, set.header.git_revision);
  EXPECT_EQ(back->header.cpu, set.header.cpu);
  EXPECT_EQ(back->header.shard, "1/2");
  EXPECT_EQ(back->header.corpus_version, set.header.corpus_version);
  ASSERT_EQ(back->rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) expectSameRow(set.rows[i], back->rows[i], true);
  EXPECT_TRUE(std::isnan(*back->rows[2].e2));
  EXPECT_EQ(formatResultsJson(*back), text);
  // Diagnostics are embedded as JSON (not a string), in the solver's order.
  EXPECT_NE(text.find(R"("diagnostics":{"iterations":12,"objective":0.5,"library":"nlopt"})"),
            std::string::npos);
  EXPECT_NE(text.find(R"("e2":"nan")"), std::string::npos);
  EXPECT_NE(text.find(R"("length":null)"), std::string::npos);
}

TEST(ResultsJson, RejectsMalformedDocuments) {
  EXPECT_FALSE(parseResultsJson("", "a.json").ok());
  EXPECT_FALSE(parseResultsJson("[]", "a.json").ok());
  EXPECT_FALSE(parseResultsJson(R"({"header": {}, "rows": {}})", "a.json").ok());
  const auto bad = parseResultsJson(R"({"header": {}, "rows": [{"length": [1]}]})", "b.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("rows[0]"), std::string::npos);
  EXPECT_NE(bad.error().find("'length'"), std::string::npos);
}

TEST(ResultFiles, WriteThenReadAndOverwriteAtomically) {
  const testing::ScopedTempDir temp("results-io");
  const auto dir = temp / "out";
  ResultSet set;
  set.header.corpus_version = "sha256:1";
  set.rows = {fullRow()};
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
