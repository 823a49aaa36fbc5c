// The "Failure rows" section and failures.csv: every row that is not feasible (bench/results/
// feasibility.hpp), the ones that are ok but collide included, in results order.
#include <fmt/format.h>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"
#include "bench/results/feasibility.hpp"

namespace smoothbench {

void renderFailuresSection(const ReportContext& context, SectionOutput& out) {
  const auto& rows = context.results.rows;
  std::string& md = out.markdown;
  std::string csv =
      csvLine({"scenario", "solver", "params", "setting", "status", "message", "trial"});
  std::string table;
  std::size_t count = 0;
  for (const auto& row : rows) {
    if (isFeasible(row)) continue;
    ++count;
    table += fmt::format("| {} | {} | {} | {} | {} |\n", markdownCell(row.scenario),
                         markdownCell(row.solver), markdownCell(row.params),
                         markdownCell(statusText(&row)), markdownCell(row.message));
    csv += csvLine({row.scenario, row.solver, row.params, row.setting, row.status, row.message,
                    row.trial ? std::to_string(*row.trial) : ""});
  }
  if (count == 0) {
    md += "None: every row is feasible (status ok, collision-free).\n\n";
  } else {
    md += fmt::format(
        "{} of {} result rows are not feasible (a failure, or an ok path that collides).\n\n",
        count, rows.size());
    md +=
        "| scenario | solver | params | status | message |\n|---|---|---|---|---|\n" + table + "\n";
  }
  md += "CSV: [failures.csv](failures.csv)\n";
  out.files.push_back({"failures.csv", csv});
}

}  // namespace smoothbench
