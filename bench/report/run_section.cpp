// The "Run" section (the run header and the skipped corpus files) and the "Solvers" section (what
// each solver minimizes, as recorded from its capabilities: the report names no solver itself).
#include <fmt/format.h>

#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"

namespace smoothbench {

void renderRunSection(const ReportContext& context, SectionOutput& out) {
  const RunHeader& h = context.results.header;
  std::string& md = out.markdown;
  md += "| field | value |\n|---|---|\n";
  const std::pair<const char*, const std::string*> fields[] = {
      {"tool version", &h.tool_version},
      {"git revision", &h.git_revision},
      {"build type", &h.build_type},
      {"compiler", &h.compiler},
      {"CPU", &h.cpu},
      {"date (UTC)", &h.date_utc},
      {"corpus version", &h.corpus_version},
      {"timing method", &h.timing_method},
      {"shard", &h.shard},
      {"command line", &h.command_line}};
  for (const auto& [name, value] : fields) {
    md += fmt::format("| {} | {} |\n", name, value->empty() ? "—" : markdownCell(*value));
  }
  md += "\n";
  if (h.skipped_files.empty()) {
    md += "Skipped corpus files: none.\n\n";
  } else {
    md += fmt::format("Skipped corpus files ({}; not in the results):\n\n", h.skipped_files.size());
    for (const auto& file : h.skipped_files) md += "- " + markdownCell(file) + "\n";
    md += "\n";
  }
  // Timing precision (the run section is outside what `compare` checks: it varies run to run).
  std::size_t timed = 0, with_interval = 0, imprecise = 0;
  for (const auto& row : context.results.rows) {
    if (!row.time_median_us) continue;
    ++timed;
    if (const auto half = timeIntervalHalfWidth(row)) {
      ++with_interval;
      imprecise += *half > kImpreciseTimeFraction ? 1 : 0;
    }
  }
  if (timed > 0) {
    md += fmt::format(
        "Timing precision: {} timed rows, {} with a 95% confidence interval of the median (6 "
        "samples or more); {} of them wider than ±10% of the median (marked (±N%) in the "
        "scenario tables).\n\n",
        timed, with_interval, imprecise);
  }
}

void renderSolversSection(const ReportContext& context, SectionOutput& out) {
  std::string& md = out.markdown;
  if (context.solvers.empty()) md += "No solver was run.\n";
  for (const auto& solver : context.solvers) {
    md += fmt::format("- **{}**: {}\n", solver.name,
                      solver.minimizes.empty() ? "(not recorded in this results file)"
                                               : markdownCell(solver.minimizes));
  }
  if (!context.reference.empty()) {
    md += fmt::format("\nReference of the comparisons: **{}** ({}).\n", context.reference,
                      context.reference_reason);
  }
  md += "\n";
}

}  // namespace smoothbench
