#include "bench/report/reporter.hpp"

#include <fmt/format.h>

#include "bench/io/atomic_write.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"

namespace smoothbench {

std::vector<OutputFile> renderReport(const ResultSet& results,
                                     const std::vector<TableDefinition>& tables,
                                     const ReportOptions& options,
                                     const std::vector<ClaimDefinition>& claims) {
  const ReportContext context = makeReportContext(results, tables, options, claims);
  std::vector<OutputFile> files;
  std::string index, body;
  for (const ReportSection& section : reportSections()) {
    SectionOutput out;
    section.render(context, out);
    if (out.markdown.empty()) continue;  // nothing to show: no heading, no index entry
    index += fmt::format("- [{}](#{})\n", section.title, section.anchor);
    for (const auto& entry : out.index) index += "  - " + entry + "\n";
    body += fmt::format("<a id=\"{}\"></a>\n\n## {}\n\n", section.anchor, section.title);
    body += out.markdown;
    if (body.back() != '\n') body += '\n';
    for (auto& file : out.files) files.push_back(std::move(file));
  }
  std::string md = "# smoothbench report\n\n";
  md += fmt::format("{} result rows: {} solver{} on {} scenario{}.\n\n", results.rows.size(),
                    context.solvers.size(), context.solvers.size() == 1 ? "" : "s",
                    context.corpus.size(), context.corpus.size() == 1 ? "" : "s");
  md += "## Contents\n\n" + index + "\n";
  if (!context.tables_left_out.empty()) {
    md += fmt::format("Paper tables and sweeps left out: {}.\n\n",
                      fmt::join(context.tables_left_out, "; "));
  }
  md += body;
  files.push_back({"report.md", std::move(md)});  // last: it links the others
  return files;
}

Status writeReport(const ResultSet& results, const std::vector<TableDefinition>& tables,
                   const std::filesystem::path& out_dir, const ReportOptions& options,
                   const std::vector<ClaimDefinition>& claims) {
  for (const auto& file : renderReport(results, tables, options, claims)) {
    if (auto status = writeFileAtomically(out_dir / file.relative, file.content); !status) {
      return status;
    }
  }
  return okStatus();
}

}  // namespace smoothbench
