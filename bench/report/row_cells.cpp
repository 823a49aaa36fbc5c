#include "bench/report/row_cells.hpp"

#include "bench/report/report_text.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {

std::optional<double> shownValue(const ResultRow* row, std::string_view column) {
  if (!row || row->status != "ok" || !definesMetric(*row, column)) return std::nullopt;
  return resultNumber(*row, column);
}

std::string statusText(const ResultRow* row, bool with_message) {
  if (!row) return "missing";
  std::string text = row->status;
  if (row->status == "ok" && !isFeasible(*row)) {
    text += ", not feasible: collides";
    if (row->metrics) text += " (clearance " + formatReportNumber(row->metrics->clearance) + " m)";
  }
  if (with_message && row->status != "ok" && !row->message.empty()) text += ": " + row->message;
  return text;
}

}  // namespace smoothbench
