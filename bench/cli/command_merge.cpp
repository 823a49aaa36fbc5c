// `smoothbench merge --out DIR SHARD_DIR...`: joins the outputs of `run --shard K/N` into one
// result set equal to an unsharded run (timings aside), then writes the report.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/run_output.hpp"
#include "bench/results/result_merge.hpp"
#include "bench/results/results_io.hpp"
#include "bench/run/run_header.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "merge";

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
  std::string tables;
  bool no_report = false;
  std::string figures = std::to_string(kDefaultScenarioFigures);
};

int runMerge(const MergeOptions& options) {
  std::vector<ResultSet> shards;
  for (const auto& location : options.shards) {
    auto shard = readResultSet(location);
    if (!shard) {
      reportError(kCommand, shard.error());
      return kExitInputError;
    }
    shards.push_back(std::move(*shard));
  }
  auto merged = mergeShards(shards, currentCommandLine("smoothbench merge"));
  if (!merged) {
    reportError(kCommand, merged.error());
    return kExitInputError;
  }
  auto tables = loadTablesOrNone(options.tables.empty() ? defaultTablesDirectory()
                                                        : std::filesystem::path(options.tables));
  if (!tables) {
    reportError(kCommand, tables.error());
    return kExitInputError;
  }
  auto report_options = parseFiguresOption(options.figures);
  if (!report_options) {
    reportError(kCommand, report_options.error());
    return kExitInputError;
  }
  auto summary =
      writeRunOutputs(*merged, *tables, options.out, !options.no_report, *report_options);
  if (!summary) {
    reportError(kCommand, summary.error());
    return kExitInternalError;
  }
  std::printf("smoothbench merge: %zu shards, %s\n", shards.size(), summary->c_str());
  return kExitOk;
}

}  // namespace

void addMergeCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* command = app.add_subcommand(
      "merge", "Join the outputs of run --shard K/N into one result set (and its report)");
  command->add_option("--out", options->out, "Output directory")
      ->required()
      ->check(CLI::Validator(checkOutDirectory, "DIR"));
  command->add_option("shards", options->shards, "Shard output directories (or results.json)")
      ->required();
  command->add_option("--tables", options->tables,
                      "Table definitions for the report; default: the source tree's data/tables");
  command->add_flag("--no-report", options->no_report, "Write the results files only");
  command->add_option("--figures", options->figures, figuresOptionHelp());
  command->callback([options, &exit_code] { exit_code = runMerge(*options); });
}

}  // namespace smoothbench
