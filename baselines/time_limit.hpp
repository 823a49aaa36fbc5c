// The wall-clock limit of every iterative baseline: one parameter, max_time_s, declared here once
// (seconds in (0, 86400], default 60), and the deadline it sets.
//
// Why (0, 86400]: a limit of 0 s allows no work at all, and "0 = unlimited" (NLopt's convention)
// would make one value mean opposite things in different solvers; a day bounds any job an
// unattended run (a Slurm array, a nightly regression) should wait for, and tests lift the limit
// to this upper end (tests/support/optimizing_baselines.hpp).
//
// Every time limit is elapsed wall-clock time (steady_clock), never CPU time, over the whole solve
// (solvers/solver.hpp).
#pragma once

#include <chrono>
#include <string_view>

#include "solvers/parameters.hpp"

namespace smoothbench {

inline constexpr double kDefaultMaxTimeSeconds = 60.0;
inline constexpr ParamRange kMaxTimeRange = ParamRange::openClosed(0.0, 86400.0);

/// The max_time_s parameter; `scope` says what the limit covers, e.g. "over all restarts".
ParamSpec maxTimeParam(std::string_view scope);

/// The moment a solve's time limit runs out: `seconds` of steady_clock time after construction.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Deadline(double seconds)
      : at_(Clock::now() +
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))) {}

  bool passed() const { return Clock::now() >= at_; }
  /// Seconds until the deadline (negative once it has passed).
  double secondsLeft() const { return std::chrono::duration<double>(at_ - Clock::now()).count(); }

 private:
  Clock::time_point at_;
};

}  // namespace smoothbench
