// The "Ranks across all solvers" section, ranks.csv and win_matrix.csv (definitions:
// bench/verdicts/ranking.hpp). report.md shows the main configurations (those that ran on at
// least a quarter of the instances, bench/verdicts/compared_rows.hpp): their mean ranks per
// metric, and the win matrices of the path metrics; the CSV files have every configuration.
// Rows resting on solve times carry depends_on_timing = yes (`compare --report` leaves them out).
#include <fmt/format.h>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/verdicts/ranking.hpp"

namespace smoothbench {
namespace {

std::string timingFlag(std::string_view metric) {
  const ResultColumn* column = findResultColumn(metric);
  return column && column->source == ColumnSource::kTiming ? "yes" : "no";
}

}  // namespace

void renderRanksSection(const ReportContext& context, SectionOutput& out) {
  const ComparedRows& compared = context.compared;
  if (compared.configurations.size() < 2) return;
  const std::vector<RankEntry> ranks = rankConfigurations(compared);
  std::string ranks_csv =
      csvLine({"scenario", "metric", "solver", "params", "rank", "trial", "depends_on_timing"});
  for (const auto& entry : ranks) {
    const ProblemInstance& instance = compared.instances[entry.instance];
    const Configuration& configuration = compared.configurations[entry.configuration];
    ranks_csv +=
        csvLine({instance.scenario, entry.metric, configuration.solver, configuration.params,
                 formatNumber(entry.rank), instance.trial ? std::to_string(*instance.trial) : "",
                 timingFlag(entry.metric)});
  }
  out.files.push_back({"ranks.csv", ranks_csv});
  const std::vector<WinCell> cells = winMatrix(compared);
  std::string matrix_csv =
      csvLine({"metric", "row_solver", "row_params", "column_solver", "column_params", "wins",
               "losses", "ties", "pairs", "depends_on_timing"});
  for (const auto& cell : cells) {
    const Configuration& a = compared.configurations[cell.row];
    const Configuration& b = compared.configurations[cell.column];
    matrix_csv +=
        csvLine({cell.metric, a.solver, a.params, b.solver, b.params, std::to_string(cell.wins),
                 std::to_string(cell.losses), std::to_string(cell.ties), std::to_string(cell.pairs),
                 timingFlag(cell.metric)});
  }
  out.files.push_back({"win_matrix.csv", matrix_csv});

  const std::vector<std::size_t> main = mainConfigurations(compared);
  std::string& md = out.markdown;
  md += fmt::format(
      "On each of the {} problem instances and each metric, every feasible configuration "
      "(solver + parameters) that defines the metric is ranked, 1 = smallest = best, ties "
      "(relative 1e-6) sharing their mean rank. Shown: the {} configurations that ran on at least "
      "a quarter of the instances; [ranks.csv](ranks.csv) and [win_matrix.csv](win_matrix.csv) "
      "have all {}. Mean rank (instances ranked) per metric:\n\n",
      compared.instances.size(), main.size(), compared.configurations.size());
  md += "| configuration |";
  std::string rule = "|---|";
  for (const auto metric : kVerdictMetrics) {
    md += fmt::format(" {} |", columnTitle(metric));
    rule += "---:|";
  }
  md += "\n" + rule + "\n";
  std::vector<std::vector<MeanRank>> means;
  for (const auto metric : kVerdictMetrics) {
    means.push_back(meanRanks(ranks, metric, compared.configurations.size()));
  }
  for (const std::size_t c : main) {
    md += fmt::format("| {} |", markdownCell(configurationLabel(compared.configurations[c])));
    for (const auto& by_metric : means) {
      const auto it = std::find_if(by_metric.begin(), by_metric.end(),
                                   [&](const MeanRank& m) { return m.configuration == c; });
      md += it == by_metric.end()
                ? " — |"
                : fmt::format(" {} ({}) |", formatReportNumber(it->mean_rank), it->ranked);
    }
    md += "\n";
  }
  md += "\n";
  for (const auto metric : kVerdictMetrics) {
    if (timingFlag(metric) == "yes") continue;  // in win_matrix.csv only
    md += fmt::format(
        "Win matrix, {}: wins – losses – ties of the row configuration against the column's "
        "(both feasible and defined), out of the instances both ran:\n\n| row \\ column |",
        columnTitle(metric));
    std::string head_rule = "|---|";
    for (std::size_t k = 0; k < main.size(); ++k) {
      md += fmt::format(" {} |", k + 1);
      head_rule += "---:|";
    }
    md += "\n" + head_rule + "\n";
    for (std::size_t i = 0; i < main.size(); ++i) {
      md += fmt::format("| {}. {} |", i + 1,
                        markdownCell(configurationLabel(compared.configurations[main[i]])));
      for (std::size_t j = 0; j < main.size(); ++j) {
        const auto it = std::find_if(cells.begin(), cells.end(), [&](const WinCell& cell) {
          return cell.metric == metric && cell.row == main[i] && cell.column == main[j];
        });
        md += it == cells.end()
                  ? " — |"
                  : fmt::format(" {}–{}–{} / {} |", it->wins, it->losses, it->ties, it->pairs);
      }
      md += "\n";
    }
    md += "\n";
  }
}

}  // namespace smoothbench
