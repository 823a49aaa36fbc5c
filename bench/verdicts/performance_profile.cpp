#include "bench/verdicts/performance_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/results/feasibility.hpp"
#include "bench/verdicts/pair_outcome.hpp"

namespace smoothbench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNotInProfile = std::numeric_limits<double>::quiet_NaN();

bool isTiming(std::string_view metric) {
  return metric == "time_median_us";
}

}  // namespace

std::vector<std::vector<double>> performanceRatios(const ComparedRows& compared,
                                                   std::string_view metric) {
  const std::size_t count = compared.configurations.size();
  std::vector<std::vector<double>> ratios(compared.instances.size(),
                                          std::vector<double>(count, kNotInProfile));
  for (std::size_t i = 0; i < compared.instances.size(); ++i) {
    const auto& slots = compared.rows[i];
    std::optional<double> best;
    for (std::size_t c = 0; c < count; ++c) {
      if (!slots[c]) continue;
      if (const auto value = comparableValue(*slots[c], metric)) {
        best = best ? std::min(*best, *value) : *value;
      }
    }
    for (std::size_t c = 0; c < count; ++c) {
      const ResultRow* row = slots[c];
      if (!row || row->status == "unsupported") continue;
      if (!isFeasible(*row)) {
        ratios[i][c] = kInfinity;
        continue;
      }
      const auto value = comparableValue(*row, metric);
      if (!value) {
        // A curvature the path does not define is unbounded; an untimed row is left out.
        if (!isTiming(metric)) ratios[i][c] = kInfinity;
        continue;
      }
      if (tiedValues(*value, *best)) {
        ratios[i][c] = 1.0;
      } else {
        ratios[i][c] = *best > 0.0 ? *value / *best : kInfinity;
      }
    }
  }
  return ratios;
}

PerformanceProfile performanceProfile(const ComparedRows& compared, std::string_view metric,
                                      const std::vector<std::size_t>& configurations) {
  PerformanceProfile profile;
  profile.metric = std::string(metric);
  const auto ratios = performanceRatios(compared, metric);
  double largest = 1.0;
  for (const auto& row : ratios) {
    for (const double r : row) {
      if (std::isfinite(r)) largest = std::max(largest, r);
    }
  }
  profile.tau.push_back(1.0);
  if (largest > 1.0) {
    const double step = std::log(largest) / static_cast<double>(kProfilePoints - 1);
    for (std::size_t k = 1; k + 1 < kProfilePoints; ++k) {
      profile.tau.push_back(std::exp(step * static_cast<double>(k)));
    }
    profile.tau.push_back(largest);
  }
  for (const std::size_t c : configurations) {
    ProfileCurve curve;
    curve.configuration = c;
    std::vector<double> finite;
    for (const auto& row : ratios) {
      if (std::isnan(row[c])) continue;
      ++curve.scenarios;
      if (std::isfinite(row[c])) finite.push_back(row[c]);
    }
    if (curve.scenarios == 0) continue;
    std::sort(finite.begin(), finite.end());
    for (const double tau : profile.tau) {
      const auto within = std::upper_bound(finite.begin(), finite.end(), tau) - finite.begin();
      curve.fraction.push_back(static_cast<double>(within) / static_cast<double>(curve.scenarios));
    }
    profile.curves.push_back(std::move(curve));
  }
  return profile;
}

}  // namespace smoothbench
