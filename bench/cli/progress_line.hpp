// The `run` progress line on stderr (`--progress auto|always|never`).
//
// auto (default): on a terminal one line rewritten in place at most every 0.2 s; otherwise (a log
// file, a CI job) one complete line at the start of each pass, every `--progress-interval`
// seconds (10 by default) while it runs, whether or not a row finished meanwhile, and at its end,
// so a batch log shows that the run is alive without being flooded. always: complete lines as for
// a log, on a terminal too. never: silent. The counts are result rows, the unit of the final
// summary: the quality pass counts every row the run will write, the timing pass the rows it times
// (those whose status is ok). A line while a pass runs:
//
//   smoothbench run: quality 12/40 rows, 31 s, ETA 1 min 12 s, now paper-ex1 / composite
//
// (elapsed time of the pass; ETA from the rows done so far, or the timing pass's own estimate,
// "ETA unknown" before there is either; the scenario and solver of the row being solved or timed
// last); at a pass's end: "smoothbench run: quality 40/40 rows, done in 1 min 40 s".
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace smoothbench {

enum class ProgressMode { kAuto, kAlways, kNever };

/// Parses "auto" | "always" | "never"; empty when it is none of them.
std::optional<ProgressMode> parseProgressMode(std::string_view text);

/// "45 s", "3 min 20 s", "2 h 05 min".
std::string formatDuration(double seconds);

class ProgressLine {
 public:
  /// `stderr_is_terminal` decides the auto mode (pass isatty(STDERR_FILENO)); `interval` is the
  /// period of the lines of a log; `out` where they go (stderr).
  ProgressLine(ProgressMode mode, bool stderr_is_terminal,
               std::chrono::milliseconds interval = std::chrono::seconds(10),
               std::FILE* out = stderr);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Rows done of a pass. Thread-safe.
  void update(std::string_view phase, std::size_t done, std::size_t total);
  /// The row of pass `phase` being solved or timed now, and the pass's own estimate of its seconds
  /// left (negative: none). The passes call it about ten times a second (RunOptions::activity): it
  /// prints the periodic line when one is due (no thread of its own: an isolated run forks its
  /// workers, and may not have started threads). Thread-safe.
  void activity(std::string_view phase, std::string_view scenario, std::string_view solver,
                double seconds_left);
  /// Ends an in-place line with a newline (called by the destructor).
  void finish();

 private:
  enum class Style { kSilent, kInPlace, kLines };
  using Clock = std::chrono::steady_clock;
  void print(Clock::time_point now);  // mutex_ held

  Style style_;
  std::chrono::milliseconds interval_;
  std::FILE* out_;
  std::mutex mutex_;
  bool shown_ = false;
  std::string phase_;
  std::size_t done_ = 0;
  std::size_t total_ = 0;
  Clock::time_point phase_start_{};
  Clock::time_point last_{};
  std::string scenario_;
  std::string solver_;
  double estimate_s_ = -1.0;  // the pass's own estimate of seconds left, given at estimate_at_
  Clock::time_point estimate_at_{};
};

}  // namespace smoothbench
