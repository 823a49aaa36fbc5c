// The run/merge/generate/list/solve commands end to end through the smoothbench binary: a
// generated corpus run whole and in two shards; the merge equals the whole run (compare with zero
// tolerance finds no change, and the CSV rows are identical); a bad corpus file is named and
// skipped with a non-zero exit after the results are written; `list` and `run` take the same files
// of a nested corpus; `solve` and `run` measure the same answer alike; a run with --jobs 2 and
// timing (the ThreadSanitizer preset runs it: it must give no report).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/io/atomic_write.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

class RunCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_ = std::make_unique<testing::ScopedTempDir>("run-cli");
    dir_ = temp_->path();
  }
  void TearDown() override { temp_.reset(); }
  std::unique_ptr<testing::ScopedTempDir> temp_;

  // Exit code of `smoothbench <arguments>`; stdout and stderr go to out.txt.
  int smoothbench(const std::string& arguments) {
    const std::string command = std::string(SMOOTHBENCH_CLI) + " " + arguments + " > " +
                                (dir_ / "out.txt").string() + " 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
  }
  std::string output() { return readWholeFile(dir_ / "out.txt").value(); }

  fs::path dir_;
};

// Quick solvers only, no tables, no timing: the test checks plumbing, not solvers.
const std::string kRunOptions =
    " --solvers composite,dubins,ph-quintic --no-tables --no-report --repetitions 0";

TEST_F(RunCliTest, ShardedRunMergedEqualsTheWholeRun) {
  const std::string corpus = (dir_ / "corpus").string();
  ASSERT_EQ(smoothbench("generate --family random-2d --count 5 --seed 3 --out " + corpus), 0)
      << output();
  ASSERT_EQ(smoothbench("generate --family random-3d --count 2 --seed 3 --out " + corpus), 0)
      << output();
  ASSERT_EQ(smoothbench("run --corpus " + corpus + kRunOptions + " --jobs 2 --out " +
                        (dir_ / "whole").string()),
            0)
      << output();
  for (const char* k : {"1", "2"}) {
    ASSERT_EQ(smoothbench("run --corpus " + corpus + kRunOptions + " --shard " + k + "/2 --out " +
                          (dir_ / ("shard" + std::string(k))).string()),
              0)
        << output();
  }
  ASSERT_EQ(smoothbench("merge --no-report --out " + (dir_ / "merged").string() + " " +
                        (dir_ / "shard2").string() + " " + (dir_ / "shard1").string()),
            0)
      << output();
  EXPECT_EQ(smoothbench("compare --tolerance 0 " + (dir_ / "whole").string() + " " +
                        (dir_ / "merged").string()),
            0)
      << output();
  const auto whole = readResultSet(dir_ / "whole");
  const auto merged = readResultSet(dir_ / "merged");
  ASSERT_TRUE(whole.ok() && merged.ok());
  EXPECT_EQ(whole->rows.size(), 7u * (4u + 1u + 1u));  // 4 weight settings + dubins + ph-quintic
  EXPECT_EQ(formatResultsCsv(merged->rows), formatResultsCsv(whole->rows));
  EXPECT_EQ(merged->header.corpus_version, whole->header.corpus_version);
  const auto shard = readResultSet(dir_ / "shard1");
  ASSERT_TRUE(shard.ok());
  EXPECT_EQ(shard->header.shard, "1/2");
  EXPECT_NE(whole->header.git_revision, "");
  EXPECT_NE(whole->header.cpu, "");
  EXPECT_NE(whole->header.command_line.find("run --corpus"), std::string::npos);

  // Merging shards of different corpora is refused.
  ASSERT_EQ(smoothbench("generate --family random-2d --count 1 --seed 4 --out " + corpus), 0);
  ASSERT_EQ(smoothbench("run --corpus " + corpus + kRunOptions + " --shard 2/2 --out " +
                        (dir_ / "shard2b").string()),
            0);
  EXPECT_EQ(smoothbench("merge --no-report --out " + (dir_ / "bad").string() + " " +
                        (dir_ / "shard1").string() + " " + (dir_ / "shard2b").string()),
            1);
  EXPECT_NE(output().find("corpus_version"), std::string::npos) << output();
}

TEST_F(RunCliTest, BadCorpusFileIsNamedSkippedAndMakesTheExitNonZero) {
  const std::string corpus = (dir_ / "corpus").string();
  ASSERT_EQ(smoothbench("generate --family random-2d --count 2 --seed 1 --out " + corpus), 0);
  ASSERT_TRUE(writeFileAtomically(dir_ / "corpus" / "zz-broken.json", "{\"name\": ").ok());
  EXPECT_EQ(
      smoothbench("run --corpus " + corpus + kRunOptions + " --out " + (dir_ / "out").string()), 1);
  EXPECT_NE(output().find("zz-broken.json"), std::string::npos) << output();
  const auto results = readResultSet(dir_ / "out");
  ASSERT_TRUE(results.ok()) << results.error();
  EXPECT_EQ(results->rows.size(), 2u * 6u);  // the good scenarios ran
}

TEST_F(RunCliTest, BadArgumentsAreOneLineErrors) {
  EXPECT_EQ(smoothbench("run --shard 3/2 --out " + (dir_ / "x").string()), 1);
  EXPECT_NE(output().find("--shard '3/2'"), std::string::npos) << output();
  EXPECT_EQ(smoothbench("run --solvers nope --no-tables --out " + (dir_ / "x").string()), 1);
  EXPECT_NE(output().find("'nope'"), std::string::npos) << output();
  EXPECT_EQ(
      smoothbench("generate --family spiral --count 1 --seed 1 --out " + (dir_ / "g").string()), 1);
  EXPECT_NE(output().find("random-2d, random-3d"), std::string::npos) << output();
  EXPECT_FALSE(fs::exists(dir_ / "x" / "results.csv"));
}

TEST_F(RunCliTest, TheReferenceIsOneOfTheRunsSolversAndRecorded) {
  const std::string corpus = (dir_ / "corpus").string();
  ASSERT_EQ(smoothbench("generate --family random-2d --count 2 --seed 5 --out " + corpus), 0);
  // Not among --solvers: refused before anything runs, naming the flag, the value and the rule.
  EXPECT_EQ(smoothbench("run --corpus " + corpus + kRunOptions +
                        " --reference exact-length --out " + (dir_ / "x").string()),
            1);
  EXPECT_NE(output().find("--reference 'exact-length': must be one of the run's solvers "
                          "(composite, dubins, ph-quintic)"),
            std::string::npos)
      << output();
  EXPECT_FALSE(fs::exists(dir_ / "x" / "results.csv"));
  // Default: the first of --solvers, recorded in results.json; `report --reference` overrides.
  const std::string out = (dir_ / "run").string();
  ASSERT_EQ(smoothbench("run --corpus " + corpus +
                        " --solvers dubins,composite --no-tables --repetitions 0 --out " + out),
            0)
      << output();
  const auto results = readResultSet(out);
  ASSERT_TRUE(results.ok()) << results.error();
  EXPECT_EQ(results->header.reference, "dubins");
  EXPECT_NE(readWholeFile(fs::path(out) / "report.md").value().find("Reference: **dubins**"),
            std::string::npos);
  EXPECT_EQ(smoothbench("report --in " + out + " --reference composite --figures none"), 0)
      << output();
  const std::string paired = readWholeFile(fs::path(out) / "paired.csv").value();
  EXPECT_NE(paired.find(",composite,dubins,"), std::string::npos) << paired;
  EXPECT_EQ(paired.find(",dubins,composite,"), std::string::npos) << paired;
  EXPECT_EQ(smoothbench("report --in " + out + " --reference nope"), 1);
  EXPECT_NE(output().find("--reference 'nope': must be one of the results' solvers (composite, "
                          "dubins)"),
            std::string::npos)
      << output();
}

TEST_F(RunCliTest, ListAndRunTakeTheSameFilesOfANestedCorpus) {
  const std::string corpus = (dir_ / "corpus").string();
  ASSERT_EQ(smoothbench("generate --family random-2d --count 2 --seed 7 --out " + corpus), 0);
  ASSERT_EQ(smoothbench("generate --family random-3d --count 1 --seed 7 --out " + corpus +
                        "/nested/deeper"),
            0);
  ASSERT_EQ(smoothbench("list --format json --corpus " + corpus), 0) << output();
  const auto listing = nlohmann::json::parse(output());
  std::vector<std::string> listed;
  for (const auto& entry : listing["scenarios"]) listed.push_back(entry["name"]);
  std::sort(listed.begin(), listed.end());
  ASSERT_EQ(
      smoothbench("run --corpus " + corpus + kRunOptions + " --out " + (dir_ / "out").string()), 0)
      << output();
  const auto results = readResultSet(dir_ / "out");
  ASSERT_TRUE(results.ok()) << results.error();
  std::vector<std::string> run;
  for (const auto& row : results->rows) {
    if (run.empty() || run.back() != row.scenario) run.push_back(row.scenario);
  }
  EXPECT_EQ(listed, run);
  EXPECT_EQ(listed, (std::vector<std::string>{"random-2d-s7-0000", "random-2d-s7-0001",
                                              "random-3d-s7-0000"}));
  EXPECT_EQ(listing["scenarios"][0]["file"], "nested/deeper/random-3d-s7-0000.json");
}

TEST_F(RunCliTest, SolveAndRunMeasureTheSameAnswerAlike) {
  const std::string scenario =
      std::string(SMOOTHBENCH_SOURCE_DIR) + "/data/scenarios/ex-basic-2d-deg6.json";
  ASSERT_EQ(
      smoothbench("run --corpus " + scenario + kRunOptions + " --out " + (dir_ / "out").string()),
      0)
      << output();
  const auto results = readResultSet(dir_ / "out");
  ASSERT_TRUE(results.ok()) << results.error();
  int compared = 0;
  for (const auto& row : results->rows) {
    ASSERT_EQ(smoothbench("solve --scenario " + scenario + " --solver " + row.solver +
                          (row.params.empty() ? ""
                                              : " --set " +
                                                    [&] {
                                                      std::string sets = row.params;
                                                      for (std::size_t p = sets.find(';');
                                                           p != std::string::npos;
                                                           p = sets.find(';', p)) {
                                                        sets.replace(p, 1, " --set ");
                                                      }
                                                      return sets;
                                                    }())),
              row.status == "ok" ? 0 : 2)
        << output();
    const auto solved = nlohmann::json::parse(output().substr(0, output().rfind('}') + 1));
    EXPECT_EQ(solved["status"], row.status) << row.solver << " " << row.params;
    if (row.status != "ok") continue;
    for (const auto& column : resultColumns()) {
      if (column.source != ColumnSource::kMetric) continue;
      if (column.type == ColumnType::kText) {
        EXPECT_EQ(solved["metrics"][std::string(column.name)],
                  std::get<std::string>(column.get(row)))
            << column.name;
        continue;
      }
      const auto value = resultNumber(row, column.name);
      const auto& shown = solved["metrics"][std::string(column.name)];
      if (shown.is_null()) {
        EXPECT_FALSE(value.has_value()) << column.name;
      } else if (shown.is_string()) {  // "nan", "inf" or "-inf"
        ASSERT_TRUE(value.has_value()) << column.name;
        EXPECT_EQ(shown.get<std::string>(), formatNumber(*value)) << column.name;
      } else {
        EXPECT_EQ(shown.get<double>(), *value) << row.solver << " " << column.name;
      }
    }
    ++compared;
  }
  EXPECT_GE(compared, 5);  // the three composite settings, dubins, ph-quintic
}

TEST_F(RunCliTest, ParallelRunWithTimingFinishesCleanly) {
  const std::string corpus = (dir_ / "corpus").string();
  ASSERT_EQ(smoothbench("generate --family random-2d --count 3 --seed 11 --out " + corpus), 0);
  ASSERT_EQ(smoothbench("generate --family random-3d --count 1 --seed 11 --out " + corpus), 0);
  ASSERT_EQ(smoothbench("run --corpus " + corpus +
                        " --solvers composite,exact-bending,dubins,ph-quintic --no-tables "
                        "--no-report --repetitions 2 --min-time-ms 0 --jobs 2 --out " +
                        (dir_ / "out").string()),
            0)
      << output();
  EXPECT_EQ(output().find("ThreadSanitizer"), std::string::npos) << output();
  const auto results = readResultSet(dir_ / "out");
  ASSERT_TRUE(results.ok()) << results.error();
  EXPECT_EQ(results->rows.size(), 4u * (4u + 1u + 1u + 1u));
  for (const auto& row : results->rows) {
    EXPECT_EQ(row.time_median_us.has_value(), row.status == "ok") << row.scenario << row.solver;
  }
}

}  // namespace
}  // namespace smoothbench
