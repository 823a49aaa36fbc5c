// Ranks (mean ranks for ties), the win matrix and the rows a verdict compares (derived rows left
// out), on small hand-made result sets.
#include "bench/verdicts/ranking.hpp"

#include <gtest/gtest.h>

#include "support/table_parsing.hpp"
#include "support/verdict_rows.hpp"

namespace smoothbench {
namespace {

using testing::collidingRow;
using testing::kinkedRow;
using testing::verdictRow;

TEST(Ranking, TiesShareTheMeanOfTheirPositions) {
  EXPECT_EQ(rankValues({4, 2, 1, 2}), (std::vector<double>{4, 2.5, 1, 2.5}));
  EXPECT_EQ(rankValues({3, 3, 3}), (std::vector<double>{2, 2, 2}));
  // Equal within a relative 1e-6: tied.
  EXPECT_EQ(rankValues({1.0, 1.0 + 1e-9, 0.5}), (std::vector<double>{2.5, 2.5, 1}));
  EXPECT_TRUE(rankValues({}).empty());
}

TEST(Ranking, OnlyFeasibleRowsThatDefineTheMetricAreRanked) {
  const std::vector<ResultRow> rows = {
      verdictRow("s1", "a", "", 10, 0.5),
      verdictRow("s1", "b", "", 9, 0.7),
      collidingRow("s1", "c", 5),
      kinkedRow("s1", "d", 9),
  };
  const ComparedRows compared = comparedRows(rows, {});
  ASSERT_EQ(compared.configurations.size(), 4u);
  const auto ranks = rankConfigurations(compared);
  std::map<std::pair<std::string, std::string>, double> by;  // (metric, solver) -> rank
  for (const auto& entry : ranks) {
    by[{entry.metric, compared.configurations[entry.configuration].solver}] = entry.rank;
  }
  EXPECT_EQ(by[(std::pair<std::string, std::string>{"length", "a"})], 3);
  EXPECT_EQ(by[(std::pair<std::string, std::string>{"length", "b"})], 1.5);
  EXPECT_EQ(by[(std::pair<std::string, std::string>{"length", "d"})], 1.5);
  EXPECT_EQ(by.count({"length", "c"}), 0u);         // colliding: not ranked
  EXPECT_EQ(by.count({"max_curvature", "d"}), 0u);  // kinked: not ranked
  EXPECT_EQ(by[(std::pair<std::string, std::string>{"max_curvature", "a"})], 1);
}

TEST(Ranking, MeanRanksAndTheWinMatrix) {
  const std::vector<ResultRow> rows = {
      verdictRow("s1", "a", "", 1, 1), verdictRow("s1", "b", "", 2, 1),
      verdictRow("s2", "a", "", 3, 1), verdictRow("s2", "b", "", 2, 1),
      verdictRow("s3", "a", "", 1, 1), collidingRow("s3", "b", 0.5),
  };
  const ComparedRows compared = comparedRows(rows, {});
  const auto means = meanRanks(rankConfigurations(compared), "length", 2);
  ASSERT_EQ(means.size(), 2u);
  EXPECT_EQ(compared.configurations[means[0].configuration].solver, "a");
  EXPECT_DOUBLE_EQ(means[0].mean_rank, 4.0 / 3.0);  // 1, 2, 1
  EXPECT_EQ(means[0].ranked, 3u);
  EXPECT_DOUBLE_EQ(means[1].mean_rank, 1.5);  // 2, 1 (not ranked on s3)
  const auto cells = winMatrix(compared);
  const auto cell = std::find_if(cells.begin(), cells.end(), [&](const WinCell& c) {
    return c.metric == "length" && compared.configurations[c.row].solver == "a";
  });
  ASSERT_NE(cell, cells.end());
  EXPECT_EQ(cell->pairs, 3u);
  EXPECT_EQ(cell->wins, 1u);
  EXPECT_EQ(cell->losses, 1u);
  EXPECT_EQ(cell->ties, 0u);  // s3: b collides, neither a win nor a tie
}

TEST(ComparedRows, DerivedRowsAndSeriesAreLeftOutAndTrialsAreInstances) {
  const auto tables = testing::parseOk(R"({
    "id": "t", "title": "T", "kind": "sweep", "scenarios": ["s"], "columns": ["length"],
    "rows": [
      {"label": "P", "solver": "composite", "params": {"w1": 1, "w2": 0}},
      {"label": "D", "solver": "dubins",
       "params": {"radius": {"from_row": "P", "metric": "max_curvature",
                             "transform": "reciprocal"}}},
      {"label": "K", "solver": "bounded-curvature", "params": {"kappa_max": 2}, "series": "f"}
    ]})");
  const std::set<std::string> derived = derivedSettingLabels({tables});
  EXPECT_EQ(derived, (std::set<std::string>{"t:D", "t:K"}));
  std::vector<ResultRow> rows = {verdictRow("s", "composite", "w1=1;w2=0", 1, 1),
                                 verdictRow("s", "dubins", "radius=1", 1, 1),
                                 verdictRow("s", "bounded-curvature", "kappa_max=2", 1, 1)};
  rows[1].setting = "t:D";
  rows[2].setting = "t:K";
  ResultRow trial0 = verdictRow("p", "composite", "w1=1;w2=0", 2, 1);
  trial0.trial = 0;
  ResultRow trial1 = trial0;
  trial1.trial = 1;
  rows.push_back(trial0);
  rows.push_back(trial1);
  const ComparedRows compared = comparedRows(rows, derived);
  EXPECT_EQ(compared.derived_rows_left_out, 2u);
  EXPECT_EQ(compared.configurations.size(), 1u);
  ASSERT_EQ(compared.instances.size(), 3u);
  EXPECT_EQ(instanceLabel(compared.instances[0]), "p trial 0");
  EXPECT_EQ(instanceLabel(compared.instances[1]), "p trial 1");
  EXPECT_EQ(instanceLabel(compared.instances[2]), "s");
}

}  // namespace
}  // namespace smoothbench
