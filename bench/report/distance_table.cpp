#include "bench/report/distance_table.hpp"

#include "bench/report/report_sections.hpp"

#include <fmt/format.h>

#include <cmath>

#include "bench/io/csv.hpp"
#include "bench/report/report_text.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

std::optional<double> okNumber(const ResultRow* row, const std::string& metric) {
  if (!row || row->status != "ok") return std::nullopt;
  return resultNumber(*row, metric);
}

std::string statusText(const ResultRow* row) {
  if (!row) return "missing";
  if (row->status == "ok" || row->message.empty()) return row->status;
  return row->status + ": " + row->message;
}

const TableRowDefinition* rowNamed(const TableDefinition& table, const std::string& label) {
  for (const auto& row : table.rows) {
    if (row.label == label) return &row;
  }
  return nullptr;
}

// "+2.47 %" (4 significant digits, the sign always shown: a row can be shorter than its
// reference when the reference is a local optimum or the bound is not active).
std::string formatExcess(const std::optional<double>& pct) {
  if (!pct || !std::isfinite(*pct)) return "—";
  return fmt::format("{}{} %", *pct >= 0 ? "+" : "", formatReportNumber(pct));
}

}  // namespace

std::vector<ExcessLine> excessLines(const TableDefinition& table, const std::string& scenario,
                                    const std::vector<ResultRow>& rows) {
  std::vector<ExcessLine> lines;
  for (const auto& row : table.rows) {
    for (const auto& label : row.excess_over) {
      ExcessLine line;
      line.scenario = scenario;
      line.row = &row;
      line.reference = rowNamed(table, label);
      if (!line.reference) continue;  // a parsed table names only its own rows
      line.row_result = findRowResult(table, row, scenario, rows);
      line.reference_result = findRowResult(table, *line.reference, scenario, rows);
      const auto length = okNumber(line.row_result, "length");
      const auto reference_length = okNumber(line.reference_result, "length");
      if (length && reference_length && std::isfinite(*length) &&
          std::isfinite(*reference_length) && *length > 0 && *reference_length > 0) {
        line.excess_pct = 100.0 * (*length / *reference_length - 1.0);
      }
      lines.push_back(line);
    }
  }
  return lines;
}

void writeDistanceTable(const TableDefinition& table, const std::vector<std::string>& scenarios,
                        const std::vector<ResultRow>& rows, std::vector<OutputFile>& files,
                        std::string& md) {
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";
  std::string csv = csvLine({"table", "scenario", "row", "solver", "params", "status", "over_row",
                             "over_solver", "over_params", "over_status", "max_curvature",
                             "over_max_curvature", "length", "over_length", "excess_length_pct"});
  for (const auto& scenario : scenarios) {
    md += "Scenario `" + scenario + "`:\n\n";
    md +=
        "| Method | params | κmax (1/m) | length (m) | over | its params | its κmax (1/m) | its "
        "length (m) | excess length | status |\n"
        "|---|---|---:|---:|---|---|---:|---:|---:|---|\n";
    for (const auto& line : excessLines(table, scenario, rows)) {
      const ResultRow* a = line.row_result;
      const ResultRow* b = line.reference_result;
      const auto ka = okNumber(a, "max_curvature"), kb = okNumber(b, "max_curvature");
      const auto la = okNumber(a, "length"), lb = okNumber(b, "length");
      std::string status = statusText(a);
      if (!b || b->status != "ok") status += "; over: " + statusText(b);
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                        markdownCell(line.row->label), a ? markdownCell(a->params) : "—",
                        formatReportNumber(ka), formatReportNumber(la),
                        markdownCell(line.reference->label), b ? markdownCell(b->params) : "—",
                        formatReportNumber(kb), formatReportNumber(lb),
                        formatExcess(line.excess_pct), markdownCell(status));
      csv += csvLine({table.id, scenario, line.row->label, line.row->solver, a ? a->params : "",
                      a ? a->status : "missing", line.reference->label, line.reference->solver,
                      b ? b->params : "", b ? b->status : "missing", csvNumber(ka), csvNumber(kb),
                      csvNumber(la), csvNumber(lb), csvNumber(line.excess_pct)});
    }
    md += "\n";
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  files.push_back({table.id + ".csv", csv});
}

void renderDistanceSection(const ReportContext& context, SectionOutput& out) {
  if (context.distances.empty()) return;
  out.markdown +=
      "Excess length = 100 (L / L_over − 1) % of a row's curve over another row's on the same "
      "scenario (both ok). Tables of kind \"distance\" (data/tables) say which rows are "
      "measured over which.\n\n";
  for (const auto& [table, scenarios] : context.distances) {
    writeDistanceTable(*table, scenarios, context.results.rows, out.files, out.markdown);
  }
}

}  // namespace smoothbench
