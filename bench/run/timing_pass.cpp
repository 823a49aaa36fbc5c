#include "bench/run/timing_pass.hpp"

#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include "bench/io/median.hpp"
#include "bench/run/pass_progress.hpp"
#include "bench/run/worker_pool.hpp"

namespace smoothbench {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kMinSampleSeconds = 20e-6;
constexpr long kMaxBatch = 1L << 30;

// One timed row: what to solve, the batch size, and the samples so far.
struct TimedRow {
  WorkItem* item = nullptr;
  const Solver* solver = nullptr;
  const Problem* problem = nullptr;
  long batch = 1;
  std::vector<double> per_solve_us;
  double measured_seconds = 0.0;
  bool failed = false;  // its worker died: no timing
};

double batchSeconds(const TimedRow& row) {
  const ParamValues& params = *row.item->values;
  const auto start = Clock::now();
  for (long i = 0; i < row.batch; ++i) {
    Result result = row.solver->solve(*row.problem, params);
    benchmark::DoNotOptimize(result);  // the optimizer may not drop a solve whose result is unused
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Times batches, in this process or in a worker process; a batch whose worker died ends its row's
// timing with the death's status.
class BatchTimer {
 public:
  BatchTimer(std::vector<TimedRow>& rows, const RunOptions& options) {
    if (!options.isolate) return;
    pool_ = std::make_unique<WorkerPool>(
        1, WorkerLimits{options.solve_timeout_s, options.solve_memory_mb},
        [&rows](std::string_view request) {
          std::size_t index = 0;
          long batch = 1;
          std::sscanf(std::string(request).c_str(), "%zu %ld", &index, &batch);
          TimedRow& row = rows[index];
          row.batch = batch;
          return fmt::format("{:a}", batchSeconds(row));
        });
  }

  /// Seconds of one batch of rows[index]; empty when the worker died (the row's status is then
  /// changed, its metrics dropped, and the row is not timed further).
  std::optional<double> seconds(std::vector<TimedRow>& rows, std::size_t index) {
    TimedRow& row = rows[index];
    if (!pool_) return batchSeconds(row);
    pool_->submit(index, fmt::format("{} {}", index, row.batch));
    for (;;) {
      for (const Completion& done : pool_->wait(std::chrono::milliseconds(100))) {
        if (done.status.empty()) return std::strtod(done.reply.c_str(), nullptr);
        ResultRow& result = *row.item->row;
        result.status = done.status;
        result.message =
            done.message + " while being timed (its one solve in the quality pass had status ok)";
        result.metrics.reset();
        row.failed = true;
        return std::nullopt;
      }
    }
  }

 private:
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace

SolveTiming summarizeSamples(std::vector<double> per_solve_us) {
  SolveTiming timing;
  timing.samples = static_cast<int>(per_solve_us.size());
  if (per_solve_us.empty()) return timing;
  const auto [min, max] = std::minmax_element(per_solve_us.begin(), per_solve_us.end());
  timing.min_us = *min;
  timing.max_us = *max;
  timing.median_us = *median(std::move(per_solve_us));
  return timing;
}

void runTimingPass(WorkList& work, const RunOptions& options, const RunProgress& progress,
                   const RowFinished& row_finished) {
  std::vector<TimedRow> rows;
  for (auto& item : work.items) {
    if (item.dropped || !item.row || !item.values || item.row->status != "ok") continue;
    if (item.row->repetitions > 0) continue;  // timed before (a resumed run)
    TimedRow row;
    row.item = &item;
    row.solver = work.solvers[item.solver];
    row.problem = work.scenarios[item.scenario];
    rows.push_back(std::move(row));
  }
  PassProgress counter(progress, "timing", rows.size());
  BatchTimer timer(rows, options);
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  const auto give_up = [&](TimedRow& row) {
    counter.rowDone();
    if (row_finished) row_finished("timing", *row.item->row);
  };
  // Warm-up and calibration in one: double each row's batch until a batch is long enough to time.
  for (std::size_t r = 0; r < rows.size() && !stopped(); ++r) {
    for (;;) {
      const auto seconds = timer.seconds(rows, r);
      if (!seconds) {
        give_up(rows[r]);
        break;
      }
      if (*seconds >= kMinSampleSeconds || rows[r].batch >= kMaxBatch) break;
      rows[r].batch *= 2;
    }
  }
  const auto min_samples = static_cast<std::size_t>(std::max(options.repetitions, 1));
  const double min_seconds = std::max(0.0, options.min_time_ms) * 1e-3;
  const auto finished = [&](const TimedRow& row) {
    return row.failed ||
           (row.per_solve_us.size() >= min_samples && row.measured_seconds >= min_seconds);
  };
  // Rounds: one sample of every unfinished row, in work-list order.
  for (bool any_left = !rows.empty(); any_left && !stopped();) {
    any_left = false;
    for (std::size_t r = 0; r < rows.size() && !stopped(); ++r) {
      TimedRow& row = rows[r];
      if (finished(row)) continue;
      const auto seconds = timer.seconds(rows, r);
      if (!seconds) {
        give_up(row);
        continue;
      }
      row.measured_seconds += *seconds;
      row.per_solve_us.push_back(*seconds * 1e6 / static_cast<double>(row.batch));
      if (finished(row)) {
        const SolveTiming timing = summarizeSamples(row.per_solve_us);
        ResultRow& result = *row.item->row;
        result.time_median_us = timing.median_us;
        result.time_min_us = timing.min_us;
        result.time_max_us = timing.max_us;
        result.repetitions = timing.samples;
        counter.rowDone();
        if (row_finished) row_finished("timing", result);
      } else {
        any_left = true;
      }
    }
  }
}

}  // namespace smoothbench
