// Paired tests of each baseline configuration against each reference configuration, per metric
// (paired_tests.csv): over the problem instances where both rows are feasible and define the
// metric (bench/results/feasibility.hpp),
//   n             the number of such instances;
//   median_ratio  the median of baseline / reference (mean of the two middle values for an even
//                 n); a ratio is 1 when the two values tie (bench/verdicts/pair_outcome.hpp),
//                 +inf when the reference value is 0 and the baseline's is not;
//   ci_low/high   the 95 % order-statistic confidence interval of that median
//                 (bench/verdicts/signed_rank.hpp; empty below n = 6);
//   wilcoxon_p    the two-sided Wilcoxon signed-rank p-value of the differences baseline −
//                 reference, tied pairs counting as zero differences (dropped); empty when
//                 every pair ties.
// Rows of the table: every (reference configuration, baseline configuration, metric) with
// n ≥ 1; the reference configurations are the reference solver's, the baselines every other
// solver's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bench/io/median_interval.hpp"
#include "bench/verdicts/compared_rows.hpp"
#include "bench/verdicts/signed_rank.hpp"

namespace smoothbench {

struct PairedTest {
  std::size_t reference = 0, baseline = 0;  // configurations
  std::string metric;
  std::size_t n = 0;
  double median_ratio = 0.0;
  std::optional<MedianInterval> ci;
  SignedRankResult wilcoxon;
};

/// Every paired test of the configurations of `reference_solver` against the others.
std::vector<PairedTest> pairedTests(const ComparedRows& compared,
                                    const std::string& reference_solver);

}  // namespace smoothbench
