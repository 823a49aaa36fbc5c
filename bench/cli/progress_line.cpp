#include "bench/cli/progress_line.hpp"

#include <fmt/format.h>

#include <cmath>

namespace smoothbench {

std::optional<ProgressMode> parseProgressMode(std::string_view text) {
  if (text == "auto") return ProgressMode::kAuto;
  if (text == "always") return ProgressMode::kAlways;
  if (text == "never") return ProgressMode::kNever;
  return std::nullopt;
}

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  if (total < 60) return fmt::format("{} s", total);
  if (total < 3600) return fmt::format("{} min {:02} s", total / 60, total % 60);
  return fmt::format("{} h {:02} min", total / 3600, (total % 3600) / 60);
}

ProgressLine::ProgressLine(ProgressMode mode, bool stderr_is_terminal,
                           std::chrono::milliseconds interval, std::FILE* out)
    : interval_(interval), out_(out) {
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
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  const bool new_phase = phase != phase_;
  if (new_phase) {
    phase_ = std::string(phase);
    phase_start_ = now;
    scenario_.clear();
    solver_.clear();
    estimate_s_ = -1.0;
  } else if (done == done_ && total == total_) {
    return;  // nothing new to say
  }
  done_ = done;
  total_ = total;
  const bool pass_done = done == total;
  // A log line at each pass's start and end (activity() adds one every interval_); a terminal
  // line at most 5 times a second.
  if (style_ == Style::kInPlace) {
    if (new_phase || pass_done || now - last_ >= std::chrono::milliseconds(200)) print(now);
  } else if (new_phase || pass_done) {
    print(now);
  }
}

void ProgressLine::activity(std::string_view phase, std::string_view scenario,
                            std::string_view solver, double seconds_left) {
  if (style_ == Style::kSilent) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (phase != phase_) return;  // update() has not announced the pass yet
  scenario_ = std::string(scenario);
  solver_ = std::string(solver);
  // The same estimate again is not a new one: the time left goes on shrinking from the first.
  const auto now = Clock::now();
  if (seconds_left != estimate_s_) {
    estimate_s_ = seconds_left;
    estimate_at_ = now;
  }
  // The periodic line: every interval_ in a log, every second in place (the counts may not have
  // changed: the line says the run is alive, and where it is).
  const auto period = style_ == Style::kInPlace ? std::chrono::milliseconds(1000) : interval_;
  if (done_ < total_ && now - last_ >= period) print(now);
}

void ProgressLine::print(Clock::time_point now) {
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  std::string text = fmt::format("smoothbench run: {} {}/{} {}", phase_, done_, total_,
                                 phase_ == "timing" ? "rows timed" : "rows");
  if (done_ >= total_) {
    text += ", done in " + formatDuration(elapsed);
  } else {
    std::string eta = "unknown";
    if (estimate_s_ >= 0.0) {
      eta = formatDuration(estimate_s_ - std::chrono::duration<double>(now - estimate_at_).count());
    } else if (done_ > 0) {
      eta = formatDuration(elapsed * static_cast<double>(total_ - done_) /
                           static_cast<double>(done_));
    }
    text += fmt::format(", {}, ETA {}", formatDuration(elapsed), eta);
    if (!scenario_.empty()) text += fmt::format(", now {} / {}", scenario_, solver_);
  }
  if (style_ == Style::kInPlace) {
    std::fprintf(out_, "\r%s\x1b[K", text.c_str());  // then erase the rest of the old line
    shown_ = true;
  } else {
    std::fprintf(out_, "%s\n", text.c_str());
  }
  std::fflush(out_);
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shown_) std::fprintf(out_, "\n");
  shown_ = false;
}

}  // namespace smoothbench
