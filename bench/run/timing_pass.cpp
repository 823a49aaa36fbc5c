#include "bench/run/timing_pass.hpp"

#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <poll.h>
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <new>
#include <sstream>
#include <string>

#include "bench/io/median.hpp"
#include "bench/io/median_interval.hpp"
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
  double last_batch_seconds = 0.0;  // the latest batch's time (for the estimate of time left)
  bool done = false;                // timed, or given up (its worker died)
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

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// Hooks of the timing loop: before and after each batch of row r, and when row r's samples are
// complete.
struct TimingHooks {
  std::function<void(std::size_t)> before_batch = [](std::size_t) {};
  std::function<void()> after_batch = [] {};
  std::function<void(std::size_t)> finished;
  std::function<bool()> stopped = [] { return false; };
  /// At the start of each round: the estimated seconds of measuring left.
  std::function<void(double)> estimate = [](double) {};
};

// Seconds of measuring left if every unfinished row's batches keep their latest time: each needs
// samples until it has `min_samples` of them and `min_seconds` of measured time.
double secondsLeft(const std::vector<TimedRow>& rows, std::size_t min_samples, double min_seconds) {
  double left = 0.0;
  for (const auto& row : rows) {
    if (row.done || row.last_batch_seconds <= 0.0) continue;
    const double have = static_cast<double>(row.per_solve_us.size());
    const double by_count = static_cast<double>(min_samples) - have;
    const double by_time = std::ceil((min_seconds - row.measured_seconds) / row.last_batch_seconds);
    left += std::max({by_count, by_time, 1.0}) * row.last_batch_seconds;
  }
  return left;
}

// The loop of kTimingMethod over the rows not done yet.
void timeRows(std::vector<TimedRow>& rows, int repetitions, double min_time_ms,
              const TimingHooks& hooks) {
  const auto measure = [&](std::size_t r) {
    hooks.before_batch(r);
    const double seconds = batchSeconds(rows[r]);
    rows[r].last_batch_seconds = seconds;
    hooks.after_batch();
    return seconds;
  };
  // Warm-up and calibration in one: double each row's batch until a batch is long enough to time.
  for (std::size_t r = 0; r < rows.size() && !hooks.stopped(); ++r) {
    if (rows[r].done) continue;
    while (measure(r) < kMinSampleSeconds && rows[r].batch < kMaxBatch) rows[r].batch *= 2;
  }
  const auto min_samples = static_cast<std::size_t>(std::max(repetitions, 1));
  const double min_seconds = std::max(0.0, min_time_ms) * 1e-3;
  // Rounds: one sample of every unfinished row, in work-list order.
  for (bool any_left = true; any_left && !hooks.stopped();) {
    any_left = false;
    hooks.estimate(secondsLeft(rows, min_samples, min_seconds));
    for (std::size_t r = 0; r < rows.size() && !hooks.stopped(); ++r) {
      TimedRow& row = rows[r];
      if (row.done) continue;
      const double seconds = measure(r);
      row.measured_seconds += seconds;
      row.per_solve_us.push_back(seconds * 1e6 / static_cast<double>(row.batch));
      if (row.per_solve_us.size() >= min_samples && row.measured_seconds >= min_seconds) {
        row.done = true;
        hooks.finished(r);
      } else {
        any_left = true;
      }
    }
  }
}

void storeTiming(ResultRow& result, const SolveTiming& timing) {
  result.time_median_us = timing.median_us;
  result.time_min_us = timing.min_us;
  result.time_max_us = timing.max_us;
  result.repetitions = timing.samples;
  result.time_ci_low_us = timing.ci_low_us;
  result.time_ci_high_us = timing.ci_high_us;
}

// An interval bound in a worker's message: hex float, or "-" for none.
std::string boundText(const std::optional<double>& bound) {
  return bound ? fmt::format("{:a}", *bound) : std::string("-");
}
std::optional<double> boundValue(const std::string& text) {
  if (text == "-") return std::nullopt;
  return std::strtod(text.c_str(), nullptr);
}

// What the worker is timing, shared with the parent (MAP_SHARED): the row, and when its current
// batch started (steady_clock nanoseconds; 0 between batches).
struct TimingActivity {
  std::atomic<long> row{-1};
  std::atomic<long long> batch_start_ns{0};
  std::atomic<long long> ms_left{-1};  // TimingHooks::estimate, milliseconds; -1: not yet known
};

// Tells options.activity which row is being timed.
void reportActivity(const RunOptions& options, const TimedRow& row, double seconds_left) {
  if (options.activity) {
    options.activity({"timing", row.problem->name, row.solver->name(), seconds_left});
  }
}

// The timing loop in one worker process, the parent asleep in poll() but for a wake-up every
// 0.1 s to check the limits, and for each finished row (its timing sent as one message). A
// worker that dies, or whose batch passes --solve-timeout or whose resident size passes
// --solve-memory-mb, fails the row it was timing; a fresh worker then times the rows left (from
// the start: their samples died with the worker).
void timeRowsIsolated(std::vector<TimedRow>& rows, const RunOptions& options,
                      const std::function<void(std::size_t)>& finished,
                      const std::function<void(std::size_t, const Completion&)>& failed) {
  void* shared = ::mmap(nullptr, sizeof(TimingActivity), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      rows[r].done = true;
      failed(r, {r, "crashed", "could not map memory shared with a timing worker", ""});
    }
    return;
  }
  auto* activity = new (shared) TimingActivity;
  const WorkerLimits limits{options.solve_timeout_s, options.solve_memory_mb};
  const auto timeout_ns = static_cast<long long>(options.solve_timeout_s * 1e9);
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  // The row a death is charged to: the one being timed (the first left if none had started).
  const auto blame = [&](Completion death) {
    long r = activity->row.load();
    if (r < 0 || rows[static_cast<std::size_t>(r)].done) {
      r = static_cast<long>(
          std::find_if(rows.begin(), rows.end(), [](const TimedRow& row) { return !row.done; }) -
          rows.begin());
    }
    const auto index = static_cast<std::size_t>(r);
    rows[index].done = true;
    death.task = index;
    failed(index, death);
  };
  const auto rows_left = [&] {
    return std::any_of(rows.begin(), rows.end(), [](const TimedRow& row) { return !row.done; });
  };
  while (rows_left() && !stopped()) {
    activity->row.store(-1);
    activity->batch_start_ns.store(0);
    auto worker = forkWorker(limits, [&](int socket) {
      TimingHooks hooks;
      hooks.before_batch = [&](std::size_t r) {
        activity->row.store(static_cast<long>(r));
        activity->batch_start_ns.store(nowNs());
      };
      hooks.after_batch = [&] { activity->batch_start_ns.store(0); };
      hooks.estimate = [&](double seconds) {
        activity->ms_left.store(static_cast<long long>(seconds * 1e3));
      };
      hooks.finished = [&](std::size_t r) {
        const SolveTiming timing = summarizeSamples(rows[r].per_solve_us);
        sendFrame(socket, fmt::format("{} {:a} {:a} {:a} {} {} {}", r, timing.median_us,
                                      timing.min_us, timing.max_us, timing.samples,
                                      boundText(timing.ci_low_us), boundText(timing.ci_high_us)));
      };
      // One untimed solve of each row first, as the quality pass did in process: the pages a
      // solve writes become this worker's own (copy-on-write) before anything is timed.
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (rows[r].done) continue;
        hooks.before_batch(r);
        Result result = rows[r].solver->solve(*rows[r].problem, *rows[r].item->values);
        benchmark::DoNotOptimize(result);
        hooks.after_batch();
      }
      timeRows(rows, options.repetitions, options.min_time_ms, hooks);
      sendFrame(socket, "end");
    });
    if (!worker) {
      blame({0, "crashed", "could not start a worker process", ""});
      continue;
    }
    for (;;) {
      if (const long r = activity->row.load(); r >= 0) {
        const long long ms_left = activity->ms_left.load();
        reportActivity(options, rows[static_cast<std::size_t>(r)],
                       ms_left < 0 ? -1.0 : static_cast<double>(ms_left) * 1e-3);
      }
      pollfd ready{worker->socket, POLLIN, 0};
      if (::poll(&ready, 1, 100) > 0) {
        std::string message;
        if (!readFrame(worker->socket, message)) {
          blame(describeDeath(endWorker(*worker), limits));
          break;
        }
        if (message == "end") {
          endWorker(*worker);
          break;
        }
        std::istringstream fields(message);
        std::size_t r = 0;
        std::string median, min, max, ci_low, ci_high;
        SolveTiming timing;
        fields >> r >> median >> min >> max >> timing.samples >> ci_low >> ci_high;
        timing.median_us = std::strtod(median.c_str(), nullptr);
        timing.min_us = std::strtod(min.c_str(), nullptr);
        timing.max_us = std::strtod(max.c_str(), nullptr);
        timing.ci_low_us = boundValue(ci_low);
        timing.ci_high_us = boundValue(ci_high);
        rows[r].done = true;
        storeTiming(*rows[r].item->row, timing);
        finished(r);
        continue;
      }
      if (stopped()) {
        endWorker(*worker);
        break;
      }
      const long long started = activity->batch_start_ns.load();
      if (started != 0 && nowNs() - started > timeout_ns) {
        endWorker(*worker);
        blame({0, "time_limit",
               fmt::format("killed after the time limit of {:g} s (--solve-timeout) for one batch",
                           options.solve_timeout_s),
               ""});
        break;
      }
      if (const long resident = residentMb(worker->pid);
          options.solve_memory_mb > 0 && resident > options.solve_memory_mb) {
        endWorker(*worker);
        blame({0, "memory_limit",
               fmt::format("killed at {} MiB resident, over the limit of {} MiB "
                           "(--solve-memory-mb)",
                           resident, options.solve_memory_mb),
               ""});
        break;
      }
    }
  }
  activity->~TimingActivity();
  ::munmap(shared, sizeof(TimingActivity));
}

}  // namespace

SolveTiming summarizeSamples(std::vector<double> per_solve_us) {
  SolveTiming timing;
  timing.samples = static_cast<int>(per_solve_us.size());
  if (per_solve_us.empty()) return timing;
  const auto [min, max] = std::minmax_element(per_solve_us.begin(), per_solve_us.end());
  timing.min_us = *min;
  timing.max_us = *max;
  if (const auto interval = medianInterval(per_solve_us)) {
    timing.ci_low_us = interval->low;
    timing.ci_high_us = interval->high;
  }
  timing.median_us = *median(std::move(per_solve_us));
  return timing;
}

void runTimingPass(WorkList& work, const RunOptions& options, const RunProgress& progress,
                   const RowFinished& row_finished) {
  std::vector<TimedRow> rows;
  for (auto& item : work.items) {
    if (item.dropped || !item.row || !item.values || item.row->status != "ok") continue;
    if (!item.timed) continue;                // a table row kept for its metrics only
    if (item.row->repetitions > 0) continue;  // timed before (a resumed run)
    TimedRow row;
    row.item = &item;
    row.solver = work.solvers[item.solver];
    row.problem = work.scenarios[item.scenario];
    rows.push_back(std::move(row));
  }
  PassProgress counter(progress, "timing", rows.size());
  const auto finished = [&](std::size_t r) {
    counter.rowDone();
    if (row_finished) row_finished("timing", *rows[r].item->row);
  };
  if (options.isolate) {
    timeRowsIsolated(rows, options, finished, [&](std::size_t r, const Completion& death) {
      ResultRow& result = *rows[r].item->row;
      result.status = death.status;
      result.message =
          death.message + " while being timed (its one solve in the quality pass had status ok)";
      result.metrics.reset();
      finished(r);
    });
    return;
  }
  TimingHooks hooks;
  double seconds_left = -1.0;
  hooks.estimate = [&](double seconds) { seconds_left = seconds; };
  // At most ten times a second (as the isolated parent wakes), to keep the loop between batches
  // short.
  Clock::time_point reported{};
  hooks.before_batch = [&](std::size_t r) {
    if (!options.activity) return;
    const auto now = Clock::now();
    if (now - reported < std::chrono::milliseconds(100)) return;
    reported = now;
    reportActivity(options, rows[r], seconds_left);
  };
  hooks.finished = [&](std::size_t r) {
    storeTiming(*rows[r].item->row, summarizeSamples(rows[r].per_solve_us));
    finished(r);
  };
  hooks.stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  timeRows(rows, options.repetitions, options.min_time_ms, hooks);
}

}  // namespace smoothbench
