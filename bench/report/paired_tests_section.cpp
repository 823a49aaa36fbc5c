// The "Paired tests" section and paired_tests.csv (definitions: bench/verdicts/paired_tests.hpp):
// each reference configuration against each baseline configuration, per metric, over the
// instances where both are feasible and define the metric. report.md shows the pairs of main
// configurations (bench/verdicts/compared_rows.hpp); the CSV has every pair with n ≥ 1. Time
// tests rest on timing (depends_on_timing = yes; their table's heading ends "(timing)", which
// `compare --report` leaves out).
#include <fmt/format.h>

#include <algorithm>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/verdicts/paired_tests.hpp"
#include "bench/verdicts/ranking.hpp"

namespace smoothbench {
namespace {

bool isTimingMetric(std::string_view metric) {
  const ResultColumn* column = findResultColumn(metric);
  return column && column->source == ColumnSource::kTiming;
}

std::string pValueText(const SignedRankResult& test) {
  if (!test.p) return "—";
  return formatReportNumber(*test.p) + (test.exact ? " (exact)" : " (normal)");
}

}  // namespace

void renderPairedTestsSection(const ReportContext& context, SectionOutput& out) {
  const ComparedRows& compared = context.compared;
  if (context.reference.empty() || compared.configurations.size() < 2) return;
  const std::vector<PairedTest> tests = pairedTests(compared, context.reference);
  std::string csv =
      csvLine({"reference", "reference_params", "baseline", "baseline_params", "metric", "n",
               "median_ratio", "ci_low", "ci_high", "wilcoxon_p", "depends_on_timing"});
  for (const auto& test : tests) {
    const Configuration& a = compared.configurations[test.reference];
    const Configuration& b = compared.configurations[test.baseline];
    csv += csvLine({a.solver, a.params, b.solver, b.params, test.metric, std::to_string(test.n),
                    formatNumber(test.median_ratio), test.ci ? formatNumber(test.ci->low) : "",
                    test.ci ? formatNumber(test.ci->high) : "",
                    test.wilcoxon.p ? formatNumber(*test.wilcoxon.p) : "",
                    isTimingMetric(test.metric) ? "yes" : "no"});
  }
  out.files.push_back({"paired_tests.csv", csv});

  const std::vector<std::size_t> main = mainConfigurations(compared);
  const auto isMain = [&](std::size_t c) {
    return std::find(main.begin(), main.end(), c) != main.end();
  };
  std::string& md = out.markdown;
  md += fmt::format(
      "Each configuration of the reference **{}** against each baseline configuration, over the "
      "instances where both are feasible and define the metric: n, the median of baseline / "
      "reference (> 1: the baseline's value is larger), its 95 % distribution-free confidence "
      "interval from order statistics (from n = 6 on), and the two-sided Wilcoxon signed-rank "
      "p-value of baseline − reference (tied pairs dropped; exact null distribution for up to "
      "50 untied differences, else the normal approximation with tie correction). Shown: pairs "
      "of main configurations; [paired_tests.csv](paired_tests.csv) has all.\n\n",
      context.reference);
  for (const auto metric : kVerdictMetrics) {
    std::string lines;
    for (const auto& test : tests) {
      if (test.metric != metric || !isMain(test.reference) || !isMain(test.baseline)) continue;
      lines +=
          fmt::format("| {} | {} | {} | {} | {} | {} |\n",
                      markdownCell(configurationLabel(compared.configurations[test.reference])),
                      markdownCell(configurationLabel(compared.configurations[test.baseline])),
                      test.n, formatReportNumber(test.median_ratio),
                      test.ci ? fmt::format("[{}, {}]", formatReportNumber(test.ci->low),
                                            formatReportNumber(test.ci->high))
                              : "—",
                      pValueText(test.wilcoxon));
    }
    if (lines.empty()) continue;
    md +=
        fmt::format("### {}{}\n\n", columnTitle(metric), isTimingMetric(metric) ? " (timing)" : "");
    md +=
        "| reference | baseline | n | median ratio | 95 % CI | Wilcoxon p |\n"
        "|---|---|---:|---:|---:|---:|\n" +
        lines + "\n";
  }
}

}  // namespace smoothbench
