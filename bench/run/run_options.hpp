// What a bench run is asked to do, and how it reports progress.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {

/// Rows of an interrupted run, read from its journal (bench/run/run_journal.hpp): the quality
/// rows, and the rows the timing pass finished (with their timing columns, or a changed status).
struct ResumedRows {
  std::vector<ResultRow> quality;
  std::vector<ResultRow> timed;
};

/// `--sweep SOLVER.PARAM=a,b,c` (bench/run/param_overrides.hpp): one extra row per value.
struct ParamSweep {
  std::string solver;
  std::string param;
  std::vector<ParamValue> values;  // typed as the parameter's spec says, in the order given
  /// `--complement SOLVER.PARAM2`: PARAM2 = 1 − the swept value at each point ("" = none). Such a
  /// sweep is run as tables (complementedSweepTables), not as "sweep:" rows.
  std::string complement;
  std::string text;  // the --sweep text as given, for titles
};

/// `--set SOLVER.PARAM=VALUE` values by solver name.
using ParamOverrides = std::map<std::string, ParamSettings, std::less<>>;

/// What a pass is doing now, for a progress line (RunOptions::activity).
struct PassActivity {
  std::string_view phase;  // "quality" or "timing"
  std::string_view scenario;
  std::string_view solver;
  /// Estimated seconds left of the pass, when the pass can tell (the timing pass, whose rows all
  /// finish in its last rounds); negative when it cannot (the progress line then estimates from
  /// the rows done).
  double seconds_left = -1.0;
};

struct RunOptions {
  /// Solver names to run; empty means every solver of the registry.
  std::vector<std::string> solvers;
  /// Minimum number of timing samples per row; 0 means quality only (no timing columns).
  int repetitions = 6;
  /// Minimum measured time per row, milliseconds.
  double min_time_ms = 2.0;
  /// Worker threads of the quality pass (>= 1).
  int jobs = 1;
  /// Shard K of N (1 <= K <= N): only scenarios whose index in name order is ≡ K−1 (mod N).
  int shard_index = 1;
  int shard_count = 1;
  /// Table definitions whose rows are added to the work list.
  std::vector<TableDefinition> tables;
  /// Solves (and their measurement) in worker processes (bench/run/worker_pool.hpp): a crash,
  /// a solve past `solve_timeout_s` or over `solve_memory_mb` becomes a row with status crashed,
  /// time_limit or memory_limit. Off: in the runner's own process (threads for `jobs`), where
  /// neither limit applies. The caller must not have started threads when isolation is on.
  bool isolate = false;
  /// Wall time of one solve and its measurement in a worker, seconds (> 0).
  double solve_timeout_s = 300.0;
  /// Address space of a worker process, MiB; 0 = no limit.
  long solve_memory_mb = 0;
  /// When set and true, the run stops as soon as it can: no new solve starts, running workers are
  /// killed, rows not finished are left out (RunOutput::interrupted). Set from a signal handler.
  const std::atomic<bool>* stop = nullptr;
  /// A resumed run: rows already made, matched to work items by (scenario, solver, setting label),
  /// are taken as they are instead of being solved (or timed) again.
  const ResumedRows* resumed = nullptr;
  /// `--set SOLVER.PARAM=VALUE`, by solver name: values that replace the scenario's in every
  /// scenario-setting and sweep row of that solver, not in table rows
  /// (bench/run/param_overrides.hpp).
  ParamOverrides overrides;
  /// `--sweep`: extra rows, in the order given.
  std::vector<ParamSweep> sweeps;
  /// Told what the passes are doing (may be empty): the row being solved or timed and, in the
  /// timing pass, an estimate of the time left; about ten times a second while a pass runs (a
  /// progress line prints from it: the runner starts no thread for it). Called from the thread
  /// that runs the pass, or from the quality pass's threads (isolation off): the callee
  /// serializes.
  std::function<void(const PassActivity&)> activity;
};

/// Called when a pass starts (done 0) and as rows finish; `phase` is "quality" or "timing", `done`
/// and `total` count result rows
/// (quality: every row of the run, `total` shrinking when a derived table row turns out to be a
/// duplicate; timing: the ok rows). Calls are serialized.
using RunProgress =
    std::function<void(std::string_view phase, std::size_t done, std::size_t total)>;

/// Called with each row as it is finished: phase "quality" when the quality pass has made it,
/// "timing" when the timing pass has filled its timing columns (or changed its status: a worker
/// that died while the row was timed). Calls are serialized.
using RowFinished = std::function<void(std::string_view phase, const ResultRow& row)>;

}  // namespace smoothbench
