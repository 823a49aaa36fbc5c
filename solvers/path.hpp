// Path: what every solver returns. A sequence of segments, each a Bézier curve, a circular arc
// (a helix arc in 3D: a horizontal circle with a constant climb) or a straight line.
//
// Each segment has its own parameter s ∈ [0, 1] (Bézier: the curve parameter t; arc and line:
// proportional to arc length). Segments are meant to join end to start; the harness measures
// how well they do (position gap, tangent and curvature jumps), it does not assume it.
#pragma once

#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "solvers/bezier.hpp"

namespace smoothbench {

struct BezierSegment {
  BezierSegment() = default;
  BezierSegment(BezierCurve bezier) : curve(std::move(bezier)) {}  // implicit: BezierSegment{curve}
  /// The curve of these control points, built in place (one copy of the points, not two: a
  /// solver's hot path emplaces its segment with them).
  explicit BezierSegment(ControlPoints&& points) : curve(std::move(points)) {}

  BezierCurve curve;
};

/// Circular arc, in 3D with a linear climb:
///   θ(s) = start_angle + s·sweep,  P(s) = center + radius·(cos θ, sin θ[, 0]) + (0, 0, s·climb).
/// sweep > 0 turns left (counter-clockwise seen from +z), sweep < 0 turns right. Angles in
/// radians. In 2D `center` has size 2 and climb must be 0; in 3D center.z() is the height at s=0.
struct ArcSegment {
  Point center;
  double radius = 0.0;
  double start_angle = 0.0;
  double sweep = 0.0;
  double climb = 0.0;
};

struct LineSegment {
  Point start;
  Point end;
};

using Segment = std::variant<BezierSegment, ArcSegment, LineSegment>;

/// The segments of a path. One segment is held inside the Path (no heap allocation: a one-curve
/// solver's Result then allocates nothing for its path inside every timed solve); more move to the
/// heap. A std::vector in all but that (contiguous, random access).
using SegmentList = boost::container::small_vector<Segment, 1>;

struct Path {
  int dim = 2;
  SegmentList segments;

  bool empty() const { return segments.empty(); }
};

std::string_view segmentTypeName(const Segment& segment);  // "bezier", "arc", "line"
int segmentDim(const Segment& segment);

/// Position at the segment's parameter s ∈ [0, 1].
Point segmentPoint(const Segment& segment, double s);
/// Unit tangent at s (Bézier: P'/|P'|; undefined, returned as zero, where the speed vanishes).
Point segmentUnitTangent(const Segment& segment, double s);
/// Curvature κ(s) = |P'×P''| / |P'|³ (arc: radius/(radius² + b²), b = climb/sweep, and 0 for an
/// arc of sweep 0, which is a vertical line or a point; line: 0).
double segmentCurvature(const Segment& segment, double s);
/// Exact length for arcs and lines; adaptive quadrature for Bézier (see exact_functionals.hpp).
double segmentLength(const Segment& segment);
/// True for a piece of length exactly 0: a line whose ends coincide, an arc with radius·sweep = 0
/// and no climb, a Bézier curve whose control points all coincide. Such a piece has no direction
/// and no curvature; the harness skips it at joins, for the path's end directions and for the
/// polyline curvature (bench/measure/metrics.hpp).
bool isZeroLengthSegment(const Segment& segment);

/// Path helpers: first point, last point, unit tangents at the ends.
Point pathStartPoint(const Path& path);
Point pathEndPoint(const Path& path);
Point pathStartTangent(const Path& path);
Point pathEndTangent(const Path& path);

}  // namespace smoothbench
