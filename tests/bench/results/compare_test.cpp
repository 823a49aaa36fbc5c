// Regression mode: changes beyond tolerance are regressions, changes within it are not; NaN that
// appears or disappears; status, missing and new rows; timing only with a time tolerance; every
// column with --all-columns; numbers inside text; the report comparison; the CLI's exit codes.
#include "bench/results/result_compare.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>

#include "bench/io/atomic_write.hpp"
#include "bench/report/report_compare.hpp"
#include "bench/results/results_io.hpp"
#include "support/result_rows.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ResultRow okRow(std::string scenario, double length) {
  ResultRow row = testing::okRow(std::move(scenario), "composite", "w1=0;w2=1", length, 0.25);
  row.metrics->bending_energy = 1.5;
  row.metrics->e1 = 10.0;
  row.metrics->e2 = 20.0;
  row.metrics->e3 = 0.0;
  row.time_median_us = 5.0;
  return row;
}

ResultSet setOf(std::vector<ResultRow> rows) {
  ResultSet set;
  set.header.corpus_version = "sha256:a";
  set.rows = std::move(rows);
  return set;
}

TEST(Compare, IdenticalSetsHaveNoChange) {
  const auto set = setOf({okRow("a", 6.0), okRow("b", 7.0)});
  const auto comparison = compareResults(set, set, {});
  EXPECT_EQ(comparison.rows_compared, 2u);
  EXPECT_TRUE(comparison.changes.empty());
  EXPECT_FALSE(comparison.hasRegression());
  EXPECT_NE(formatComparison(comparison).find("compared 2 rows: 0 change(s)"), std::string::npos);
}

TEST(Compare, TimingAgreementCountsRowsWhoseMediansLieInEachOthersInterval) {
  const auto timed = [](std::string scenario, double median, double low, double high) {
    ResultRow row = okRow(std::move(scenario), 6.0);
    row.time_median_us = median;
    row.time_ci_low_us = low;
    row.time_ci_high_us = high;
    return row;
  };
  ResultRow untimed = okRow("d", 6.0);
  untimed.clearTiming();
  const auto old_set = setOf({timed("a", 5.0, 4.8, 5.2), timed("b", 5.0, 4.8, 5.2),
                              timed("c", 5.0, 4.9, 5.1), untimed});
  // a: both inside; b: the new median 5.3 is outside the old [4.8, 5.2]; c: neither median is
  // inside the other's interval; d: untimed, not counted.
  const auto new_set = setOf({timed("a", 5.1, 4.9, 5.3), timed("b", 5.3, 4.7, 5.5),
                              timed("c", 5.2, 5.15, 5.4), untimed});
  const auto comparison = compareResults(old_set, new_set, {});
  EXPECT_EQ(comparison.rows_with_intervals, 3u);
  EXPECT_EQ(comparison.rows_with_intervals_agreeing, 1u);
  EXPECT_FALSE(comparison.hasRegression());  // informational only
  EXPECT_NE(formatComparison(comparison)
                .find("timing: 1 of 3 rows timed with a 95% interval on both sides (33.3%) have "
                      "each median inside the other's interval"),
            std::string::npos);
  // b alone is one-sided: its old median 5.0 lies in the new [4.7, 5.5], its new median not in
  // the old interval, so it does not agree.
  const auto one_sided = compareResults(setOf({timed("b", 5.0, 4.8, 5.2)}),
                                        setOf({timed("b", 5.3, 4.7, 5.5)}), {});
  EXPECT_EQ(one_sided.rows_with_intervals_agreeing, 0u);
}

TEST(Compare, ChangeWithinToleranceIsNotARegressionBeyondItIs) {
  const auto old_set = setOf({okRow("a", 6.0)});
  // 6·(1 + 5e-7): relative change 5e-7 < 1e-6.
  EXPECT_FALSE(compareResults(old_set, setOf({okRow("a", 6.0 * (1 + 5e-7))}), {}).hasRegression());
  // 6·(1 + 2e-6): relative change 2e-6 > 1e-6.
  const auto beyond = compareResults(old_set, setOf({okRow("a", 6.0 * (1 + 2e-6))}), {});
  ASSERT_EQ(beyond.changes.size(), 1u);
  EXPECT_EQ(beyond.changes[0].what, "length");
  EXPECT_TRUE(beyond.hasRegression());
  // A looser tolerance accepts it.
  CompareOptions loose;
  loose.tolerance = 1e-5;
  EXPECT_FALSE(
      compareResults(old_set, setOf({okRow("a", 6.0 * (1 + 2e-6))}), loose).hasRegression());
}

TEST(Compare, RoundOffAroundZeroAndEqualNanAreNotChanges) {
  auto old_row = okRow("a", 6.0);
  auto new_row = old_row;
  new_row.metrics->e3 = 1e-15;  // was 0: below the absolute floor
  old_row.metrics->bending_energy = new_row.metrics->bending_energy = kNaN;
  EXPECT_TRUE(compareResults(setOf({old_row}), setOf({new_row}), {}).changes.empty());
  new_row.metrics->e1.reset();  // a metric that disappears is a change
  const auto comparison = compareResults(setOf({old_row}), setOf({new_row}), {});
  ASSERT_EQ(comparison.changes.size(), 1u);
  EXPECT_EQ(comparison.changes[0].what, "e1");
  EXPECT_TRUE(comparison.hasRegression());
}

// The absolute floor is 1e−12 and no more: a metric that moves off zero by 1e−9 (say e3 of a
// path that stopped being straight) is a change; one that moves by 1e−13 is round-off.
TEST(Compare, AChangeAboveTheAbsoluteFloorNearZeroIsARegression) {
  EXPECT_DOUBLE_EQ(kAbsoluteFloor, 1e-12);
  auto old_row = okRow("a", 6.0);
  old_row.metrics->e3 = 0.0;
  for (const double moved : {1e-9, 1e-11, 5e-12}) {
    auto new_row = old_row;
    new_row.metrics->e3 = moved;
    const auto comparison = compareResults(setOf({old_row}), setOf({new_row}), {});
    ASSERT_EQ(comparison.changes.size(), 1u) << moved;
    EXPECT_EQ(comparison.changes[0].what, "e3");
    EXPECT_TRUE(comparison.hasRegression()) << moved;
    EXPECT_TRUE(relativeChange(0.0, moved, 1e-6).has_value()) << moved;
  }
  EXPECT_FALSE(relativeChange(0.0, 1e-13, 1e-6).has_value());
}

TEST(Compare, AMetricThatBecomesNanOrStopsBeingNanIsARegression) {
  const auto number = okRow("a", 6.0);
  auto nan = number;
  nan.metrics->max_curvature = kNaN;
  for (const auto& [from, to] : {std::pair{number, nan}, std::pair{nan, number}}) {
    const auto comparison = compareResults(setOf({from}), setOf({to}), {});
    ASSERT_EQ(comparison.changes.size(), 1u);
    EXPECT_EQ(comparison.changes[0].what, "max_curvature");
    EXPECT_TRUE(comparison.changes[0].regression);
    EXPECT_NE(comparison.changes[0].detail.find("non-finite"), std::string::npos);
  }
  // Directly on the rule, both ways and against ±inf.
  EXPECT_TRUE(relativeChange(1.0, kNaN, 1e-6).has_value());
  EXPECT_TRUE(relativeChange(kNaN, 1.0, 1e-6).has_value());
  EXPECT_TRUE(relativeChange(HUGE_VAL, 1.0, 1e-6).has_value());
  EXPECT_FALSE(relativeChange(kNaN, kNaN, 1e-6).has_value());
  EXPECT_FALSE(relativeChange(HUGE_VAL, HUGE_VAL, 1e-6).has_value());
}

TEST(Compare, StatusMissingAndNewRows) {
  auto failed = okRow("a", 6.0);
  failed.status = "not_converged";
  failed.message = "stopped";
  failed.metrics.reset();
  const auto worse = compareResults(setOf({okRow("a", 6.0)}), setOf({failed}), {});
  ASSERT_EQ(worse.changes.size(), 1u);
  EXPECT_EQ(worse.changes[0].what, "status");
  EXPECT_TRUE(worse.hasRegression());
  const auto better = compareResults(setOf({failed}), setOf({okRow("a", 6.0)}), {});
  ASSERT_EQ(better.changes.size(), 1u);
  EXPECT_FALSE(better.hasRegression());

  const auto missing = compareResults(setOf({okRow("a", 6.0), okRow("b", 7.0)}),
                                      setOf({okRow("a", 6.0), okRow("c", 7.0)}), {});
  ASSERT_EQ(missing.changes.size(), 2u);
  EXPECT_EQ(missing.changes[0].scenario, "b");
  EXPECT_TRUE(missing.changes[0].regression);
  EXPECT_EQ(missing.changes[1].scenario, "c");
  EXPECT_FALSE(missing.changes[1].regression);
}

TEST(Compare, AllColumnsComparesEveryColumnButTimingAndSkipsColumnsAFileLacks) {
  auto old_row = okRow("a", 6.0);
  old_row.metrics->min_speed = 2.0;
  old_row.summary.iterations = 7;
  old_row.message = "converged after 7 iterations, residual 1.5e-09";
  auto new_row = old_row;
  new_row.metrics->min_speed = 2.5;  // not one of the 6 default metrics
  new_row.summary.iterations = 8;    // a solver count
  new_row.tags = "extra";            // text
  new_row.time_median_us = 50.0;     // timing: never without a time tolerance
  new_row.repetitions = 3;
  EXPECT_TRUE(compareResults(setOf({old_row}), setOf({new_row}), {}).changes.empty());
  CompareOptions all;
  all.all_columns = true;
  const auto comparison = compareResults(setOf({old_row}), setOf({new_row}), all);
  std::vector<std::string> what;
  for (const auto& change : comparison.changes) what.push_back(change.what);
  EXPECT_EQ(what, (std::vector<std::string>{"iterations", "min_speed", "tags"}));
  EXPECT_TRUE(comparison.hasRegression());

  // A column that OLD's file did not have is not compared.
  ResultSet old_set = setOf({old_row});
  old_set.missing_columns = {"min_speed", "iterations", "tags"};
  EXPECT_TRUE(compareResults(old_set, setOf({new_row}), all).changes.empty());

  // Failed rows are compared too (their message), and numbers in text within the tolerance.
  auto old_failed = testing::failedRow("b", "exact-bending", "", "not_converged",
                                       "no minimizer: control points beyond 1000.25 scales");
  auto new_failed = old_failed;
  new_failed.message = "no minimizer: control points beyond 1000.2500001 scales";
  EXPECT_TRUE(compareResults(setOf({old_failed}), setOf({new_failed}), all).changes.empty());
  new_failed.message = "no minimizer: control points beyond 1001 scales";
  EXPECT_EQ(compareResults(setOf({old_failed}), setOf({new_failed}), all).changes.size(), 1u);
}

TEST(Compare, NumbersInsideTextAreComparedAsNumbers) {
  EXPECT_TRUE(sameTextWithinTolerance("a 1.5 b", "a 1.5000001 b", 1e-6));
  EXPECT_FALSE(sameTextWithinTolerance("a 1.5 b", "a 1.5001 b", 1e-6));
  EXPECT_FALSE(sameTextWithinTolerance("a 1.5 b", "a 1.5 c", 1e-6));
  EXPECT_FALSE(sameTextWithinTolerance("table1", "table2", 1e-6));
  EXPECT_TRUE(sameTextWithinTolerance("x=-2e-3;", "x=-0.002;", 1e-6));
  EXPECT_FALSE(sameTextWithinTolerance("6.303", "—", 1e-6));
  // A hyphen inside a name is not a minus sign: "s5-0001" is "s", 5, "-", 1.
  EXPECT_TRUE(sameTextWithinTolerance("random-2d-s5-0001", "random-2d-s5-0001", 0.0));
  // Four printed digits: 6.3025 and 6.3035 (within 1e-6 of values that round either way) may
  // print one unit apart in the last digit, never two.
  EXPECT_TRUE(
      sameTextWithinTolerance("| 6.303 |", "| 6.302 |", 1e-6, NumberText::kFourSignificantDigits));
  EXPECT_FALSE(
      sameTextWithinTolerance("| 6.303 |", "| 6.301 |", 1e-6, NumberText::kFourSignificantDigits));
  EXPECT_FALSE(sameTextWithinTolerance("| 6.303 |", "| 6.302 |", 1e-6));
  EXPECT_TRUE(
      sameTextWithinTolerance("1.2e+05", "1.201e+05", 1e-6, NumberText::kFourSignificantDigits));
}

TEST(Compare, TimingOnlyWithATimeTolerance) {
  auto slow = okRow("a", 6.0);
  slow.time_median_us = 10.0;  // twice as slow
  EXPECT_TRUE(compareResults(setOf({okRow("a", 6.0)}), setOf({slow}), {}).changes.empty());
  CompareOptions timed;
  timed.time_tolerance = 0.5;
  const auto comparison = compareResults(setOf({okRow("a", 6.0)}), setOf({slow}), timed);
  ASSERT_EQ(comparison.changes.size(), 1u);
  EXPECT_EQ(comparison.changes[0].what, "time_median_us");
  EXPECT_TRUE(comparison.hasRegression());
  // Faster is listed, not a regression.
  const auto faster = compareResults(setOf({slow}), setOf({okRow("a", 6.0)}), timed);
  ASSERT_EQ(faster.changes.size(), 1u);
  EXPECT_FALSE(faster.hasRegression());
  timed.time_tolerance = 1.5;  // allows up to 2.5×
  EXPECT_TRUE(compareResults(setOf({okRow("a", 6.0)}), setOf({slow}), timed).changes.empty());
}

// report.md and a table CSV of a timed run (OLD) and of the same run without timing (NEW).
void writeReportPair(const std::filesystem::path& dir, const std::string& new_length) {
  const std::string md_old =
      "# smoothbench report\n\n## Run\n\n| field | value |\n|---|---|\n| date (UTC) | 2025 |\n\n"
      "## Tables 1–4 of the paper, mirrored\n\n"
      "| Method | solver | length (m) | time (µs, median) | status |\n"
      "|---|---|---:|---:|---|\n"
      "| Exact | exact-bending | 6.275 | 651 | ok |\n\n"
      "- composite (w1=1;w2=0) is 1161× faster than exact-bending (defaults), median times "
      "0.5 µs vs 651 µs, same run.\n\n"
      "CSV: [table1.csv](table1.csv)\n";
  const std::string md_new =
      "# smoothbench report\n\n## Run\n\n| field | value |\n|---|---|\n| date (UTC) | 2026 |\n\n"
      "## Tables 1–4 of the paper, mirrored\n\n"
      "| Method | solver | length (m) | time (µs, median) | status |\n"
      "|---|---|---:|---:|---|\n"
      "| Exact | exact-bending | " +
      new_length +
      " | — | ok |\n\n"
      "CSV: [table1.csv](table1.csv)\n";
  ASSERT_TRUE(writeFileAtomically(dir / "old" / "report.md", md_old).ok());
  ASSERT_TRUE(writeFileAtomically(dir / "new" / "report.md", md_new).ok());
  ASSERT_TRUE(writeFileAtomically(dir / "old" / "table1.csv",
                                  "row,length,time_median_us,paper_time_s\nExact,6.2751,651,0.95\n")
                  .ok());
  ASSERT_TRUE(writeFileAtomically(dir / "new" / "table1.csv",
                                  "row,length,time_median_us,paper_time_s\nExact,6.2751,,0.95\n")
                  .ok());
}

TEST(CompareReports, TimingAndTheRunHeaderAreLeftOutEverythingElseCounts) {
  const testing::ScopedTempDir temp("compare-reports");
  writeReportPair(temp.path(), "6.275");
  auto same = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(same.ok()) << same.error();
  EXPECT_TRUE(same->empty()) << same->front().what << ": " << same->front().old_value << " / "
                             << same->front().new_value;

  writeReportPair(temp.path(), "6.281");
  auto changed = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(changed.ok()) << changed.error();
  ASSERT_EQ(changed->size(), 1u);
  EXPECT_EQ((*changed)[0].what, "report.md line 13");
  EXPECT_TRUE((*changed)[0].regression);

  // A table CSV cell that changed, and a CSV file that NEW lacks.
  writeReportPair(temp.path(), "6.275");
  ASSERT_TRUE(writeFileAtomically(temp / "new" / "table1.csv",
                                  "row,length,time_median_us,paper_time_s\nExact,6.3,,0.95\n")
                  .ok());
  ASSERT_TRUE(writeFileAtomically(temp / "old" / "paired.csv", "a\n1\n").ok());
  auto csv = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(csv.ok()) << csv.error();
  ASSERT_EQ(csv->size(), 2u);
  EXPECT_EQ((*csv)[0].what, "paired.csv");
  EXPECT_EQ((*csv)[0].detail, "missing in NEW");
  EXPECT_EQ((*csv)[1].what, "table1.csv row 1 length");
  EXPECT_FALSE(compareReports(temp / "absent", temp / "new", 1e-6).ok());
}

// Planning time is timing too: a planning_time_us column and the RRT* sentence's time are left
// out, the polyline's vertex count is not.
TEST(CompareReports, PlanningTimeIsTimingButTheVertexCountIsNot) {
  const testing::ScopedTempDir temp("compare-planning");
  const auto write = [&](const std::string& side, const std::string& time, int vertices) {
    const std::string md =
        "# smoothbench report\n\n## Section 6\n\nRRT* polyline: " + std::to_string(vertices) +
        " vertices, planning time " + time +
        " µs.\n\n"
        "| Method | length (m) | planning_time_us | planning time (µs) |\n|---|---:|---:|---:|\n"
        "| Proposed | 21.12 | " +
        time + " | " + time + " |\n";
    ASSERT_TRUE(writeFileAtomically(temp / side / "report.md", md).ok());
  };
  write("old", "5.55e+04", 20);
  write("new", "6.705e+04", 20);
  auto same = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(same.ok()) << same.error();
  EXPECT_TRUE(same->empty()) << same->front().what << ": " << same->front().old_value;
  write("new", "6.705e+04", 21);
  auto changed = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(changed.ok()) << changed.error();
  EXPECT_EQ(changed->size(), 1u);
}

// Verdicts on solve times: a "### ... (timing)" subsection (present only in a timed run) is left
// out up to the next heading or section anchor, and CSV rows flagged depends_on_timing = yes are
// dropped from both files before rows are matched; everything around them still counts.
TEST(CompareReports, TimingSubsectionsAndTimingRowsAreLeftOut) {
  const testing::ScopedTempDir temp("compare-verdicts");
  const auto write = [&](const std::string& side, bool timed, const std::string& length_rank) {
    std::string md = "# smoothbench report\n\n## Paired tests\n\n### length (m)\n\n| a | 1.5 |\n\n";
    if (timed) md += "### time median (µs) (timing)\n\n| a | 3.25 |\n| b | 4 |\n\n";
    md += "<a id=\"trials\"></a>\n\n## Trials\n\nrows: 2\n";
    ASSERT_TRUE(writeFileAtomically(temp / side / "report.md", md).ok());
    std::string csv = "scenario,metric,rank,depends_on_timing\ns,length," + length_rank + ",no\n";
    if (timed) csv += "s,time_median_us,1,yes\ns,time_median_us,2,yes\n";
    csv += "t,max_curvature,1,no\n";
    ASSERT_TRUE(writeFileAtomically(temp / side / "ranks.csv", csv).ok());
  };
  write("old", true, "1");
  write("new", false, "1");
  auto same = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(same.ok()) << same.error();
  EXPECT_TRUE(same->empty()) << same->front().what << ": " << same->front().old_value;
  write("new", false, "2");
  auto changed = compareReports(temp / "old", temp / "new", 1e-6);
  ASSERT_TRUE(changed.ok()) << changed.error();
  ASSERT_EQ(changed->size(), 1u);
  EXPECT_EQ((*changed)[0].what, "ranks.csv row 1 rank");
}

TEST(Compare, CliExitsFourOnARegressionOneOnBadInputAndZeroOtherwise) {
  const testing::ScopedTempDir temp("compare-cli");
  const auto& dir = temp.path();
  ASSERT_TRUE(writeResultFiles(dir / "old", setOf({okRow("a", 6.0)})).ok());
  ASSERT_TRUE(writeResultFiles(dir / "same", setOf({okRow("a", 6.0)})).ok());
  ASSERT_TRUE(writeResultFiles(dir / "worse", setOf({okRow("a", 6.5)})).ok());
  const std::string cli = SMOOTHBENCH_CLI;
  const auto run = [&](const std::string& arguments) {
    const int status = std::system(
        (cli + " compare " + arguments + " > " + (dir / "out.txt").string() + " 2>&1").c_str());
    return WEXITSTATUS(status);
  };
  const std::string old_dir = (dir / "old").string();
  EXPECT_EQ(run(old_dir + " " + (dir / "same").string()), 0);
  EXPECT_EQ(run(old_dir + " " + (dir / "worse").string()), 4);
  EXPECT_EQ(run(old_dir + " " + (dir / "worse").string() + " --tolerance 0.1"), 0);
  EXPECT_EQ(run(old_dir + " " + (dir / "absent").string()), 1);
  EXPECT_EQ(run(old_dir + " " + (dir / "same").string() + " --report"), 1);  // no report.md
  writeReportPair(dir, "6.275");
  ASSERT_TRUE(writeResultFiles(dir / "new", setOf({okRow("a", 6.0)})).ok());
  EXPECT_EQ(run(old_dir + " " + (dir / "new").string() + " --all-columns --report"), 0);
  writeReportPair(dir, "6.29");
  EXPECT_EQ(run(old_dir + " " + (dir / "new").string() + " --all-columns --report"), 4);
}

}  // namespace
}  // namespace smoothbench
