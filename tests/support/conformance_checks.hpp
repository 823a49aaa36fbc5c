// What every solver's ok answer must satisfy, shared by the fixed conformance problems
// (tests/baselines/conformance_test.cpp) and the generated families
// (tests/baselines/conformance_family_test.cpp): the poses met (positions to 1e-9 of the scenario
// scale, headings to 1e-9 rad, against a declared end pitch where the solver declares one),
// finite metrics, a length at least the chord.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <variant>

#include "bench/measure/metrics.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver.hpp"

namespace smoothbench::testing {

inline double angleBetweenRad(const Point& a, const Point& b) {
  const double c = a.normalized().dot(b.normalized());
  const double s = (a.normalized() - b.normalized()).norm();
  // Accurate for small angles: chord length s = 2 sin(θ/2).
  return c > 0.0 ? 2.0 * std::asin(std::min(1.0, s / 2.0)) : std::acos(std::max(-1.0, c));
}

// A solver may declare that its path's end pitch is not the pose's (the Dubins airplane with
// end_pitch=path, what 3D scenarios run it with: its message says so): diagnostic
// `key` = path pitch − pose pitch, degrees. The ends are then checked against the declared pitch.
inline double declaredPitchError(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  return value != nullptr && std::holds_alternative<double>(*value) ? std::get<double>(*value)
                                                                    : 0.0;
}

/// Checks an ok result of `problem` (call inside SCOPED_TRACE naming solver and problem).
inline void expectPosesMetAndFiniteMetrics(const Problem& problem, const Result& result) {
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.dim, problem.dim);
  const double scale = 1.0 + (problem.goal.position - problem.start.position).norm();
  EXPECT_LE((pathStartPoint(result.path) - problem.start.position).norm(), 1e-9 * scale);
  EXPECT_LE((pathEndPoint(result.path) - problem.goal.position).norm(), 1e-9 * scale);
  const Point u0 = headingVector(
      problem.start.yaw_deg,
      problem.start.pitch_deg + declaredPitchError(result, "start_pitch_error_deg"), problem.dim);
  const Point u1 = headingVector(
      problem.goal.yaw_deg,
      problem.goal.pitch_deg + declaredPitchError(result, "goal_pitch_error_deg"), problem.dim);
  EXPECT_LE(angleBetweenRad(pathStartTangent(result.path), u0), 1e-9);
  EXPECT_LE(angleBetweenRad(pathEndTangent(result.path), u1), 1e-9);

  const PathMetrics metrics = computeMetrics(result.path, problem);
  EXPECT_TRUE(std::isfinite(metrics.length) && metrics.length > 0.0) << metrics.length;
  EXPECT_TRUE(std::isfinite(metrics.max_curvature) && metrics.max_curvature >= 0.0)
      << metrics.max_curvature;
  EXPECT_TRUE(std::isfinite(metrics.bending_energy) && metrics.bending_energy >= 0.0)
      << metrics.bending_energy;
  EXPECT_GE(metrics.length, (problem.goal.position - problem.start.position).norm() - 1e-9);
}

/// The same path, compared at five parameters of every segment (bit-for-bit).
inline bool sameSegments(const Path& a, const Path& b) {
  if (a.segments.size() != b.segments.size()) return false;
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      if (segmentPoint(a.segments[i], s) != segmentPoint(b.segments[i], s)) return false;
    }
  }
  return true;
}

}  // namespace smoothbench::testing
