// The "Tables 1–4 of the paper" section: for each table definition of kind "table" whose
// scenarios are in the results, one Markdown table per scenario with our numbers beside the
// paper's, the speed-up lines of the reference against the table's other rows (both feasible,
// same run), the figures, and <table id>.csv.
#include <fmt/format.h>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

// The paper's key for a column: its time is quoted in seconds under "time_s".
std::string paperKey(const std::string& column) {
  return column == "time_median_us" ? "time_s" : column;
}

std::string paperTitle(const std::string& column) {
  return column == "time_median_us" ? "paper time (s, Matlab)" : "paper";
}

std::optional<double> paperValue(const TableRowDefinition& row, const std::string& column) {
  const auto it = row.paper.find(paperKey(column));
  if (it == row.paper.end()) return std::nullopt;
  return it->second;
}

std::optional<double> ratio(const std::optional<double>& numerator,
                            const std::optional<double>& denominator) {
  if (!numerator || !denominator || !(*denominator > 0)) return std::nullopt;
  return *numerator / *denominator;
}

std::string formatRatio(const std::optional<double>& value) {
  return value ? formatReportNumber(value) + "×" : "—";
}

std::vector<const ResultRow*> tableResults(const TableDefinition& table,
                                           const std::string& scenario,
                                           const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> out;
  for (const auto& row : table.rows) out.push_back(findRowResult(table, row, scenario, rows));
  return out;
}

// Median times of the table's rows of the reference solver against each other solver's rows of
// the table on one scenario, both feasible, same run.
std::string speedupLine(const TableDefinition& table, const std::vector<const ResultRow*>& found,
                        const std::string& reference) {
  std::string out;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const ResultRow* ours = found[i];
    if (table.rows[i].solver != reference || !ours || !isFeasible(*ours) || !ours->time_median_us) {
      continue;
    }
    for (std::size_t j = 0; j < table.rows.size(); ++j) {
      const ResultRow* other = found[j];
      if (table.rows[j].solver == reference || !other || !isFeasible(*other)) continue;
      const auto r = ratio(other->time_median_us, ours->time_median_us);
      if (!r) continue;
      // `compare` leaves out lines of this form (" faster than " or " slower than ", ending
      // "same run.").
      const bool faster = *r >= 1.0;
      // The ratio's interval from the two medians' 95 % intervals (≥ 90 % together).
      std::string interval;
      if (const auto bounds = faster ? timeRatioInterval(*other, *ours)
                                     : timeRatioInterval(*ours, *other)) {
        interval = fmt::format(" (interval {}–{}×)", formatReportNumber(bounds->low),
                               formatReportNumber(bounds->high));
      }
      out += fmt::format(
          "- {} ({}) is {}{} {} than {} ({}), median times {} µs vs {} µs, same run.\n",
          reference, ours->params.empty() ? "defaults" : markdownCell(ours->params),
          formatRatio(faster ? *r : 1.0 / *r), interval, faster ? "faster" : "slower",
          other->solver, other->params.empty() ? "defaults" : markdownCell(other->params),
          formatReportNumber(ours->time_median_us), formatReportNumber(other->time_median_us));
    }
  }
  return out;
}

void writeTable(const TableDefinition& table, const std::vector<std::string>& scenarios,
                const ReportContext& context, SectionOutput& out) {
  std::string& md = out.markdown;
  const bool with_figures = context.options.figures != ReportOptions::Figures::kNone;
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";

  std::vector<std::string> csv_header = {"table",  "scenario", "row",    "solver",
                                         "params", "status",   "message"};
  for (const auto& column : table.columns) {
    csv_header.push_back(column);
    csv_header.push_back("paper_" + paperKey(column));
  }
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : scenarios) {
    const auto found = tableResults(table, scenario, context.results.rows);
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | params |";
    std::string rule = "|---|---|---|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} | {} |", columnTitle(column), paperTitle(column));
      rule += "---:|---:|";
    }
    md += " status |\n" + rule + "---|\n";
    std::vector<LabelledPath> paths;
    std::vector<const ResultRow*> drawn;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      md += fmt::format("| {} | {} | {} |", markdownCell(row.label), row.solver,
                        result ? markdownCell(result->params) : "—");
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         result ? result->status : "missing",
                                         result ? result->message : ""};
      for (const auto& column : table.columns) {
        const std::optional<double> ours = shownValue(result, column);
        const auto paper = paperValue(row, column);
        md += fmt::format(" {} | {} |", formatReportNumber(ours), formatReportNumber(paper));
        fields.push_back(csvNumber(ours));
        fields.push_back(csvNumber(paper));
      }
      md += fmt::format(" {} |\n", markdownCell(statusText(result, true)));
      csv += csvLine(fields);
      if (result && result->status == "ok" && !result->path.empty()) {
        paths.push_back({row.label, result->path, result->solver, result->params});
        drawn.push_back(result);
      }
    }
    md += "\n";
    const std::string speedup = speedupLine(table, found, context.reference);
    if (!speedup.empty()) md += speedup + "\n";

    if (with_figures && !paths.empty()) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      PathsFigureOptions figure;
      figure.details = context.options.details;
      figure.styles = &context.styles;
      figure.poses = scenarioPoses(drawn);
      figure.obstacles = drawn.front()->obstacles;
      out.files.push_back(
          {"figures/" + stem + "-paths.svg",
           pathsFigure(table.id + ", " + scenario + ": " + pathsFigureContents(figure.details),
                       paths, PathProjection::kXY, figure)});
      out.files.push_back(
          {"figures/" + stem + "-curvature.svg",
           curvatureProfileFigure(table.id + ", " + scenario + ": curvature profiles κ(s)", paths,
                                  &context.styles)});
      md += fmt::format("![{0} paths](figures/{0}-paths.svg)\n\n", stem);
      md += fmt::format("![{0} curvature](figures/{0}-curvature.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  out.files.push_back({table.id + ".csv", csv});
}

}  // namespace

void renderPaperTablesSection(const ReportContext& context, SectionOutput& out) {
  if (context.paper_tables.empty()) return;
  out.markdown +=
      "Our numbers come from this run; the paper's (Cao et al., \"Smooth UAV Path Planning "
      "Based on Composite-Energy-Minimizing Bézier Curves\", Mathematics 2025, 13, 2318) are "
      "quoted beside them. The paper gives no coordinates for its examples, so its scenarios "
      "are recreated (data/README.md, \"Paper corpus\"): expect the same ballpark, not the same "
      "digits. The paper's times are seconds in Matlab; ours are microseconds of compiled "
      "code. A row that is ok but collides is marked \"not feasible\" in its status; a speed-up "
      "line compares feasible rows only.\n\n";
  for (const auto& [table, scenarios] : context.paper_tables) {
    writeTable(*table, scenarios, context, out);
  }
}

}  // namespace smoothbench
