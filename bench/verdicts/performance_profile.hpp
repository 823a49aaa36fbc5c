// Dolan–Moré performance profiles ("Benchmarking optimization software with performance
// profiles", Math. Programming 91, 2002) over the problem instances of a run, per metric.
//
// On instance p, the best value is m*(p) = min over the configurations c′ with a comparable
// value (feasible and defined, bench/results/feasibility.hpp) of m(p, c′); then
//   r(p, c) = 1            when m(p, c) equals m*(p) within the tie tolerance,
//           = m(p, c)/m*(p) otherwise (∞ when m*(p) = 0: no finite factor reaches it),
//           = ∞            when c is not feasible on p, or its path does not define the metric
//                          (a kinked polyline's κmax is unbounded, not 0).
// A feasible row without a value (a time of a row that was not timed) leaves p out of c's
// profile. fraction(τ) = #{p : r(p, c) ≤ τ} / scenarios, where `scenarios` counts the instances
// on which c ran and was not `unsupported` (and, for time, was timed when feasible).
// τ grid, shared by the configurations of a metric: 1, then kProfilePoints − 1 log-spaced points
// up to the largest finite ratio of any configuration (exactly that ratio last), enough for the
// step curve; only τ = 1 when every finite ratio is 1.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bench/verdicts/compared_rows.hpp"

namespace smoothbench {

inline constexpr std::size_t kProfilePoints = 100;

struct ProfileCurve {
  std::size_t configuration = 0;
  std::size_t scenarios = 0;     // the denominator (see above)
  std::vector<double> fraction;  // at each τ of the grid
};

struct PerformanceProfile {
  std::string metric;
  std::vector<double> tau;  // the grid
  std::vector<ProfileCurve> curves;
};

/// r(p, c) for every instance and configuration of `metric`: +inf as above, NaN where p is not
/// in c's profile (no row, unsupported, or untimed).
std::vector<std::vector<double>> performanceRatios(const ComparedRows& compared,
                                                   std::string_view metric);

/// The profile of each of `configurations` (indices into compared.configurations) that has at
/// least one instance, for `metric`.
PerformanceProfile performanceProfile(const ComparedRows& compared, std::string_view metric,
                                      const std::vector<std::size_t>& configurations);

}  // namespace smoothbench
