// A pass's progress counter, safe to call from worker threads: counts finished rows against a
// total that may shrink, and forwards its start (0 done) and each change to the RunProgress
// callback (serialized).
#pragma once

#include <cstddef>
#include <mutex>
#include <string_view>

#include "bench/run/run_options.hpp"

namespace smoothbench {

class PassProgress {
 public:
  PassProgress(const RunProgress& callback, std::string_view phase, std::size_t total)
      : callback_(callback), phase_(phase), total_(total) {
    if (callback_) callback_(phase_, 0, total_);  // the pass starts
  }

  /// One more row is finished.
  void rowDone() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (callback_) callback_(phase_, done_, total_);
  }
  /// A row that was counted in the total will not be made after all (a duplicate).
  void rowDropped() {
    std::lock_guard<std::mutex> lock(mutex_);
    --total_;
    if (callback_) callback_(phase_, done_, total_);
  }

 private:
  const RunProgress& callback_;
  std::string_view phase_;
  std::size_t done_ = 0;
  std::size_t total_;
  std::mutex mutex_;
};

}  // namespace smoothbench
