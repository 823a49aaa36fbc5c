#include "bench/cli/progress_line.hpp"

#include <cstdio>

namespace smoothbench {

std::optional<ProgressMode> parseProgressMode(std::string_view text) {
  if (text == "auto") return ProgressMode::kAuto;
  if (text == "always") return ProgressMode::kAlways;
  if (text == "never") return ProgressMode::kNever;
  return std::nullopt;
}

ProgressLine::ProgressLine(ProgressMode mode, bool stderr_is_terminal) {
  switch (mode) {
    case ProgressMode::kNever:
      style_ = Style::kSilent;
      break;
    case ProgressMode::kAlways:
      style_ = Style::kLines;
      break;
    case ProgressMode::kAuto:
      style_ = stderr_is_terminal ? Style::kInPlace : Style::kLines;
      break;
  }
}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::update(std::string_view phase, std::size_t done, std::size_t total) {
  if (style_ == Style::kSilent) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_phase = phase != last_phase_;
  const bool pass_done = done == total;
  // A log line every 10 s (and at each pass's start and end); a terminal line 5 times a second.
  const auto period =
      style_ == Style::kInPlace ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (!new_phase && !pass_done && now - last_ < period) return;
  if (!new_phase && done == last_done_ && total == last_total_) return;  // nothing new to say
  last_ = now;
  last_done_ = done;
  last_total_ = total;
  last_phase_ = std::string(phase);
  const char* unit = phase == "timing" ? "rows timed" : "rows";
  if (style_ == Style::kInPlace) {
    std::fprintf(stderr, "\rsmoothbench run: %.*s %zu/%zu %s   ", static_cast<int>(phase.size()),
                 phase.data(), done, total, unit);
    shown_ = true;
  } else {
    std::fprintf(stderr, "smoothbench run: %.*s %zu/%zu %s\n", static_cast<int>(phase.size()),
                 phase.data(), done, total, unit);
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace smoothbench
