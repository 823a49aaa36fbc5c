#include "bench/run/timing_pass.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "bench/io/median.hpp"
#include "bench/run/pass_progress.hpp"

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

void runTimingPass(WorkList& work, int repetitions, double min_time_ms,
                   const RunProgress& progress) {
  std::vector<TimedRow> rows;
  for (auto& item : work.items) {
    if (item.dropped || !item.row || !item.values || item.row->status != "ok") continue;
    TimedRow row;
    row.item = &item;
    row.solver = work.solvers[item.solver];
    row.problem = work.scenarios[item.scenario];
    rows.push_back(std::move(row));
  }
  PassProgress counter(progress, "timing", rows.size());
  // Warm-up and calibration in one: double each row's batch until a batch is long enough to time.
  for (auto& row : rows) {
    while (batchSeconds(row) < kMinSampleSeconds && row.batch < kMaxBatch) row.batch *= 2;
  }
  const auto min_samples = static_cast<std::size_t>(std::max(repetitions, 1));
  const double min_seconds = std::max(0.0, min_time_ms) * 1e-3;
  const auto finished = [&](const TimedRow& row) {
    return row.per_solve_us.size() >= min_samples && row.measured_seconds >= min_seconds;
  };
  // Rounds: one sample of every unfinished row, in work-list order.
  for (bool any_left = !rows.empty(); any_left;) {
    any_left = false;
    for (auto& row : rows) {
      if (finished(row)) continue;
      const double seconds = batchSeconds(row);
      row.measured_seconds += seconds;
      row.per_solve_us.push_back(seconds * 1e6 / static_cast<double>(row.batch));
      if (finished(row)) {
        const SolveTiming timing = summarizeSamples(row.per_solve_us);
        ResultRow& result = *row.item->row;
        result.time_median_us = timing.median_us;
        result.time_min_us = timing.min_us;
        result.time_max_us = timing.max_us;
        result.repetitions = timing.samples;
        counter.rowDone();
      } else {
        any_left = true;
      }
    }
  }
}

}  // namespace smoothbench
