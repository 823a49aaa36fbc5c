#include "bench/cli/run_output.hpp"

#include <system_error>

#include "bench/io/output_directory.hpp"
#include "bench/io/source_tree.hpp"
#include "bench/report/reporter.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {

std::filesystem::path defaultCorpusDirectory() {
  return inSourceTree("data/scenarios");
}
std::filesystem::path defaultTablesDirectory() {
  return inSourceTree("data/tables");
}
std::filesystem::path defaultClaimsFile() {
  return inSourceTree("data") / "claims.json";
}
std::filesystem::path defaultOutputDirectory() {
  return "reports/latest";
}

Expected<std::vector<TableDefinition>> loadTablesOrNone(const std::filesystem::path& directory) {
  if (directory.empty()) return std::vector<TableDefinition>{};
  return loadTableDefinitions(directory);
}

Expected<std::vector<ClaimDefinition>> loadClaimsOrNone(const std::filesystem::path& file) {
  std::error_code error;
  if (file.empty() || (file == defaultClaimsFile() && !std::filesystem::exists(file, error))) {
    return std::vector<ClaimDefinition>{};
  }
  return loadClaimDefinitions(file);
}

Expected<std::string> writeRunOutputs(const ResultSet& results,
                                      const std::vector<TableDefinition>& tables,
                                      const std::filesystem::path& out_dir, bool with_report,
                                      const ReportOptions& report_options) {
  std::vector<OutputFile> files = {{"results.csv", formatResultsCsv(results.rows)},
                                   {"results.json", formatResultsJson(results)}};
  auto claims = with_report
                    ? loadClaimsOrNone(defaultClaimsFile())
                    : Expected<std::vector<ClaimDefinition>>(std::vector<ClaimDefinition>{});
  if (with_report && claims) {
    for (auto& file : renderReport(results, tables, report_options, *claims))
      files.push_back(std::move(file));
  }
  if (auto status = writeOutputDirectory(out_dir, files); !status) return Error{status.error()};
  if (!claims) return Error{"results written, but the claims cannot be read: " + claims.error()};
  std::size_t ok = 0;
  for (const auto& row : results.rows) ok += row.status == "ok" ? 1 : 0;
  std::string summary = std::to_string(results.rows.size()) + " rows (" + std::to_string(ok) +
                        " ok, " + std::to_string(results.rows.size() - ok) + " not ok) in " +
                        (out_dir / "results.csv").string() + " and results.json";
  if (with_report) summary += ", report in " + (out_dir / "report.md").string();
  return summary;
}

}  // namespace smoothbench
