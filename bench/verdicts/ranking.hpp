// Ranks of every configuration across all solvers, and the win matrix (bench/verdicts/
// compared_rows.hpp for configurations and instances).
//
// Ranks: on each problem instance and metric, the configurations with a comparable value
// (feasible and defined: bench/results/feasibility.hpp) are ranked by it, smaller is better,
// 1 = best. Values equal within the tie tolerance (bench/verdicts/pair_outcome.hpp) form a group
// (sorted values, each joining the group of the previous one while within tolerance of that
// group's first value) and share the mean of the group's positions: 1, 2.5, 2.5, 4. A
// configuration that is not feasible, or does not define the metric, is not ranked there.
//
// Win matrix: for each metric and ordered pair (row configuration A, column configuration B),
// over the instances where both have a row (`pairs`): wins, losses and ties of A against B as
// comparePair gives them (A the reference); pairs − wins − losses − ties are the instances with
// a failure, not_applicable or not_comparable outcome.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bench/verdicts/compared_rows.hpp"

namespace smoothbench {

/// The metrics every verdict is given for, in report order.
inline constexpr std::string_view kVerdictMetrics[] = {"length", "max_curvature", "bending_energy",
                                                       "time_median_us"};

struct RankEntry {
  std::size_t instance = 0;  // index into ComparedRows::instances
  std::string metric;
  std::size_t configuration = 0;  // index into ComparedRows::configurations
  double rank = 0.0;
};

/// Every rank, by metric (kVerdictMetrics order), instance, then rank.
std::vector<RankEntry> rankConfigurations(const ComparedRows& compared);

/// Ranks of the values (1-based; ties share the mean rank; see above), in the input's order.
std::vector<double> rankValues(const std::vector<double>& values);

struct MeanRank {
  std::size_t configuration = 0;
  double mean_rank = 0.0;
  std::size_t ranked = 0;  // instances where it was ranked
};

/// The mean rank of each configuration that was ranked at least once on `metric`, best first.
std::vector<MeanRank> meanRanks(const std::vector<RankEntry>& ranks, std::string_view metric,
                                std::size_t configurations);

struct WinCell {
  std::string metric;
  std::size_t row = 0, column = 0;  // configurations
  std::size_t wins = 0, losses = 0, ties = 0, pairs = 0;
};

/// The win matrix's cells with pairs > 0, by metric, row, column.
std::vector<WinCell> winMatrix(const ComparedRows& compared);

}  // namespace smoothbench
