#include "bench/run/runner.hpp"

#include "bench/run/quality_pass.hpp"
#include "bench/run/timing_pass.hpp"
#include "bench/run/work_list.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

Status checkOptions(const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    return Error{"shard " + std::to_string(options.shard_index) + "/" +
                 std::to_string(options.shard_count) + ": must be K/N with 1 <= K <= N"};
  }
  if (options.jobs < 1) return Error{"--jobs " + std::to_string(options.jobs) + ": must be >= 1"};
  if (options.repetitions < 0) {
    return Error{"--repetitions " + std::to_string(options.repetitions) + ": must be >= 0"};
  }
  if (!(options.solve_timeout_s > 0.0)) {
    return Error{"--solve-timeout " + formatNumber(options.solve_timeout_s) + ": must be > 0"};
  }
  if (options.solve_memory_mb < 0) {
    return Error{"--solve-memory-mb " + std::to_string(options.solve_memory_mb) +
                 ": must be >= 0 (0: no limit)"};
  }
  return okStatus();
}

}  // namespace

Expected<RunOutput> runBench(const SolverRegistry& registry, const std::vector<Problem>& scenarios,
                             const RunOptions& options, const RunProgress& progress,
                             const RowFinished& row_finished) {
  if (auto status = checkOptions(options); !status) return Error{status.error()};
  auto work = buildWorkList(registry, scenarios, options);
  if (!work) return Error{work.error()};
  runQualityPass(*work, options, progress, row_finished);
  if (options.resumed) {
    // Rows the timing pass finished before the interruption: their timing (or changed status).
    const ResumedRowIndex timed(&options.resumed->timed);
    for (auto& item : work->items) {
      if (item.dropped || !item.row) continue;
      if (const ResultRow* done = timed.find(item, *work)) item.row = *done;
    }
  }
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  if (options.repetitions > 0 && !stopped()) {
    runTimingPass(*work, options, progress, row_finished);
  }
  RunOutput output;
  output.interrupted = stopped();
  output.notes = std::move(work->notes);
  for (auto& item : work->items) {
    if (item.row && !item.dropped) output.rows.push_back(std::move(*item.row));
  }
  return output;
}

}  // namespace smoothbench
