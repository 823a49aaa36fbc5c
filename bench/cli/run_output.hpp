// What `run` and `merge` share: the default locations and writing a finished result set (the
// result files, then the report when there is one to write).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/report/report_options.hpp"
#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// <source dir>/data/scenarios and <source dir>/data/tables of this build (SMOOTHBENCH_SOURCE_DIR),
/// falling back to ./data/... when the source tree is not there.
std::filesystem::path defaultCorpusDirectory();
std::filesystem::path defaultTablesDirectory();
/// <source dir>/data/claims.json (or ./data/claims.json).
std::filesystem::path defaultClaimsFile();
/// reports/latest, relative to the working directory.
std::filesystem::path defaultOutputDirectory();

/// Table definitions of `directory`; an empty path means none.
Expected<std::vector<TableDefinition>> loadTablesOrNone(const std::filesystem::path& directory);

/// The claims of `file`; an empty path, or the default file when it does not exist, means none.
Expected<std::vector<ClaimDefinition>> loadClaimsOrNone(const std::filesystem::path& file);

/// Writes results.csv and results.json into `out_dir`, then (with `with_report`) the report's
/// files (with the claims of defaultClaimsFile()), report.md last, through writeOutputDirectory
/// (bench/io/output_directory.hpp): the files an earlier run wrote there and this one does not are
/// removed, nothing else is touched. When the claims cannot be read, the results are still
/// written (without a report) and the error says so. Returns a one-line summary of what was
/// written.
Expected<std::string> writeRunOutputs(const ResultSet& results,
                                      const std::vector<TableDefinition>& tables,
                                      const std::filesystem::path& out_dir, bool with_report,
                                      const ReportOptions& report_options = {});

}  // namespace smoothbench
