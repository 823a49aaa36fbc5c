// The `run` progress line on stderr (`--progress auto|always|never`).
//
// auto (default): on a terminal one line rewritten in place at most every 0.2 s; otherwise (a log
// file, a CI job) one complete line every 10 s and at the end of each pass, so a batch log shows
// that the run is alive without being flooded. always: complete lines as for a log, on a terminal
// too. never: silent. The counts are result rows, the unit of the final summary: the quality pass
// counts every row the run will write, the timing pass the rows it times (those whose status is
// ok).
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace smoothbench {

enum class ProgressMode { kAuto, kAlways, kNever };

/// Parses "auto" | "always" | "never"; empty when it is none of them.
std::optional<ProgressMode> parseProgressMode(std::string_view text);

class ProgressLine {
 public:
  /// `stderr_is_terminal` decides the auto mode (pass isatty(STDERR_FILENO)).
  ProgressLine(ProgressMode mode, bool stderr_is_terminal);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(std::string_view phase, std::size_t done, std::size_t total);
  /// Ends an in-place line with a newline (called by the destructor too).
  void finish();

 private:
  enum class Style { kSilent, kInPlace, kLines };
  Style style_;
  bool shown_ = false;
  std::string last_phase_;
  std::size_t last_done_ = 0;
  std::size_t last_total_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace smoothbench
