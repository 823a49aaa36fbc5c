// The "Weight sweep" section: for each table of kind "sweep", the rows of each scenario with their
// weights and numbers, and the trade-off figure (length against κmax). The sweep's solver is the
// one of its first row (the table definition's data, not a name here); its rows are joined by the
// trade-off line; rows with a "series" are drawn as that series' line (in the order of their
// κmax), every other row is a single point. Only feasible rows with a defined κmax are drawn.
#include <fmt/format.h>

#include <algorithm>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

std::optional<double> settingNumber(const ResultRow* row, const std::string& name) {
  if (!row) return std::nullopt;
  auto settings = parseParams(row->params);
  if (!settings) return std::nullopt;
  const auto it = settings->find(name);
  if (it == settings->end()) return std::nullopt;
  if (const auto* number = std::get_if<double>(&it->second)) return *number;
  return std::nullopt;
}

void writeSweep(const TableDefinition& table, const std::vector<std::string>& scenarios,
                const ReportContext& context, SectionOutput& out) {
  std::string& md = out.markdown;
  const bool with_figures = context.options.figures != ReportOptions::Figures::kNone;
  const std::string swept = table.rows.empty() ? std::string() : table.rows.front().solver;
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";
  std::vector<std::string> csv_header = {"table",  "scenario", "row", "solver", "params",
                                         "status", "message",  "w1",  "w2"};
  for (const auto& column : table.columns) csv_header.push_back(column);
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : scenarios) {
    std::vector<const ResultRow*> found;
    for (const auto& row : table.rows) {
      found.push_back(findRowResult(table, row, scenario, context.results.rows));
    }
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | w1 | w2 |";
    std::string rule = "|---|---|---:|---:|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} |", columnTitle(column));
      rule += "---:|";
    }
    md += " status |\n" + rule + "---|\n";
    std::vector<TradeoffPoint> sweep, others;
    std::vector<TradeoffSeries> series;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      const bool composite = row.solver == swept && row.series.empty();
      const auto w1 = settingNumber(result, "w1");
      const auto w2 = settingNumber(result, "w2");
      md += fmt::format("| {} | {} | {} | {} |", markdownCell(row.label), row.solver,
                        formatReportNumber(w1), formatReportNumber(w2));
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         result ? result->status : "missing",
                                         result ? result->message : "",
                                         csvNumber(w1),
                                         csvNumber(w2)};
      for (const auto& column : table.columns) {
        const std::optional<double> ours = shownValue(result, column);
        md += fmt::format(" {} |", formatReportNumber(ours));
        fields.push_back(csvNumber(ours));
      }
      md += fmt::format(" {} |\n", markdownCell(statusText(result)));
      csv += csvLine(fields);
      if (!result || !isFeasible(*result)) continue;
      const auto length = shownValue(result, "length");
      const auto max_curvature = shownValue(result, "max_curvature");
      if (!length || !max_curvature) continue;
      const TradeoffPoint point{row.label, *max_curvature, *length, row.solver};
      if (!row.series.empty()) {
        auto line = std::find_if(series.begin(), series.end(),
                                 [&](const TradeoffSeries& s) { return s.label == row.series; });
        if (line == series.end()) {
          series.push_back(TradeoffSeries{row.series, {}, row.solver});
          line = series.end() - 1;
        }
        line->points.push_back(point);
      } else {
        (composite ? sweep : others).push_back(point);
      }
    }
    md += "\n";
    if (with_figures && (!sweep.empty() || !others.empty() || !series.empty())) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      out.files.push_back({"figures/" + stem + "-tradeoff.svg",
                           tradeoffFigure(scenario + ": length vs max curvature across weights",
                                          sweep, others, series, &context.styles)});
      md += fmt::format("![{0} trade-off](figures/{0}-tradeoff.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  out.files.push_back({table.id + ".csv", csv});
}

}  // namespace

void renderSweepSection(const ReportContext& context, SectionOutput& out) {
  for (const auto& [table, scenarios] : context.sweeps) writeSweep(*table, scenarios, context, out);
}

}  // namespace smoothbench
