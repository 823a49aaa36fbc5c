// The README's GNU parallel recipe ("Sharding a run over machines"), run as written with two
// shards on a tiny corpus (three scenarios, one planned in 8 trials, so a scenario's trials fall
// in different shards), without timing:
//
//   parallel smoothbench run --shard {}/2 --out shards/{} ::: 1 2
//   smoothbench merge --out merged shards/1 shards/2
//
// The merge must equal the unsharded run: `smoothbench compare` finds no change, and every
// column of every row, in order, and the rest of its results.json line (paths) are the same,
// timing columns aside (planning_time_us is wall clock even without --repetitions). Skipped when
// GNU parallel is not installed (Debian package parallel; bash .ci/install-deps installs it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"
#include "support/cli_fixture.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

class ShardParallelTest : public testing::CliFixture {
 protected:
  ShardParallelTest() : CliFixture("shard-parallel") {}

  // Exit code of `sh -c script` in the test's directory; output to sh.txt.
  int shell(const std::string& script) {
    const fs::path file = temp_.write("script.sh", script);
    const std::string command = "cd '" + temp_.path().string() + "' && /bin/sh " + file.string() +
                                " < /dev/null > sh.txt 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
  }
  std::string shellOutput() { return readWholeFile(temp_ / "sh.txt").value(); }
};

// A row's results.json line with its timing fields cleared.
std::string withoutTimings(ResultRow row) {
  row.time_median_us = row.time_min_us = row.time_max_us = row.planning_time_us = std::nullopt;
  row.repetitions = 0;
  return formatResultRowJson(row);
}

bool haveGnuParallel() {
  return std::system("parallel --version 2>/dev/null | grep -q 'GNU parallel'") == 0;
}

TEST_F(ShardParallelTest, ReadmeRecipeOnTwoShardsEqualsTheUnshardedRun) {
  if (!haveGnuParallel()) {
    GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel; bash "
                    ".ci/install-deps installs it)";
  }
  const std::string data = std::string(SMOOTHBENCH_SOURCE_DIR) + "/data/scenarios/";
  // The corpus and solvers of every run; no timing, no report, no tables: a few seconds.
  const std::string options = "--corpus " + data + "rrt-trials-2d.json --corpus " + data +
                              "paper-ex4.json --corpus " + data +
                              "ex-control-points-2d-deg5.json --solvers composite,cubic-spline "
                              "--no-tables --no-report --repetitions 0 --progress never";
  const std::string cli = SMOOTHBENCH_CLI;
  const std::string script =
      "set -e\n"
      // The README's two lines, with 2 shards and the options above.
      "parallel " +
      cli + " run " + options + " --shard {}/2 --out shards/{} ::: 1 2\n" + cli +
      " merge --no-report --out merged shards/1 shards/2\n" +
      // The same run unsharded.
      cli + " run " + options + " --out whole\n" +
      // No status or metric change, no row missing or new.
      cli + " compare whole merged\n";
  ASSERT_EQ(shell(script), 0) << shellOutput();

  const auto whole = readResultSet(temp_ / "whole");
  const auto merged = readResultSet(temp_ / "merged");
  const auto shard1 = readResultSet(temp_ / "shards" / "1");
  const auto shard2 = readResultSet(temp_ / "shards" / "2");
  ASSERT_TRUE(whole.ok() && merged.ok() && shard1.ok() && shard2.ok()) << shellOutput();
  EXPECT_EQ(shard1->header.shard, "1/2");
  EXPECT_EQ(shard2->header.shard, "2/2");
  // Both shards did work, and they split the planned scenario's trials.
  EXPECT_GT(shard1->rows.size(), 0u);
  EXPECT_GT(shard2->rows.size(), 0u);
  EXPECT_EQ(shard1->rows.size() + shard2->rows.size(), whole->rows.size());
  const auto has_trials = [](const ResultSet& set) {
    for (const auto& row : set.rows) {
      if (row.scenario == "rrt-trials-2d") return true;
    }
    return false;
  };
  EXPECT_TRUE(has_trials(*shard1) && has_trials(*shard2));

  EXPECT_EQ(merged->header.corpus_version, whole->header.corpus_version);
  EXPECT_EQ(merged->header.shard, "");
  ASSERT_EQ(merged->rows.size(), whole->rows.size());
  for (std::size_t i = 0; i < whole->rows.size(); ++i) {
    for (const auto& column : resultColumns()) {
      if (column.source == ColumnSource::kTiming) continue;
      EXPECT_EQ(cellText(column.get(merged->rows[i])), cellText(column.get(whole->rows[i])))
          << "row " << i << " (" << whole->rows[i].scenario << ", " << whole->rows[i].solver
          << "), column " << column.name;
    }
    // The rest of results.json's row (paths, diagnostics, obstacles), timings cleared.
    EXPECT_EQ(withoutTimings(merged->rows[i]), withoutTimings(whole->rows[i])) << "row " << i;
  }
}

}  // namespace
}  // namespace smoothbench
