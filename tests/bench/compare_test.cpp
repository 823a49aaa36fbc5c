// Regression mode: changes beyond tolerance are regressions, changes within it are not; status,
// missing and new rows; timing only with a time tolerance; the CLI's exit code.
#include "bench/results/result_compare.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>

#include "bench/results/results_io.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

ResultRow okRow(std::string scenario, double length) {
  ResultRow row;
  row.scenario = std::move(scenario);
  row.solver = "composite";
  row.params = "w1=0;w2=1";
  row.status = "ok";
  row.length = length;
  row.max_curvature = 0.25;
  row.bending_energy = 1.5;
  row.e1 = 10.0;
  row.e2 = 20.0;
  row.e3 = 0.0;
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
  new_row.e3 = 1e-15;  // was 0: below the absolute floor
  old_row.bending_energy = new_row.bending_energy = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(compareResults(setOf({old_row}), setOf({new_row}), {}).changes.empty());
  new_row.e1.reset();  // a metric that disappears is a change
  const auto comparison = compareResults(setOf({old_row}), setOf({new_row}), {});
  ASSERT_EQ(comparison.changes.size(), 1u);
  EXPECT_EQ(comparison.changes[0].what, "e1");
  EXPECT_TRUE(comparison.hasRegression());
}

TEST(Compare, StatusMissingAndNewRows) {
  auto failed = okRow("a", 6.0);
  failed.status = "not_converged";
  failed.message = "stopped";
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

TEST(Compare, CliExitsOneOnARegressionAndZeroOtherwise) {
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
  EXPECT_EQ(run((dir / "old").string() + " " + (dir / "same").string()), 0);
  EXPECT_EQ(run((dir / "old").string() + " " + (dir / "worse").string()), 1);
  EXPECT_EQ(run((dir / "old").string() + " " + (dir / "worse").string() + " --tolerance 0.1"), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smoothbench
