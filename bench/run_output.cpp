#include "bench/run_output.hpp"

#include <system_error>

#include "bench/reporter.hpp"
#include "bench/results_io.hpp"

namespace smoothbench {
namespace {

std::filesystem::path inSourceTree(const std::filesystem::path& relative) {
#ifdef SMOOTHBENCH_SOURCE_DIR
  const std::filesystem::path in_source = std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / relative;
  std::error_code error;
  if (std::filesystem::is_directory(in_source, error)) return in_source;
#endif
  return relative;
}

}  // namespace

std::filesystem::path defaultCorpusDirectory() {
  return inSourceTree("data/scenarios");
}
std::filesystem::path defaultTablesDirectory() {
  return inSourceTree("data/tables");
}
std::filesystem::path defaultOutputDirectory() {
  return "reports/latest";
}

Expected<std::vector<TableDefinition>> loadTablesOrNone(const std::filesystem::path& directory) {
  if (directory.empty()) return std::vector<TableDefinition>{};
  return loadTableDefinitions(directory);
}

Expected<std::string> writeRunOutputs(const ResultSet& results,
                                      const std::vector<TableDefinition>& tables,
                                      const std::filesystem::path& out_dir, bool with_report) {
  if (auto status = writeResultFiles(out_dir, results); !status) return Error{status.error()};
  std::size_t ok = 0;
  for (const auto& row : results.rows) ok += row.status == "ok" ? 1 : 0;
  std::string summary = std::to_string(results.rows.size()) + " rows (" + std::to_string(ok) +
                        " ok, " + std::to_string(results.rows.size() - ok) + " not ok) in " +
                        (out_dir / "results.csv").string() + " and results.json";
  if (with_report) {
    if (auto status = writeReport(results, tables, out_dir); !status) {
      return Error{"results written, but the report failed: " + status.error()};
    }
    summary += ", report in " + (out_dir / "report.md").string();
  }
  return summary;
}

}  // namespace smoothbench
