// A Problem built from fuzzer bytes, for the solver targets. Every field the scenario format has
// is drawn, mostly in ranges a user would write and sometimes as an arbitrary double (NaN, ±inf,
// 1e308, denormals), so that both validation and the numerics are exercised.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <optional>

#include "solvers/problem.hpp"

namespace smoothbench::fuzzing {

/// A coordinate, angle, speed or radius: usually in [-range, range], one time in eight any double.
inline double fuzzedNumber(FuzzedDataProvider& data, double range) {
  if (data.ConsumeIntegralInRange<int>(0, 7) == 0) {
    return data.ConsumeFloatingPoint<double>();
  }
  return data.ConsumeFloatingPointInRange<double>(-range, range);
}

inline Point fuzzedPoint(FuzzedDataProvider& data, int dim) {
  Point point(dim);
  for (int i = 0; i < dim; ++i) {
    point[i] = fuzzedNumber(data, 100.0);
  }
  return point;
}

inline Pose fuzzedPose(FuzzedDataProvider& data, int dim) {
  Pose pose;
  pose.position = fuzzedPoint(data, dim);
  pose.yaw_deg = fuzzedNumber(data, 360.0);
  pose.pitch_deg = fuzzedNumber(data, 90.0);
  if (data.ConsumeBool()) {
    pose.speed = fuzzedNumber(data, 50.0);
  }
  return pose;
}

/// dim 2 or 3 (or, rarely, a wrong one), degree from one below the minimum to one above the
/// maximum, up to 3 waypoints, up to 2 obstacles, 1 or 2 weight settings.
inline Problem fuzzedProblem(FuzzedDataProvider& data) {
  Problem problem;
  problem.name = "fuzz";
  const int dim_choice = data.ConsumeIntegralInRange<int>(0, 16);
  problem.dim = dim_choice == 0 ? 1 : (dim_choice % 2 == 0 ? 2 : 3);
  // Rarely a start of the other dimension (Point holds at most kMaxDim coordinates).
  const int point_dim =
      data.ConsumeIntegralInRange<int>(0, 16) == 0 ? (problem.dim == 2 ? 3 : 2) : problem.dim;
  problem.degree = data.ConsumeIntegralInRange<int>(kMinProblemDegree - 1, kMaxDegree + 1);
  problem.start = fuzzedPose(data, point_dim);
  problem.goal = fuzzedPose(data, problem.dim);
  const int waypoint_count = data.ConsumeIntegralInRange<int>(0, 3);
  for (int i = 0; i < waypoint_count; ++i) {
    Waypoint waypoint;
    waypoint.position = fuzzedPoint(data, problem.dim);
    if (data.ConsumeBool()) {
      waypoint.heading = Heading{fuzzedNumber(data, 360.0), fuzzedNumber(data, 90.0)};
      if (data.ConsumeBool()) {
        waypoint.speed = fuzzedNumber(data, 50.0);
      }
    }
    problem.waypoints.push_back(waypoint);
  }
  problem.end_curvature_zero = data.ConsumeIntegralInRange<int>(0, 3) == 0;
  if (waypoint_count == 0 && data.ConsumeIntegralInRange<int>(0, 5) == 0) {
    // Explicit control points, some fixed, some movable.
    problem.control_points.resize(static_cast<std::size_t>(problem.degree) + 1);
    for (auto& point : problem.control_points) {
      if (data.ConsumeBool()) {
        point = fuzzedPoint(data, problem.dim);
      }
    }
  }
  problem.weights.clear();
  const int setting_count = data.ConsumeIntegralInRange<int>(1, 2);
  for (int s = 0; s < setting_count; ++s) {
    std::vector<double> weights(static_cast<std::size_t>(data.ConsumeIntegralInRange<int>(2, 4)));
    for (double& w : weights) {
      w = data.ConsumeIntegralInRange<int>(0, 7) == 0 ? data.ConsumeFloatingPoint<double>()
                                                       : data.ConsumeFloatingPointInRange(0.0, 10.0);
    }
    problem.weights.push_back(weights);
  }
  problem.turning_radius = fuzzedNumber(data, 20.0);
  problem.max_climb_deg = fuzzedNumber(data, 90.0);
  const int obstacle_count = data.ConsumeIntegralInRange<int>(0, 2);
  for (int i = 0; i < obstacle_count; ++i) {
    problem.obstacles.push_back(Obstacle{fuzzedPoint(data, problem.dim), fuzzedNumber(data, 20.0)});
  }
  return problem;
}

}  // namespace smoothbench::fuzzing
