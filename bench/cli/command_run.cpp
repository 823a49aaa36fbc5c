// `smoothbench run`: every selected solver over a corpus, measured the same way
// (bench/run/runner.hpp), written to results.csv and results.json, then the report. Bad corpus
// files are reported by name and skipped; the exit code is non-zero at the end when there were any.
#include <signal.h>
#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/progress_line.hpp"
#include "bench/cli/run_output.hpp"
#include "bench/cli/solver_options.hpp"
#include "bench/report/report_options.hpp"
#include "bench/run/param_overrides.hpp"
#include "bench/run/run_header.hpp"
#include "bench/run/run_journal.hpp"
#include "bench/run/runner.hpp"
#include "bench/run/worker_pool.hpp"
#include "bench/scenario/corpus.hpp"
#include "solvers/parameters.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "run";

struct RunCommandOptions {
  std::vector<std::string> corpus;
  std::vector<std::string> solvers;
  std::string reference;  // empty: the first of --solvers, else composite
  std::string out;
  std::string tables;
  bool no_tables = false;
  bool no_report = false;
  int repetitions = 6;
  double min_time_ms = 2.0;
  int jobs = 1;
  std::string shard;
  std::string figures = std::to_string(kDefaultScenarioFigures);
  std::string figure_details;
  std::string progress = "auto";
  double progress_interval_s = 10.0;
  std::vector<std::string> assignments;  // --set SOLVER.PARAM=VALUE
  std::vector<std::string> sweeps;       // --sweep SOLVER.PARAM=a,b,c
  std::string complement;                // --complement SOLVER.PARAM2
  std::vector<std::string> external;     // --external manifests
  std::string isolate = "on";
  double solve_timeout_s = 300.0;
  long solve_memory_mb = -1;  // -1: the default, half the machine's memory
  bool resume = false;
  bool fresh = false;
};

// SIGINT/SIGTERM: the first asks the run to stop (and is remembered for the exit code); the
// handler then restores the default, so a second one ends the process at once.
std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void requestStop(int signal_number) {
  stop_signal = signal_number;
  stop_requested.store(true);
  std::signal(signal_number, SIG_DFL);
}

// Installs requestStop for SIGINT and SIGTERM while it lives, then restores the handlers found
// (a program that embeds the command, such as the Python interpreter, keeps its own).
class StopOnSignals {
 public:
  StopOnSignals() {
    stop_requested.store(false);
    stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_interrupt_);
    ::sigaction(SIGTERM, &action, &previous_terminate_);
  }
  ~StopOnSignals() {
    ::sigaction(SIGINT, &previous_interrupt_, nullptr);
    ::sigaction(SIGTERM, &previous_terminate_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_interrupt_ {};
  struct sigaction previous_terminate_ {};
};

// Content hash of the table definition files (as the corpus version is of the scenario files).
std::string tablesVersion(const std::filesystem::path& directory) {
  if (directory.empty()) return "none";
  std::vector<std::string> bad;
  std::vector<std::pair<std::string, std::string>> named_contents;
  for (const auto& file : collectCorpusFiles({directory}, bad)) {
    std::ifstream in(file.file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    named_contents.emplace_back(file.relative_name, text.str());
  }
  return corpusVersion(std::move(named_contents));
}

// Everything that decides the rows, as the journal records it (not --jobs, --out, the report).
std::string journalOptions(const RunOptions& run, const std::string& tables_version) {
  std::vector<std::string> solvers = run.solvers;
  std::sort(solvers.begin(), solvers.end());
  return fmt::format(
      "solvers={}; tables={}; shard={}/{}; repetitions={}; min_time_ms={}; isolate={}; "
      "solve_timeout_s={}; solve_memory_mb={}",
      solvers.empty() ? std::string("all") : fmt::format("{}", fmt::join(solvers, ",")),
      tables_version, run.shard_index, run.shard_count, run.repetitions,
      formatNumber(run.min_time_ms), run.isolate ? "on" : "off", formatNumber(run.solve_timeout_s),
      run.solve_memory_mb);
}

int runRun(const RunCommandOptions& options) {
  RunOptions run;
  run.solvers = options.solvers;
  run.repetitions = options.repetitions;
  run.min_time_ms = options.min_time_ms;
  run.jobs = options.jobs;
  run.isolate = options.isolate == "on";
  run.solve_timeout_s = options.solve_timeout_s;
  run.solve_memory_mb =
      options.solve_memory_mb < 0 ? defaultWorkerMemoryMb() : options.solve_memory_mb;
  auto registry_or_error = makeSolverRegistry(options.external);
  if (!registry_or_error) {
    reportError(kCommand, registry_or_error.error());
    return kExitInputError;
  }
  const SolverRegistry& registry = **registry_or_error;
  for (const auto& text : options.assignments) {
    if (auto status = addParamOverride(registry, text, run); !status) {
      reportError(kCommand, status.error());
      return kExitInputError;
    }
  }
  for (const auto& text : options.sweeps) {
    if (auto status = addParamSweep(registry, text, run); !status) {
      reportError(kCommand, status.error());
      return kExitInputError;
    }
  }
  if (!options.complement.empty()) {
    if (auto status = addSweepComplement(registry, options.complement, run); !status) {
      reportError(kCommand, status.error());
      return kExitInputError;
    }
  }
  if (!options.shard.empty()) {
    if (auto status = parseShard(options.shard, run.shard_index, run.shard_count); !status) {
      reportError(kCommand, status.error());
      return kExitInputError;
    }
  }
  // The reference of the comparisons: one of the run's solvers.
  std::string reference = options.reference;
  if (reference.empty()) reference = options.solvers.empty() ? "composite" : options.solvers[0];
  const bool selected = options.solvers.empty()
                            ? registry.find(reference) != nullptr
                            : std::find(options.solvers.begin(), options.solvers.end(),
                                        reference) != options.solvers.end();
  if (!selected && !options.reference.empty()) {
    reportError(
        kCommand,
        fmt::format("--reference '{}': must be one of the run's solvers ({})", reference,
                    options.solvers.empty() ? fmt::format("{}", fmt::join(registry.names(), ", "))
                                            : fmt::format("{}", fmt::join(options.solvers, ", "))));
    return kExitInputError;
  }
  if (!selected) reference.clear();  // composite is not registered: the report picks the first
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
  // Rows are keyed by scenario name: two files of one name would give rows that cannot be told
  // apart.
  if (!corpus.duplicate_names.empty()) {
    for (const auto& duplicate : corpus.duplicate_names) reportError(kCommand, duplicate);
    reportError(kCommand, "nothing was run: rename the scenarios above, or leave a file out");
    return kExitInputError;
  }
  // A mistyped --corpus must not replace a good output directory with an empty run.
  if (corpus.scenarios.empty()) {
    reportError(kCommand,
                "no scenario could be loaded from the corpus; nothing was run or written");
    return kExitInputError;
  }
  // A sweep along PARAM + PARAM2 = 1 is run as a table file's sweep: its own tables.
  {
    std::vector<std::string> names;
    for (const auto& problem : corpus.scenarios) names.push_back(problem.name);
    const bool bounded_runs =
        registry.find("bounded-curvature") != nullptr &&
        (run.solvers.empty() || std::find(run.solvers.begin(), run.solvers.end(),
                                          "bounded-curvature") != run.solvers.end());
    for (auto& table : complementedSweepTables(run, names, bounded_runs)) {
      run.tables.push_back(std::move(table));
    }
  }
  auto report_options = parseFiguresOption(options.figures);
  if (!report_options) {
    reportError(kCommand, report_options.error());
    return kExitInputError;
  }
  const auto figure_details = parseFigureDetailsOption(options.figure_details);
  if (!figure_details) {
    reportError(kCommand, figure_details.error());
    return kExitInputError;
  }
  report_options->details = *figure_details;

  const std::filesystem::path out_dir =
      options.out.empty() ? defaultOutputDirectory() : std::filesystem::path(options.out);
  const std::filesystem::path journal_file = out_dir / kJournalFileName;
  // --set, --sweep and --external decide rows too: a resume must be asked with the same ones.
  const std::string row_options =
      journalOptions(run, tablesVersion(tables_dir)) +
      fmt::format("; set={}; sweep={}; external={}", fmt::join(options.assignments, ","),
                  fmt::join(options.sweeps, ","), fmt::join(options.external, ",")) +
      (options.complement.empty() ? "" : "; complement=" + options.complement);
  const JournalIdentity identity{corpus.version, row_options};
  // A journal left in --out is an unfinished run: a plain rerun would throw it away.
  std::error_code journal_ec;
  if (!options.resume && !options.fresh && std::filesystem::exists(journal_file, journal_ec)) {
    reportError(kCommand,
                fmt::format("--out {} holds an unfinished run (its journal {}): add --resume to "
                            "go on from it (same corpus and options), or --fresh to discard it "
                            "and start over; nothing was run",
                            out_dir.string(), journal_file.string()));
    return kExitInputError;
  }
  // From before the journal exists: a signal then already stops the run cleanly.
  StopOnSignals stop_on_signals;
  run.stop = &stop_requested;
  ResumedRows resumed;
  auto journal = options.resume ? RunJournal::resume(journal_file, identity, resumed)
                                : RunJournal::create(journal_file, identity);
  if (!journal) {
    reportError(kCommand, journal.error());
    return options.resume ? kExitInputError : kExitInternalError;
  }
  if (options.resume) run.resumed = &resumed;
  bool journal_failed = false;

  Expected<RunOutput> output = Error{""};
  {
    ProgressLine progress(
        *parseProgressMode(options.progress), ::isatty(STDERR_FILENO) == 1,
        std::chrono::milliseconds(std::lround(options.progress_interval_s * 1e3)));
    run.activity = [&](const PassActivity& now) {
      progress.activity(now.phase, now.scenario, now.solver, now.seconds_left);
    };
    output = runBench(
        registry, corpus.scenarios, run,
        [&](std::string_view phase, std::size_t done, std::size_t total) {
          progress.update(phase, done, total);
        },
        [&](std::string_view phase, const ResultRow& row) {
          journal_failed |= !journal->append(phase, row);
        });
  }
  if (journal_failed) {
    reportError(kCommand, "writing the journal " + journal_file.string() +
                              " failed: an interrupted run could not be resumed fully");
  }
  if (!output) {
    reportError(kCommand, output.error());
    std::error_code ignored;
    if (!options.resume) std::filesystem::remove(journal_file, ignored);  // nothing ran
    return kExitInputError;
  }
  if (output->interrupted) {
    const int signal_number = stop_signal == 0 ? SIGINT : static_cast<int>(stop_signal);
    reportError(
        kCommand,
        fmt::format("stopped by {}: the rows finished so far are in {}; `smoothbench run "
                    "--resume` with the same options goes on from there",
                    signal_number == SIGTERM ? "SIGTERM" : "SIGINT", journal_file.string()));
    return 128 + signal_number;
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
  results.header.solvers = selectedSolverEntries(registry, run.solvers);
  results.header.reference = reference;
  results.rows = std::move(output->rows);

  // A shard holds part of the corpus: its report would be partial, so merge writes it.
  const bool with_report = !options.no_report && options.shard.empty();
  auto summary = writeRunOutputs(results, run.tables, out_dir, with_report, *report_options);
  if (!summary) {
    reportError(kCommand, summary.error());
    return kExitInternalError;
  }
  // The results are written: the journal has served (a later --resume finds nothing to resume).
  std::error_code ignored;
  std::filesystem::remove(journal_file, ignored);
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
  command->add_option("--reference", options->reference,
                      "The solver every comparison of the report is made against; default: the "
                      "first of --solvers, else composite");
  command->add_option("--out", options->out, "Output directory; default: reports/latest")
      ->check(CLI::Validator(checkOutDirectory, "DIR"));
  command->add_option("--tables", options->tables,
                      "Table definitions directory; default: the source tree's data/tables");
  command->add_flag("--no-tables", options->no_tables, "Run no table rows");
  command->add_flag("--no-report", options->no_report, "Write the results files only");
  command
      ->add_option("--repetitions", options->repetitions,
                   "Minimum timing samples per row (default 6: the fewest with a 95% interval of the median; "
                   "fewer leave time_ci_low_us/high_us empty); 0 = quality only, no timing")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--min-time-ms", options->min_time_ms,
                   "Minimum measured time per row, milliseconds (default 2)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--jobs", options->jobs,
                   "Worker processes (--isolate on) or threads (off) of the quality pass; timing "
                   "is serial")
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            // CLI11's PositiveNumber would print its bound (a 309-digit double) on 0.
            try {
              std::size_t used = 0;
              const long jobs = std::stol(value, &used);
              if (used == value.size() && jobs >= 1 && jobs <= 4096) return {};
            } catch (const std::exception&) {
            }
            return value + " is not a whole number of jobs from 1 to 4096";
          },
          "1..4096"));
  command
      ->add_option("--progress", options->progress,
                   "Progress line on stderr: auto (in place on a terminal, a line every "
                   "--progress-interval otherwise), always (lines), never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  command
      ->add_option(
          "--progress-interval", options->progress_interval_s,
          "SECONDS between the progress lines of a log (default 10); each line: done/total "
          "rows, time of the pass, ETA, the scenario and solver at work")
      ->check(CLI::Range(0.01, 86400.0));
  command->add_option("--figures", options->figures, figuresOptionHelp());
  command->add_option("--figure-details", options->figure_details, figureDetailsOptionHelp());
  command
      ->add_option("--isolate", options->isolate,
                   "on (default): each solve in a worker process, so a crash, hang or memory "
                   "blow-up is a result row; off: in this process (for debugging)")
      ->check(CLI::IsMember({"on", "off"}));
  command
      ->add_option("--solve-timeout", options->solve_timeout_s,
                   "SECONDS of wall time for one solve and its measurement (isolated; default "
                   "300), then the row is time_limit")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--solve-memory-mb", options->solve_memory_mb,
                   "MB of address space of a worker process (isolated; default half the "
                   "machine's memory; 0 = no limit), then the row is memory_limit")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--shard", options->shard,
                      "K/N: run only scenarios whose index (in name order) is K-1 mod N");
  command->add_flag("--resume", options->resume,
                    "Continue the interrupted run whose journal is in --out (same corpus and "
                    "options, else refused); rows already finished are not run again");
  command
      ->add_flag("--fresh", options->fresh,
                 "Start over in an --out that holds an unfinished run, discarding its journal "
                 "(without --resume or --fresh, run refuses such a directory)")
      ->excludes("--resume");
  command
      ->add_option("--set", options->assignments,
                   "SOLVER.PARAM=VALUE, repeatable: that value in every scenario-setting and "
                   "sweep row of SOLVER (table rows keep their table's), e.g. --set "
                   "composite.w3=0.1")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command
      ->add_option("--sweep", options->sweeps,
                   "SOLVER.PARAM=a,b,c or SOLVER.PARAM=START:STOP:STEP, repeatable: one more row "
                   "of SOLVER per value and scenario, setting label sweep:PARAM=VALUE. During the "
                   "sweep the other parameters (e.g. w2 when w1 is swept) are those of the "
                   "scenario's first setting, then the --set values; with --complement, see there")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option(
      "--complement", options->complement,
      "SOLVER.PARAM2 with --sweep SOLVER.PARAM=...: PARAM2 = 1 - PARAM at each point (e.g. "
      "--sweep composite.w1=0:1:0.1 --complement composite.w2, a sweep along w1 + w2 = 1). The "
      "sweep is then run as a table file's: table cli-sweep over every scenario (other "
      "parameters: the solver's defaults, then the --set values), the trade-off figure, the "
      "frontier (bounded-curvature at each point's max curvature, when that solver runs) and "
      "table cli-frontier");
  addExternalOption(command, options->external);
  command->callback([options, &exit_code] { exit_code = runRun(*options); });
}

}  // namespace smoothbench
