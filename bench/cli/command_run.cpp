// `smoothbench run`: every selected solver over a corpus, measured the same way
// (bench/run/runner.hpp), written to results.csv and results.json, then the report. Bad corpus
// files are reported by name and skipped; the exit code is non-zero at the end when there were any.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/progress_line.hpp"
#include "bench/cli/run_output.hpp"
#include "bench/report/report_options.hpp"
#include "bench/run/run_header.hpp"
#include "bench/run/runner.hpp"
#include "bench/scenario/corpus.hpp"
#include "solvers/parameters.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "run";

struct RunCommandOptions {
  std::vector<std::string> corpus;
  std::vector<std::string> solvers;
  std::string out;
  std::string tables;
  bool no_tables = false;
  bool no_report = false;
  int repetitions = 5;
  double min_time_ms = 2.0;
  int jobs = 1;
  std::string shard;
  std::string figures = std::to_string(kDefaultScenarioFigures);
  std::string progress = "auto";
};

int runRun(const RunCommandOptions& options) {
  RunOptions run;
  run.solvers = options.solvers;
  run.repetitions = options.repetitions;
  run.min_time_ms = options.min_time_ms;
  run.jobs = options.jobs;
  if (!options.shard.empty()) {
    if (auto status = parseShard(options.shard, run.shard_index, run.shard_count); !status) {
      reportError(kCommand, status.error());
      return kExitInputError;
    }
  }
  const std::filesystem::path tables_dir =
      options.no_tables ? std::filesystem::path()
                        : (options.tables.empty() ? defaultTablesDirectory()
                                                  : std::filesystem::path(options.tables));
  auto tables = loadTablesOrNone(tables_dir);
  if (!tables) {
    reportError(kCommand, tables.error());
    return kExitInputError;
  }
  run.tables = *tables;

  std::vector<std::filesystem::path> corpus_arguments(options.corpus.begin(), options.corpus.end());
  if (corpus_arguments.empty()) corpus_arguments.push_back(defaultCorpusDirectory());
  const Corpus corpus = loadCorpus(corpus_arguments);
  for (const auto& bad : corpus.bad_files) reportError(kCommand, "skipped " + bad);
  // A mistyped --corpus must not replace a good output directory with an empty run.
  if (corpus.scenarios.empty()) {
    reportError(kCommand,
                "no scenario could be loaded from the corpus; nothing was run or written");
    return kExitInputError;
  }
  auto report_options = parseFiguresOption(options.figures);
  if (!report_options) {
    reportError(kCommand, report_options.error());
    return kExitInputError;
  }

  Expected<RunOutput> output = Error{""};
  {
    ProgressLine progress(*parseProgressMode(options.progress), ::isatty(STDERR_FILENO) == 1);
    output = runBench(builtinSolvers(), corpus.scenarios, run,
                      [&](std::string_view phase, std::size_t done, std::size_t total) {
                        progress.update(phase, done, total);
                      });
  }
  if (!output) {
    reportError(kCommand, output.error());
    return kExitInputError;
  }
  for (const auto& note : output->notes) reportError(kCommand, "note: " + note);

  ResultSet results;
  results.header = makeRunHeader();
  results.header.corpus_version = corpus.version;
  results.header.command_line = currentCommandLine("smoothbench run");
  results.header.timing_method = run.repetitions > 0 ? std::string(kTimingMethod) + "; min_time " +
                                                           formatNumber(run.min_time_ms) + " ms"
                                                     : "none (--repetitions 0: quality only)";
  if (!options.shard.empty()) results.header.shard = options.shard;
  results.header.skipped_files = corpus.bad_files;
  results.header.solvers = selectedSolverEntries(builtinSolvers(), run.solvers);
  results.rows = std::move(output->rows);

  // A shard holds part of the corpus: its report would be partial, so merge writes it.
  const bool with_report = !options.no_report && options.shard.empty();
  const std::filesystem::path out_dir =
      options.out.empty() ? defaultOutputDirectory() : std::filesystem::path(options.out);
  auto summary = writeRunOutputs(results, run.tables, out_dir, with_report, *report_options);
  if (!summary) {
    reportError(kCommand, summary.error());
    return kExitInternalError;
  }
  std::printf("smoothbench run: %zu scenarios (corpus %s), %s\n", corpus.scenarios.size(),
              corpus.version.c_str(), summary->c_str());
  if (!corpus.bad_files.empty()) {
    reportError(kCommand, std::to_string(corpus.bad_files.size()) +
                              " corpus file(s) were skipped (listed above)");
    return kExitInputError;
  }
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* command =
      app.add_subcommand("run",
                         "Run every selected solver over a scenario corpus and write results.csv, "
                         "results.json and the report");
  command->add_option("--corpus", options->corpus,
                      "Scenario directories (their *.json, recursively) or files; default: the "
                      "source tree's data/scenarios");
  command->add_option("--solvers", options->solvers, "Comma-separated solver names; default: all")
      ->delimiter(',');
  command->add_option("--out", options->out, "Output directory; default: reports/latest");
  command->add_option("--tables", options->tables,
                      "Table definitions directory; default: the source tree's data/tables");
  command->add_flag("--no-tables", options->no_tables, "Run no table rows");
  command->add_flag("--no-report", options->no_report, "Write the results files only");
  command
      ->add_option("--repetitions", options->repetitions,
                   "Minimum timing samples per row; 0 = quality only, no timing")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--min-time-ms", options->min_time_ms,
                   "Minimum measured time per row, milliseconds (default 2)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--jobs", options->jobs, "Threads of the quality pass (timing is serial)")
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            // CLI11's PositiveNumber would print its bound (a 309-digit double) on 0.
            try {
              std::size_t used = 0;
              const long jobs = std::stol(value, &used);
              if (used == value.size() && jobs >= 1 && jobs <= 4096) return {};
            } catch (const std::exception&) {
            }
            return value + " is not a whole number of threads from 1 to 4096";
          },
          "1..4096"));
  command
      ->add_option("--progress", options->progress,
                   "Progress line on stderr: auto (in place on a terminal, a line every 10 s "
                   "otherwise), always (lines), never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  command->add_option("--figures", options->figures, figuresOptionHelp());
  command->add_option("--shard", options->shard,
                      "K/N: run only scenarios whose index (in name order) is K-1 mod N");
  command->callback([options, &exit_code] { exit_code = runRun(*options); });
}

}  // namespace smoothbench
