// The timing pass: after the quality pass, on one thread with nothing else running, every row
// whose status is ok (and whose work item is timed: not a table row with "timed": false) is timed
// around Solver::solve() alone (problem loading, parameter checks and metrics are outside), as
// kTimingMethod says. The rows are interleaved, so that the times of different rows (the report's
// speed-up ratios) are taken over the same minutes of a drifting machine, not minutes apart.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "bench/run/run_options.hpp"
#include "bench/run/work_list.hpp"

namespace smoothbench {

inline constexpr std::string_view kTimingMethod =
    "std::chrono::steady_clock around solve() only, one solve at a time on one thread after the "
    "quality pass, the result kept from the optimizer by benchmark::DoNotOptimize; per row, "
    "warm-up and calibration: solves in batches of 1, 2, 4, ... until one batch takes >= 20 us "
    "(that batch size b is then kept, so a sample is never shorter than ~20 us, far above the "
    "clock's resolution and read cost); then rounds over all rows, one sample of b solves of each "
    "row per round (rows interleaved, so their times are taken over the same period), until every "
    "row has at least `repetitions` samples and at least min_time of measured time; "
    "time_median_us/min/max are per-solve times (sample / b) over the samples (median of an even "
    "count: mean of the two middle ones), repetitions = number of samples; time_ci_low_us/high_us "
    "= a distribution-free 95% confidence interval of the median from the samples' order "
    "statistics (bench/io/median_interval.hpp; empty below 6 samples); rows that are not ok are "
    "not timed";

struct SolveTiming {
  double median_us = 0.0;
  double min_us = 0.0;
  double max_us = 0.0;
  int samples = 0;
  // The 95 % interval of the median (bench/io/median_interval.hpp); empty below 6 samples.
  std::optional<double> ci_low_us, ci_high_us;
};

/// Median, minimum, maximum, count and the median's 95 % interval of per-solve sample times
/// (microseconds; non-empty).
SolveTiming summarizeSamples(std::vector<double> per_solve_us);

/// Times every ok row of `work` that was solved (item.values) and not yet timed (repetitions 0),
/// and stores the timing columns; options.repetitions >= 1. Isolated (options.isolate), the whole
/// loop runs in one worker process (bench/run/worker_pool.hpp), after one untimed solve of each
/// row (its copy-on-write pages made its own), so samples follow each other as in process; the
/// parent sleeps in poll(), waking every 0.1 s to check the limits and for each finished row (one
/// message). --solve-timeout then bounds one batch. A worker that dies or passes a limit changes
/// the status of the row it was timing (crashed, time_limit, memory_limit; metrics dropped), and a
/// fresh worker times the rows left from their start.
void runTimingPass(WorkList& work, const RunOptions& options, const RunProgress& progress,
                   const RowFinished& row_finished);

}  // namespace smoothbench
