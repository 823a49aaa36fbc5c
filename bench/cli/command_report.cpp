// `smoothbench report`: the report of a finished run, from its results.json and the table
// definitions (data/tables by default).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/cli/commands.hpp"
#include "bench/cli/report_command.hpp"
#include "bench/cli/run_output.hpp"
#include "bench/io/output_directory.hpp"
#include "bench/report/report_context.hpp"
#include "bench/report/reporter.hpp"
#include "bench/results/results_io.hpp"
#include "bench/tables/table_definition.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "report";

struct ReportCommandOptions {
  std::string in;
  std::string out;     // empty: write into `in`
  std::string tables;  // empty: the default tables directory
  std::string figures = std::to_string(kDefaultScenarioFigures);
  std::string figure_details;
  std::string claims;     // empty: the default claims file (none when it does not exist)
  std::string reference;  // empty: the run's reference
};

int runReport(const ReportCommandOptions& options) {
  // The options first: a mistyped value is named before any file is read.
  const auto figure_details = parseFigureDetailsOption(options.figure_details);
  if (!figure_details) {
    reportError(kCommand, figure_details.error());
    return kExitInputError;
  }
  auto results = readResultSet(options.in);
  if (!results) {
    reportError(kCommand, results.error());
    return kExitInputError;
  }
  const std::filesystem::path tables_dir =
      options.tables.empty() ? defaultTablesDirectory() : std::filesystem::path(options.tables);
  auto tables = loadTableDefinitions(tables_dir);
  if (!tables) {
    reportError(kCommand, tables.error());
    return kExitInputError;
  }
  auto claims = loadClaimsOrNone(options.claims.empty() ? defaultClaimsFile()
                                                        : std::filesystem::path(options.claims));
  if (!claims) {
    reportError(kCommand, claims.error());
    return kExitInputError;
  }
  std::filesystem::path out_dir = options.out;
  if (out_dir.empty()) {
    const std::filesystem::path in = options.in;
    std::error_code ec;
    out_dir = std::filesystem::is_regular_file(in, ec) ? in.parent_path() : in;
  }
  auto report_options = parseFiguresOption(options.figures);
  if (!report_options) {
    reportError(kCommand, report_options.error());
    return kExitInputError;
  }
  report_options->details = *figure_details;
  report_options->reference = options.reference;
  if (!options.reference.empty()) {
    const auto names = solverNamesOf(*results);
    if (std::find(names.begin(), names.end(), options.reference) == names.end()) {
      reportError(kCommand,
                  fmt::format("--reference '{}': must be one of the results' solvers ({})",
                              options.reference, fmt::join(names, ", ")));
      return kExitInputError;
    }
  }
  // The results files of the run stay; the report files of an earlier report are replaced.
  if (auto status =
          writeOutputDirectory(out_dir, renderReport(*results, *tables, *report_options, *claims),
                               {"results.csv", "results.json"});
      !status) {
    reportError(kCommand, status.error());
    return kExitInternalError;
  }
  std::printf("report written to %s (%zu result rows, %zu tables)\n",
              (out_dir / "report.md").string().c_str(), results->rows.size(), tables->size());
  return kExitOk;
}

}  // namespace

void addReportCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Write report.md, table CSVs and SVG figures from a run's results.json");
  command->add_option("--in", options->in, "Run directory holding results.json (or the file)")
      ->required();
  command->add_option("--out", options->out, "Output directory (default: the --in directory)")
      ->check(CLI::Validator(checkOutDirectory, "DIR"));
  command->add_option("--tables", options->tables,
                      "Directory of table definitions (default: data/tables)");
  command->add_option("--figures", options->figures, figuresOptionHelp());
  command->add_option("--figure-details", options->figure_details, figureDetailsOptionHelp());
  command->add_option("--claims", options->claims,
                      "Claims file for the claims section (default: data/claims.json)");
  command->add_option("--reference", options->reference,
                      "The solver every comparison is made against (default: the run's "
                      "reference, recorded in results.json, else composite)");
  command->callback([options, &exit_code] {
    try {
      exit_code = runReport(*options);
    } catch (const std::exception& e) {
      reportError(kCommand, std::string("internal error: ") + e.what());
      exit_code = kExitInternalError;
    }
  });
}

}  // namespace smoothbench
