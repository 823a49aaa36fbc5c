#include "bench/measure/metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "bench/measure/discrete_curvature.hpp"
#include "solvers/clearance.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/energy_matrices.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/overloaded.hpp"

namespace smoothbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Derivatives {
  Point first;
  Point second;
};

// P'(s) and P''(s) of a segment on its own parameter.
Derivatives segmentDerivatives(const Segment& segment, double s) {
  return std::visit(
      Overloaded{[&](const BezierSegment& b) {
                   return Derivatives{b.curve.derivative(s, 1), b.curve.derivative(s, 2)};
                 },
                 [&](const ArcSegment& a) {
                   const int dim = static_cast<int>(a.center.size());
                   const double theta = a.start_angle + s * a.sweep;
                   const double w = a.sweep;
                   Derivatives d{Point::Zero(dim), Point::Zero(dim)};
                   d.first(0) = -a.radius * w * std::sin(theta);
                   d.first(1) = a.radius * w * std::cos(theta);
                   d.second(0) = -a.radius * w * w * std::cos(theta);
                   d.second(1) = -a.radius * w * w * std::sin(theta);
                   if (dim == 3) d.first(2) = a.climb;
                   return d;
                 },
                 [&](const LineSegment& l) {
                   const Point chord = l.end - l.start;
                   return Derivatives{chord, Point::Zero(chord.size())};
                 }},
      segment);
}

// κ·N = (P'' − (P''·T)T) / |P'|²: its length is κ, its direction the principal normal, so a
// change of turning direction at equal |κ| is a jump too. Zero where the speed vanishes. `scale`
// is K = |P''| / |P'|², what κ would be with P'' normal to P' (0 where the speed vanishes), with
// |P''| taken at least n(n−1)·max_i |p_{i+1} − p_i| on a Bézier curve (its control polygon's scale
// of second derivative: a P'' that vanishes at the join, as at a zero-curvature end, is rounding
// noise of that size): the size the rounding of κ·N is relative to.
struct JoinCurvature {
  Point vector;
  double scale = 0.0;
};

JoinCurvature curvatureVector(const Segment& segment, double s) {
  const Derivatives d = segmentDerivatives(segment, s);
  const double speed_squared = d.first.squaredNorm();
  if (speed_squared == 0.0) return {Point::Zero(d.first.size()), 0.0};
  double second = d.second.norm();
  if (const auto* b = std::get_if<BezierSegment>(&segment)) {
    const ControlPoints& p = b->curve.controlPoints();
    const int n = b->curve.degree();
    double leg = 0.0;
    for (int i = 0; i < n; ++i) leg = std::max(leg, (p.row(i + 1) - p.row(i)).norm());
    second = std::max(second, n * (n - 1) * leg);
  }
  const Point normal_part = d.second - (d.second.dot(d.first) / speed_squared) * d.first;
  return {normal_part / speed_squared, second / speed_squared};
}

// Direction of motion at an end, from the first non-vanishing derivative (a Bézier curve with
// p0 = p1 still leaves p0 along p2 − p0). Zero for a curve collapsed to a point.
Point endDirection(const Segment& segment, bool at_end) {
  if (const auto* b = std::get_if<BezierSegment>(&segment)) {
    for (int k = 1; k <= b->curve.degree(); ++k) {
      const Point d = at_end ? b->curve.endDerivative(k) : b->curve.startDerivative(k);
      const double norm = d.norm();
      if (norm > 0.0) return (at_end && k % 2 == 0 ? -1.0 : 1.0) * d / norm;
    }
    return Point::Zero(b->curve.dim());
  }
  return segmentUnitTangent(segment, at_end ? 1.0 : 0.0);
}

double angleBetweenDeg(const Point& u, const Point& v) {
  double sine;
  if (u.size() == 2) {
    sine = std::abs(u(0) * v(1) - u(1) * v(0));
  } else {
    sine = Eigen::Vector3d(u).cross(Eigen::Vector3d(v)).norm();
  }
  return std::atan2(sine, u.dot(v)) * 180.0 / std::numbers::pi;
}

void poseErrors(const Point& position, const Point& direction, const Pose& pose, int dim,
                double& position_error, double& heading_error_deg) {
  if (pose.position.size() != dim) {
    position_error = heading_error_deg = kNaN;
    return;
  }
  position_error = (position - pose.position).norm();
  const Point heading = headingVector(pose.yaw_deg, pose.pitch_deg, dim);
  heading_error_deg = direction.squaredNorm() > 0.0 ? angleBetweenDeg(direction, heading) : kNaN;
}

// Appends "<metric> = <value> on segment <i>: <reason>" to the metrics' accuracy flag.
void noteInaccuracy(PathMetrics& metrics, const char* metric, double value, size_t segment,
                    const std::string& reason) {
  if (reason.empty()) return;
  char number[32];
  std::snprintf(number, sizeof number, "%.6g", value);
  if (!metrics.inaccuracy.empty()) metrics.inaccuracy += "; ";
  metrics.inaccuracy += std::string(metric) + " = " + number + " on segment " +
                        std::to_string(segment) + ": " + reason;
}

}  // namespace

double curvatureJumpThreshold(double kappa_left, double kappa_right, double scale) {
  return kCurvatureJumpTolerance *
         std::max({kappa_left, kappa_right, kCurvatureJumpFloorRelative * scale});
}

PathMetrics computeMetrics(const Path& path, const Problem& problem) {
  PathMetrics metrics;
  if (path.segments.empty()) return metrics;
  const int dim = segmentDim(path.segments.front());
  bool all_bezier = true;
  double e[3] = {0.0, 0.0, 0.0};
  double max_curvature = -1.0;
  const Segment* previous_piece = nullptr;  // the last segment of non-zero length

  for (size_t index = 0; index < path.segments.size(); ++index) {
    const Segment& segment = path.segments[index];
    double segment_max = 0.0;
    double segment_max_t = 0.0;
    if (const auto* b = std::get_if<BezierSegment>(&segment)) {
      const BezierCurve& curve = b->curve;
      const CurveFunctionals functionals = curveFunctionals(curve);
      const CurveIntegral& length = functionals.length;
      const CurveIntegral& bending = functionals.bending_energy;
      const CurveIntegral& turning = functionals.total_curvature;
      const CurveExtremum peak = maxCurvature(curve);
      metrics.length += length.value;
      metrics.length_error_estimate += length.error_estimate;
      metrics.bending_energy += bending.value;
      metrics.total_curvature += turning.value;
      segment_max = peak.value;
      segment_max_t = peak.t;
      noteInaccuracy(metrics, "length", length.value, index, length.inaccuracy);
      noteInaccuracy(metrics, "max_curvature", peak.value, index, peak.inaccuracy);
      noteInaccuracy(metrics, "bending_energy", bending.value, index, bending.inaccuracy);
      noteInaccuracy(metrics, "total_curvature", turning.value, index, turning.inaccuracy);
      const double speed = minSpeed(curve).value;
      metrics.min_speed = metrics.min_speed ? std::min(*metrics.min_speed, speed) : speed;
      if (curve.degree() >= 1) {
        for (int k = 1; k <= 3; ++k) e[k - 1] += internalEnergy(curve.controlPoints(), k);
      }
    } else {
      all_bezier = false;
      const double length = segmentLength(segment);
      const double kappa = segmentCurvature(segment, 0.0);  // constant on arcs and lines
      metrics.length += length;
      metrics.bending_energy += kappa * kappa * length;
      metrics.total_curvature += kappa * length;
      segment_max = kappa;
    }
    if (segment_max > max_curvature) {
      max_curvature = segment_max;
      metrics.max_curvature_t = static_cast<double>(index) + segment_max_t;
    }

    if (index + 1 < path.segments.size()) {
      const Segment& next = path.segments[index + 1];
      metrics.max_join_gap = std::max(
          metrics.max_join_gap, (segmentPoint(segment, 1.0) - segmentPoint(next, 0.0)).norm());
    }
    // Joins are between pieces of non-zero length: a zero-length piece between two others has
    // neither direction nor curvature, and the join it hides is the one of its neighbours.
    if (isZeroLengthSegment(segment)) continue;
    if (previous_piece) {
      const Segment& before = *previous_piece;
      metrics.max_tangent_jump_deg =
          std::max(metrics.max_tangent_jump_deg,
                   angleBetweenDeg(endDirection(before, true), endDirection(segment, false)));
      const JoinCurvature left = curvatureVector(before, 1.0);
      const JoinCurvature right = curvatureVector(segment, 0.0);
      const double jump = (left.vector - right.vector).norm();
      if (jump > curvatureJumpThreshold(left.vector.norm(), right.vector.norm(),
                                        std::max(left.scale, right.scale))) {
        ++metrics.curvature_jumps;
      }
      metrics.max_curvature_jump = std::max(metrics.max_curvature_jump, jump);
    }
    previous_piece = &segment;
  }
  metrics.max_curvature = max_curvature;
  if (all_bezier) {
    metrics.e1 = e[0];
    metrics.e2 = e[1];
    metrics.e3 = e[2];
  }
  // The end directions come from the first and last pieces of non-zero length (a path of only
  // zero-length pieces has none: heading errors NaN).
  const auto solid = [](const Segment& segment) { return !isZeroLengthSegment(segment); };
  const auto first_piece = std::find_if(path.segments.begin(), path.segments.end(), solid);
  const auto last_piece = std::find_if(path.segments.rbegin(), path.segments.rend(), solid);
  const Point no_direction = Point::Zero(dim);
  poseErrors(pathStartPoint(path),
             first_piece != path.segments.end() ? endDirection(*first_piece, false) : no_direction,
             problem.start, dim, metrics.start_position_error, metrics.start_heading_error_deg);
  poseErrors(pathEndPoint(path),
             last_piece != path.segments.rend() ? endDirection(*last_piece, true) : no_direction,
             problem.goal, dim, metrics.goal_position_error, metrics.goal_heading_error_deg);
  // Obstacles: the very function the composite solver's avoidance uses.
  metrics.clearance = pathClearance(path, problem.obstacles).clearance;
  metrics.collision_free = isCollisionFree(metrics.clearance);
  metrics.discrete_max_curvature = discreteMaxCurvature(path);
  return metrics;
}

}  // namespace smoothbench
