// `smoothbench export --format ompl-log|ompl-db RESULTS_DIR --out FILE [--experiment NAME]`:
// a run's results in OMPL's benchmark formats, for Planner Arena. ompl-log writes OMPL's benchmark
// log (ompl_benchmark_statistics FILE.log -d FILE.db makes Planner Arena's database of it);
// ompl-db writes that database directly. The mapping (the run is one experiment, planners are the
// (solver, params) configurations, each result row is one run) is bench/export/ompl_benchmark.hpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/export/ompl_benchmark.hpp"
#include "bench/export/ompl_database.hpp"
#include "bench/io/atomic_write.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "export";

struct ExportOptions {
  std::string format;
  std::string results;
  std::string out;
  std::string experiment;
};

int runExport(const ExportOptions& options) {
  namespace fs = std::filesystem;
  if (options.format != "ompl-log" && options.format != "ompl-db") {
    reportError(kCommand, "--format '" + options.format +
                              "' is not a format: it must be ompl-log (OMPL's benchmark log) or "
                              "ompl-db (the SQLite database Planner Arena opens)");
    return kExitInputError;
  }
  std::error_code error;
  if (!fs::exists(options.results, error)) {
    reportError(kCommand, "RESULTS_DIR '" + options.results +
                              "' does not exist: it must be a run's output directory (with "
                              "results.json) or a results.json file");
    return kExitInputError;
  }
  auto results = readResultSet(options.results);
  if (!results) {
    reportError(kCommand, "RESULTS_DIR '" + options.results +
                              "' cannot be read: " + results.error() +
                              " (it must be a run's output directory with results.json, or a "
                              "results.json file)");
    return kExitInputError;
  }
  const std::string name =
      options.experiment.empty() ? defaultOmplExperimentName(*results) : options.experiment;
  if (!isOmplWord(name)) {
    reportError(kCommand, "--experiment '" + options.experiment +
                              "': the experiment name must be one word (no white space): "
                              "OMPL's parser keeps only the last word of the line");
    return kExitInputError;
  }
  if (fs::is_directory(options.out, error)) {
    reportError(kCommand,
                "--out '" + options.out + "' is a directory: it must name the file to write");
    return kExitInputError;
  }
  const OmplExperiment experiment = omplExperimentFromResults(*results, name);
  const Status written = options.format == "ompl-log"
                             ? writeFileAtomically(options.out, formatOmplLog(experiment))
                             : writeOmplDatabase(experiment, options.out);
  if (!written) {
    reportError(kCommand, "--out '" + options.out + "' cannot be written: " + written.error() +
                              " (it must be a file in a writable folder)");
    return kExitInputError;
  }
  std::size_t runs = 0;
  for (const auto& planner : experiment.planners) runs += planner.runs.size();
  std::printf("smoothbench export: experiment %s, %zu planners, %zu runs in %s (%s)\n",
              experiment.name.c_str(), experiment.planners.size(), runs, options.out.c_str(),
              options.format.c_str());
  return kExitOk;
}

}  // namespace

void addExportCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a run's results in OMPL's benchmark formats for Planner Arena: the benchmark log "
      "(ompl-log) or its SQLite database (ompl-db)");
  command
      ->add_option("--format", options->format,
                   "ompl-log: OMPL's benchmark log (ompl_benchmark_statistics reads it); ompl-db: "
                   "the SQLite database ompl_benchmark_statistics makes of it")
      ->required();
  command
      ->add_option("results", options->results,
                   "RESULTS_DIR: a run's output directory (or its results.json)")
      ->required();
  command->add_option("--out", options->out, "FILE to write (.log or .db)")->required();
  command->add_option("--experiment", options->experiment,
                      "Experiment name, one word; default: smoothbench-corpus-<corpus version>");
  command->callback([options, &exit_code] { exit_code = runExport(*options); });
}

}  // namespace smoothbench
