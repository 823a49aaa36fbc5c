#include "solvers/path.hpp"

#include <cmath>

#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/overloaded.hpp"

namespace smoothbench {
namespace {

Point normalizedOrZero(const Point& v) {
  const double norm = v.norm();
  return norm > 0.0 ? Point(v / norm) : Point(Point::Zero(v.size()));
}

int arcDim(const ArcSegment& arc) {
  return static_cast<int>(arc.center.size());
}

}  // namespace

std::string_view segmentTypeName(const Segment& segment) {
  return std::visit(Overloaded{[](const BezierSegment&) { return std::string_view("bezier"); },
                               [](const ArcSegment&) { return std::string_view("arc"); },
                               [](const LineSegment&) { return std::string_view("line"); }},
                    segment);
}

int segmentDim(const Segment& segment) {
  return std::visit(
      Overloaded{[](const BezierSegment& b) { return b.curve.dim(); },
                 [](const ArcSegment& a) { return arcDim(a); },
                 [](const LineSegment& l) { return static_cast<int>(l.start.size()); }},
      segment);
}

Point segmentPoint(const Segment& segment, double s) {
  return std::visit(
      Overloaded{[&](const BezierSegment& b) { return b.curve.evaluate(s); },
                 [&](const ArcSegment& a) {
                   const double theta = a.start_angle + s * a.sweep;
                   Point p = a.center;
                   p(0) += a.radius * std::cos(theta);
                   p(1) += a.radius * std::sin(theta);
                   if (arcDim(a) == 3) p(2) += s * a.climb;
                   return p;
                 },
                 [&](const LineSegment& l) { return Point(l.start + s * (l.end - l.start)); }},
      segment);
}

Point segmentUnitTangent(const Segment& segment, double s) {
  return std::visit(
      Overloaded{[&](const BezierSegment& b) { return normalizedOrZero(b.curve.derivative(s, 1)); },
                 [&](const ArcSegment& a) {
                   // d/ds of P(s): radius·sweep·(−sin θ, cos θ) + (0, 0, climb).
                   const double theta = a.start_angle + s * a.sweep;
                   Point d = Point::Zero(arcDim(a));
                   d(0) = -a.radius * a.sweep * std::sin(theta);
                   d(1) = a.radius * a.sweep * std::cos(theta);
                   if (arcDim(a) == 3) d(2) = a.climb;
                   return normalizedOrZero(d);
                 },
                 [&](const LineSegment& l) { return normalizedOrZero(l.end - l.start); }},
      segment);
}

double segmentCurvature(const Segment& segment, double s) {
  return std::visit(Overloaded{[&](const BezierSegment& b) { return curvatureAt(b.curve, s); },
                               [&](const ArcSegment& a) {
                                 // Helix of radius a and rise b per radian: κ = a / (a² + b²).
                                 // Sweep 0 does not turn: a vertical line (b = ∞) or a point.
                                 if (a.sweep == 0.0) return 0.0;
                                 const double b = a.climb / a.sweep;
                                 return a.radius / (a.radius * a.radius + b * b);
                               },
                               [&](const LineSegment&) { return 0.0; }},
                    segment);
}

double segmentLength(const Segment& segment) {
  return std::visit(
      Overloaded{[](const BezierSegment& b) { return arcLength(b.curve).value; },
                 [](const ArcSegment& a) { return std::hypot(a.radius * a.sweep, a.climb); },
                 [](const LineSegment& l) { return (l.end - l.start).norm(); }},
      segment);
}

bool isZeroLengthSegment(const Segment& segment) {
  return std::visit(
      Overloaded{[](const BezierSegment& b) {
                   const ControlPoints& p = b.curve.controlPoints();
                   for (Eigen::Index i = 1; i < p.rows(); ++i) {
                     if (p.row(i) != p.row(0)) return false;
                   }
                   return true;
                 },
                 [](const ArcSegment& a) { return a.radius * a.sweep == 0.0 && a.climb == 0.0; },
                 [](const LineSegment& l) { return l.start == l.end; }},
      segment);
}

Point pathStartPoint(const Path& path) {
  return segmentPoint(path.segments.front(), 0.0);
}
Point pathEndPoint(const Path& path) {
  return segmentPoint(path.segments.back(), 1.0);
}
Point pathStartTangent(const Path& path) {
  return segmentUnitTangent(path.segments.front(), 0.0);
}
Point pathEndTangent(const Path& path) {
  return segmentUnitTangent(path.segments.back(), 1.0);
}

}  // namespace smoothbench
