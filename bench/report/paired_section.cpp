// The "Paired comparison" section and paired.csv: on each problem instance (scenario, trial),
// every row of the reference solver is paired with every row of each other solver (derived rows
// left out: bench/verdicts/compared_rows.hpp), and each pair gets one outcome per metric
// (bench/verdicts/pair_outcome.hpp). The summary counts outcomes per baseline solver; the time
// ratio (baseline median time / reference median time) is taken over pairs where both are
// feasible and timed.
#include <fmt/format.h>

#include <map>

#include "bench/io/csv.hpp"
#include "bench/io/median.hpp"
#include "bench/io/median_interval.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/verdicts/pair_outcome.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kPairedMetrics[] = {"length", "max_curvature", "bending_energy"};

// A measured value, "" where the row has none or its path does not define it (never a kinked
// polyline's 0 curvature).
std::string measuredCell(const ResultRow& row, std::string_view metric) {
  if (!definesMetric(row, metric)) return "";
  return csvNumber(resultNumber(row, metric));
}

struct Tally {
  std::size_t pairs = 0;
  std::map<std::string_view, std::map<PairOutcome, std::size_t>> outcomes;  // by metric
  std::vector<double> time_ratios;
  std::optional<RatioInterval> only_pair_interval;  // of the one timed pair, from its rows

  std::size_t count(std::string_view metric, PairOutcome outcome) const {
    const auto m = outcomes.find(metric);
    if (m == outcomes.end()) return 0;
    const auto o = m->second.find(outcome);
    return o == m->second.end() ? 0 : o->second;
  }
  std::string wlt(std::string_view metric) const {
    return fmt::format("{} / {} / {}", count(metric, PairOutcome::kWin),
                       count(metric, PairOutcome::kLoss), count(metric, PairOutcome::kTie));
  }
  // Failures do not depend on the metric: length's counts are every metric's.
  // The median ratio with its interval: over pairs, the order-statistic 95 % interval of their
  // median (from 6 pairs on); a single pair, its rows' intervals (≥ 90 %).
  std::string ratioCell() const {
    const auto ratio = median(time_ratios);
    if (!ratio) return "—";
    std::string text = formatReportNumber(ratio) + "×";
    std::optional<RatioInterval> interval;
    if (const auto over_pairs = medianInterval(time_ratios)) {
      interval = RatioInterval{over_pairs->low, over_pairs->high};
    } else if (time_ratios.size() == 1) {
      interval = only_pair_interval;
    }
    if (interval) {
      text += fmt::format(" ({}–{}×)", formatReportNumber(interval->low),
                          formatReportNumber(interval->high));
    }
    return text;
  }
  std::string line(std::string_view first_cells) const {
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", first_cells,
                       pairs, wlt("length"), wlt("max_curvature"), wlt("bending_energy"),
                       count("length", PairOutcome::kReferenceFailed),
                       count("length", PairOutcome::kBaselineFailed),
                       count("length", PairOutcome::kBothFailed),
                       count("length", PairOutcome::kNotApplicable),
                       count("max_curvature", PairOutcome::kNotComparable), ratioCell());
  }
};

constexpr std::string_view kTallyHead =
    "| pairs | length W / L / T | κmax W / L / T | ∫κ²ds W / L / T | reference failed | baseline "
    "failed | both failed | not applicable | κmax not comparable | median time ratio |\n";
constexpr std::string_view kTallyRule = "---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";

}  // namespace

void renderPairedSection(const ReportContext& context, SectionOutput& out) {
  if (context.solvers.size() < 2 || context.reference.empty()) return;
  const ComparedRows& compared = context.compared;
  const std::string& reference = context.reference;
  std::string& md = out.markdown;
  md += fmt::format(
      "Reference: **{0}** ({1}). On each problem instance every {0} row is paired with every "
      "row of each other solver (the baseline); rows whose parameters derive from another row "
      "({2} here) are left out. Per metric, W / L / T = {0} smaller (better) / larger / equal "
      "within a relative 1e-6, counted only when both rows are feasible and define the metric; "
      "every other pair is a failure (reference, baseline or both not feasible), not applicable "
      "(a side `unsupported`) or not comparable (a kinked polyline's κmax or ∫κ²ds). Time ratio "
      "= baseline median time / {0} median time (both feasible and timed, same run); in brackets "
      "a 95% interval of the median ratio over the pairs (order statistics, from 6 pairs), or, "
      "for one pair, the ratio of its rows' 95% intervals (low / high, high / low: ≥ 90%).\n\n",
      reference, context.reference_reason, compared.derived_rows_left_out);

  std::vector<std::string> baselines;  // solvers, first met
  for (const auto& configuration : compared.configurations) {
    if (configuration.solver != reference &&
        std::find(baselines.begin(), baselines.end(), configuration.solver) == baselines.end()) {
      baselines.push_back(configuration.solver);
    }
  }
  std::string csv = csvLine({"scenario",
                             "reference",
                             "baseline",
                             "baseline_params",
                             "reference_params",
                             "reference_status",
                             "baseline_status",
                             "reference_length",
                             "baseline_length",
                             "length_outcome",
                             "reference_max_curvature",
                             "baseline_max_curvature",
                             "curvature_outcome",
                             "reference_time_median_us",
                             "baseline_time_median_us",
                             "time_ratio",
                             "reference_feasible",
                             "baseline_feasible",
                             "reference_bending_energy",
                             "baseline_bending_energy",
                             "bending_outcome",
                             "trial",
                             "time_ratio_ci_low",
                             "time_ratio_ci_high"});
  std::map<std::string, Tally> overall;
  std::vector<std::pair<std::string, Tally>> per_instance;  // first cells, tally
  for (std::size_t i = 0; i < compared.instances.size(); ++i) {
    const ProblemInstance& instance = compared.instances[i];
    const auto& slots = compared.rows[i];
    for (const auto& baseline : baselines) {
      Tally tally;
      for (std::size_t r = 0; r < slots.size(); ++r) {
        const ResultRow* ours = slots[r];
        if (!ours || compared.configurations[r].solver != reference) continue;
        for (std::size_t b = 0; b < slots.size(); ++b) {
          const ResultRow* other = slots[b];
          if (!other || compared.configurations[b].solver != baseline) continue;
          std::map<std::string_view, PairOutcome> outcome;
          for (const auto metric : kPairedMetrics)
            outcome[metric] = comparePair(*ours, *other, metric);
          for (Tally* t : {&tally, &overall[baseline]}) {
            ++t->pairs;
            for (const auto& [metric, o] : outcome) ++t->outcomes[metric][o];
          }
          std::optional<double> time_ratio;
          std::optional<RatioInterval> ratio_interval;
          const auto a = comparableValue(*ours, "time_median_us");
          const auto v = comparableValue(*other, "time_median_us");
          if (a && v && *a > 0) {
            time_ratio = *v / *a;
            ratio_interval = timeRatioInterval(*other, *ours);
            for (Tally* t : {&tally, &overall[baseline]}) {
              t->time_ratios.push_back(*time_ratio);
              t->only_pair_interval = ratio_interval;
            }
          }
          csv += csvLine({instance.scenario,
                          reference,
                          baseline,
                          other->params,
                          ours->params,
                          ours->status,
                          other->status,
                          measuredCell(*ours, "length"),
                          measuredCell(*other, "length"),
                          std::string(pairOutcomeName(outcome["length"])),
                          measuredCell(*ours, "max_curvature"),
                          measuredCell(*other, "max_curvature"),
                          std::string(pairOutcomeName(outcome["max_curvature"])),
                          csvNumber(ours->time_median_us),
                          csvNumber(other->time_median_us),
                          csvNumber(time_ratio),
                          isFeasible(*ours) ? "1" : "0",
                          isFeasible(*other) ? "1" : "0",
                          measuredCell(*ours, "bending_energy"),
                          measuredCell(*other, "bending_energy"),
                          std::string(pairOutcomeName(outcome["bending_energy"])),
                          instance.trial ? std::to_string(*instance.trial) : "",
                          ratio_interval ? formatNumber(ratio_interval->low) : "",
                          ratio_interval ? formatNumber(ratio_interval->high) : ""});
        }
      }
      if (tally.pairs) {
        per_instance.emplace_back(
            fmt::format("{} | {}", markdownCell(instanceLabel(instance)), baseline),
            std::move(tally));
      }
    }
  }
  out.files.push_back({"paired.csv", csv});

  md += fmt::format("Summary by baseline:\n\n| baseline {}|---|{}", kTallyHead, kTallyRule);
  for (const auto& baseline : baselines) {
    const auto it = overall.find(baseline);
    if (it != overall.end()) md += it->second.line(baseline);
  }
  md += "\n";
  constexpr std::size_t kMaxLines = 200;
  md += "Per scenario";
  if (per_instance.size() > kMaxLines) {
    md += fmt::format(" (first {} of {} lines; all pairs in paired.csv)", kMaxLines,
                      per_instance.size());
  }
  md += fmt::format(":\n\n| scenario | baseline {}|---|---|{}", kTallyHead, kTallyRule);
  for (std::size_t i = 0; i < per_instance.size() && i < kMaxLines; ++i) {
    md += per_instance[i].second.line(per_instance[i].first);
  }
  md += "\nCSV: [paired.csv](paired.csv)\n\n";
}

}  // namespace smoothbench
