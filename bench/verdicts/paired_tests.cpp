#include "bench/verdicts/paired_tests.hpp"

#include <limits>

#include "bench/io/median.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/verdicts/pair_outcome.hpp"
#include "bench/verdicts/ranking.hpp"

namespace smoothbench {

std::vector<PairedTest> pairedTests(const ComparedRows& compared,
                                    const std::string& reference_solver) {
  std::vector<PairedTest> out;
  const std::size_t count = compared.configurations.size();
  for (std::size_t r = 0; r < count; ++r) {
    if (compared.configurations[r].solver != reference_solver) continue;
    for (std::size_t b = 0; b < count; ++b) {
      if (compared.configurations[b].solver == reference_solver) continue;
      for (const std::string_view metric : kVerdictMetrics) {
        std::vector<double> ratios, differences;
        for (const auto& slots : compared.rows) {
          if (!slots[r] || !slots[b]) continue;
          const auto a = comparableValue(*slots[r], metric);
          const auto v = comparableValue(*slots[b], metric);
          if (!a || !v) continue;
          if (tiedValues(*a, *v)) {
            ratios.push_back(1.0);
            differences.push_back(0.0);
            continue;
          }
          ratios.push_back(*a > 0.0 ? *v / *a : std::numeric_limits<double>::infinity());
          differences.push_back(*v - *a);
        }
        if (ratios.empty()) continue;
        PairedTest test;
        test.reference = r;
        test.baseline = b;
        test.metric = std::string(metric);
        test.n = ratios.size();
        test.median_ratio = *median(ratios);
        test.ci = medianInterval(ratios);
        test.wilcoxon = wilcoxonSignedRank(differences);
        out.push_back(std::move(test));
      }
    }
  }
  return out;
}

}  // namespace smoothbench
