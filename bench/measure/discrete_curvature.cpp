#include "bench/measure/discrete_curvature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

namespace smoothbench {

std::optional<double> threePointCurvature(const Point& previous, const Point& vertex,
                                          const Point& next) {
  const Point a = vertex - previous;
  const Point b = next - vertex;
  const double la = a.norm(), lb = b.norm();
  if (la == 0.0 || lb == 0.0) return std::nullopt;
  const double lab = (a + b).norm();
  if (lab == 0.0) return std::numeric_limits<double>::infinity();
  // |a × b| through the 2D determinant or the 3D cross product (no cancellation via a·b).
  double cross = 0.0;
  if (a.size() == 2) {
    cross = std::abs(a[0] * b[1] - a[1] * b[0]);
  } else {
    cross =
        std::hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
  }
  return 2.0 * cross / (la * lb * lab);
}

std::optional<double> discreteMaxCurvature(const Path& path) {
  std::vector<Point> vertices;
  const LineSegment* last_line = nullptr;
  for (const Segment& segment : path.segments) {
    if (isZeroLengthSegment(segment)) continue;  // no vertex of its own: the polyline goes on
    const auto* line = std::get_if<LineSegment>(&segment);
    if (line == nullptr) return std::nullopt;
    vertices.push_back(line->start);
    last_line = line;
  }
  if (last_line == nullptr) {
    // Only zero-length pieces: a polyline (value 0) when they are lines, else not one.
    const bool all_lines =
        !path.empty() &&
        std::all_of(path.segments.begin(), path.segments.end(), [](const Segment& segment) {
          return std::holds_alternative<LineSegment>(segment);
        });
    return all_lines ? std::optional<double>(0.0) : std::nullopt;
  }
  vertices.push_back(last_line->end);
  double largest = 0.0;
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    if (const auto kappa = threePointCurvature(vertices[i - 1], vertices[i], vertices[i + 1])) {
      largest = std::max(largest, *kappa);
    }
  }
  return largest;
}

}  // namespace smoothbench
