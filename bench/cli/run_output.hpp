// What `run` and `merge` share: the default locations and writing a finished result set (the
// result files, then the report when there is one to write).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/report/report_options.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// <source dir>/data/scenarios and <source dir>/data/tables of this build (SMOOTHBENCH_SOURCE_DIR),
/// falling back to ./data/... when the source tree is not there.
std::filesystem::path defaultCorpusDirectory();
std::filesystem::path defaultTablesDirectory();
/// reports/latest, relative to the working directory.
std::filesystem::path defaultOutputDirectory();

/// Table definitions of `directory`; an empty path means none.
Expected<std::vector<TableDefinition>> loadTablesOrNone(const std::filesystem::path& directory);

/// Writes results.csv and results.json into `out_dir`, then (with `with_report`) the report's
/// files, report.md last, through writeOutputDirectory (bench/io/output_directory.hpp): the files
/// an earlier run wrote there and this one does not are removed, nothing else is touched.
/// Returns a one-line summary of what was written.
Expected<std::string> writeRunOutputs(const ResultSet& results,
                                      const std::vector<TableDefinition>& tables,
                                      const std::filesystem::path& out_dir, bool with_report,
                                      const ReportOptions& report_options = {});

}  // namespace smoothbench
