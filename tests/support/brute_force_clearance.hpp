// Brute-force closest points and clearances for tests, independent of solvers/clearance.cpp:
// dense sampling of |P(s) − target|, then golden-section refinement on the two intervals around
// every sampled local minimum. Only point evaluation (segmentPoint) is shared with the library.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench::testing {

struct BruteForceClosest {
  double distance = 0.0;
  double parameter = 0.0;
};

inline BruteForceClosest bruteForceClosest(const Segment& segment, const Point& target,
                                           int samples = 4000) {
  const auto distance = [&](double s) { return (segmentPoint(segment, s) - target).norm(); };
  std::vector<double> values(static_cast<size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) {
    values[static_cast<size_t>(i)] = distance(static_cast<double>(i) / samples);
  }
  BruteForceClosest best{values[0], 0.0};
  if (values.back() < best.distance) best = {values.back(), 1.0};
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i <= samples; ++i) {
    const double here = values[static_cast<size_t>(i)];
    const bool left_ok = i == 0 || values[static_cast<size_t>(i - 1)] >= here;
    const bool right_ok = i == samples || values[static_cast<size_t>(i + 1)] >= here;
    if (!(left_ok && right_ok)) continue;
    double a = std::max(0.0, static_cast<double>(i - 1) / samples);
    double b = std::min(1.0, static_cast<double>(i + 1) / samples);
    double x1 = b - ratio * (b - a);
    double x2 = a + ratio * (b - a);
    double f1 = distance(x1);
    double f2 = distance(x2);
    for (int iteration = 0; iteration < 80; ++iteration) {
      if (f1 < f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - ratio * (b - a);
        f1 = distance(x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + ratio * (b - a);
        f2 = distance(x2);
      }
    }
    const double s = 0.5 * (a + b);
    const double value = distance(s);
    if (value < best.distance) best = {value, s};
  }
  return best;
}

/// min over segments and obstacles of |P − c| − r by brute force; +inf without obstacles.
inline double bruteForceClearance(const Path& path, std::span<const Obstacle> obstacles,
                                  int samples = 4000) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& segment : path.segments) {
    for (const Obstacle& obstacle : obstacles) {
      best = std::min(
          best, bruteForceClosest(segment, obstacle.center, samples).distance - obstacle.radius);
    }
  }
  return best;
}

}  // namespace smoothbench::testing
