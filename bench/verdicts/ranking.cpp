#include "bench/verdicts/ranking.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "bench/results/feasibility.hpp"
#include "bench/verdicts/pair_outcome.hpp"

namespace smoothbench {

std::vector<double> rankValues(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size(), 0.0);
  std::size_t first = 0;
  while (first < order.size()) {
    std::size_t last = first + 1;
    while (last < order.size() && tiedValues(values[order[first]], values[order[last]])) ++last;
    // Positions first+1 .. last share their mean.
    const double mean = 0.5 * static_cast<double>(first + 1 + last);
    for (std::size_t i = first; i < last; ++i) ranks[order[i]] = mean;
    first = last;
  }
  return ranks;
}

std::vector<RankEntry> rankConfigurations(const ComparedRows& compared) {
  std::vector<RankEntry> out;
  for (const std::string_view metric : kVerdictMetrics) {
    for (std::size_t i = 0; i < compared.instances.size(); ++i) {
      std::vector<std::size_t> ranked;
      std::vector<double> values;
      for (std::size_t c = 0; c < compared.configurations.size(); ++c) {
        const ResultRow* row = compared.rows[i][c];
        if (!row) continue;
        if (const auto value = comparableValue(*row, metric)) {
          ranked.push_back(c);
          values.push_back(*value);
        }
      }
      const std::vector<double> ranks = rankValues(values);
      std::vector<RankEntry> entries;
      for (std::size_t k = 0; k < ranked.size(); ++k) {
        entries.push_back({i, std::string(metric), ranked[k], ranks[k]});
      }
      std::stable_sort(entries.begin(), entries.end(),
                       [](const RankEntry& a, const RankEntry& b) { return a.rank < b.rank; });
      out.insert(out.end(), entries.begin(), entries.end());
    }
  }
  return out;
}

std::vector<MeanRank> meanRanks(const std::vector<RankEntry>& ranks, std::string_view metric,
                                std::size_t configurations) {
  std::vector<double> sum(configurations, 0.0);
  std::vector<std::size_t> count(configurations, 0);
  for (const auto& entry : ranks) {
    if (entry.metric != metric) continue;
    sum[entry.configuration] += entry.rank;
    ++count[entry.configuration];
  }
  std::vector<MeanRank> out;
  for (std::size_t c = 0; c < configurations; ++c) {
    if (count[c] > 0) out.push_back({c, sum[c] / static_cast<double>(count[c]), count[c]});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const MeanRank& a, const MeanRank& b) { return a.mean_rank < b.mean_rank; });
  return out;
}

std::vector<WinCell> winMatrix(const ComparedRows& compared) {
  std::vector<WinCell> out;
  const std::size_t count = compared.configurations.size();
  for (const std::string_view metric : kVerdictMetrics) {
    for (std::size_t a = 0; a < count; ++a) {
      for (std::size_t b = 0; b < count; ++b) {
        if (a == b) continue;
        WinCell cell{std::string(metric), a, b};
        for (const auto& slots : compared.rows) {
          if (!slots[a] || !slots[b]) continue;
          ++cell.pairs;
          switch (comparePair(*slots[a], *slots[b], metric)) {
            case PairOutcome::kWin:
              ++cell.wins;
              break;
            case PairOutcome::kLoss:
              ++cell.losses;
              break;
            case PairOutcome::kTie:
              ++cell.ties;
              break;
            default:
              break;
          }
        }
        if (cell.pairs > 0) out.push_back(std::move(cell));
      }
    }
  }
  return out;
}

}  // namespace smoothbench
