#include "bench/measure/constraint_check.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <variant>

#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Largest norm of control points first..last of `curve` (the ones an end quantity is built from).
double largestNorm(const BezierCurve& curve, int first, int last) {
  double largest = 0.0;
  for (int i = first; i <= last; ++i) largest = std::max(largest, curve.controlPoint(i).norm());
  return largest;
}

// The unit tangent at one end of a segment and the relative rounding of the vector it is the
// direction of (ε · that vector's rounding bound / its length, before kRoundingFactor).
struct EndTangent {
  Point direction;
  double rounding = 0.0;
};

// At a Bézier end the first non-vanishing derivative's direction (sign-corrected at the far end),
// zero when the curve is a point; its k-th derivative n!/(n−k)! Δ^k p has a rounding bound of
// n!/(n−k)! · 2^k · the largest of its k + 1 control points' norms.
EndTangent endTangent(const Segment& segment, bool at_end) {
  if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
    const BezierCurve& curve = bezier->curve;
    const int n = curve.degree();
    double factor = 1.0;
    for (int k = 1; k <= n; ++k) {
      factor *= 2.0 * (n - k + 1);
      const Point d = at_end ? curve.endDerivative(k) : curve.startDerivative(k);
      const double norm = d.norm();
      if (norm > 0.0) {
        const double points = at_end ? largestNorm(curve, n - k, n) : largestNorm(curve, 0, k);
        return {(at_end && k % 2 == 0 ? -1.0 : 1.0) * d / norm, kEpsilon * factor * points / norm};
      }
    }
    return {Point::Zero(curve.dim()), 0.0};
  }
  const Point direction = segmentUnitTangent(segment, at_end ? 1.0 : 0.0);
  if (const auto* line = std::get_if<LineSegment>(&segment)) {
    const double length = (line->end - line->start).norm();
    const double points = std::max(line->start.norm(), line->end.norm());
    return {direction, length > 0.0 ? kEpsilon * points / length : 0.0};
  }
  return {direction, 0.0};  // an arc's tangent is a function of its angle: no cancellation
}

// |P'| at one end of a Bézier segment, P'(0) = n (p1 − p0), P'(1) = n (p_n − p_{n−1}), and the
// rounding bound of that difference, n · max(|p|) of the two points; empty for arcs and lines
// (arc-length parametrized).
struct EndSpeed {
  double speed = 0.0;
  double rounding_scale = 0.0;
};

std::optional<EndSpeed> endSpeed(const Segment& segment, bool at_end) {
  const auto* bezier = std::get_if<BezierSegment>(&segment);
  if (!bezier) return std::nullopt;
  const BezierCurve& curve = bezier->curve;
  const int n = curve.degree();
  const double points = at_end ? largestNorm(curve, n - 1, n) : largestNorm(curve, 0, 1);
  return EndSpeed{(at_end ? curve.endDerivative(1) : curve.startDerivative(1)).norm(), n * points};
}

Point segmentStart(const Segment& segment) {
  return segmentPoint(segment, 0.0);
}
Point segmentEnd(const Segment& segment) {
  return segmentPoint(segment, 1.0);
}

// Angle in radians between unit `tangent` and the heading; with `yaw_only` between their xy
// projections. NaN when a direction is zero.
double headingError(const Point& tangent, double yaw_deg, double pitch_deg, int dim,
                    bool yaw_only) {
  Point wanted = headingVector(yaw_deg, pitch_deg, dim);
  Point got = tangent;
  if (yaw_only && dim == 3) {
    wanted = wanted.head(2);
    got = got.head(2);
  }
  const double wanted_norm = wanted.norm();
  const double got_norm = got.norm();
  if (!(wanted_norm > 0.0) || !(got_norm > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  wanted /= wanted_norm;
  got /= got_norm;
  const double sine = dim == 2 || yaw_only
                          ? std::abs(got(0) * wanted(1) - got(1) * wanted(0))
                          : Eigen::Vector3d(got).cross(Eigen::Vector3d(wanted)).norm();
  return std::atan2(sine, got.dot(wanted));
}

class Checker {
 public:
  Checker(const Problem& problem, const ConstraintChecks& checks)
      : problem_(problem),
        checks_(checks),
        position_tolerance_(kPositionTolerance * scenarioScale(problem)) {}

  void position(const std::string& what, const Point& got, const Point& wanted) {
    const double error = (got - wanted).norm();
    const double tolerance = positionTolerance(std::max(got.norm(), wanted.norm()));
    if (!(error <= tolerance)) {
      out_.push_back(
          fmt::format("{} misses by {:.6g} m (tolerance {:.6g} m)", what, error, tolerance));
    }
  }

  void heading(const std::string& what, const EndTangent& tangent, const Heading& wanted) {
    const bool yaw_only = checks_.free_end_pitch && problem_.dim == 3;
    const double error =
        headingError(tangent.direction, wanted.yaw_deg, wanted.pitch_deg, problem_.dim, yaw_only);
    const double tolerance = kHeadingToleranceRad + kRoundingFactor * tangent.rounding;
    if (!(error <= tolerance)) {
      out_.push_back(fmt::format("{} {} misses by {:.6g} deg (tolerance {:.6g} rad)", what,
                                 yaw_only ? "yaw" : "heading", error * kRadToDeg, tolerance));
    }
  }

  void speed(const std::string& what, std::optional<EndSpeed> got, double wanted) {
    if (!got || checks_.free_end_speed) return;
    const double tolerance = kSpeedToleranceRelative * wanted +
                             kRoundingFactor * kEpsilon * (got->rounding_scale + wanted);
    if (!(std::abs(got->speed - wanted) <= tolerance)) {
      out_.push_back(fmt::format(
          "{} speed |P'| is {:.9g}, the scenario's {:.9g} (tolerance {:.6g}: {} relative, and the "
          "rounding of its control points)",
          what, got->speed, wanted, tolerance, formatNumber(kSpeedToleranceRelative)));
    }
  }

  void controlPoints(const Path& path) {
    const auto* bezier =
        path.segments.size() == 1 ? std::get_if<BezierSegment>(&path.segments.front()) : nullptr;
    if (!bezier || bezier->curve.degree() + 1 != static_cast<int>(problem_.control_points.size())) {
      out_.push_back(fmt::format(
          "the scenario fixes control points of one Bézier curve of degree {}; the path is not "
          "one",
          problem_.degree));
      return;
    }
    for (std::size_t i = 0; i < problem_.control_points.size(); ++i) {
      if (!problem_.control_points[i]) continue;
      position(fmt::format("control point p{}", i), bezier->curve.controlPoint(static_cast<int>(i)),
               *problem_.control_points[i]);
    }
  }

  void ends(const Path& path) {
    const Segment& first = path.segments.front();
    const Segment& last = path.segments.back();
    position("start position", segmentStart(first), problem_.start.position);
    position("goal position", segmentEnd(last), problem_.goal.position);
    heading("start", endTangent(first, false),
            Heading{problem_.start.yaw_deg, problem_.start.pitch_deg});
    heading("goal", endTangent(last, true),
            Heading{problem_.goal.yaw_deg, problem_.goal.pitch_deg});
    speed("start", endSpeed(first, false), startSpeed(problem_));
    speed("goal", endSpeed(last, true), goalSpeed(problem_));
  }

  // Each waypoint must be a join, in order; joins in between are allowed.
  void waypoints(const Path& path) {
    std::size_t join = 0;  // joins are the ends of segments 0 .. size − 2
    const std::size_t joins = path.segments.size() - 1;
    for (std::size_t w = 0; w < problem_.waypoints.size(); ++w) {
      const Waypoint& waypoint = problem_.waypoints[w];
      std::size_t found = join;
      const double tolerance = positionTolerance(waypoint.position.norm());
      while (found < joins &&
             !((segmentEnd(path.segments[found]) - waypoint.position).norm() <= tolerance)) {
        ++found;
      }
      const std::string what = fmt::format("waypoint {}", w);
      if (found >= joins) {
        out_.push_back(fmt::format("{} is not a join of the path (within {:.6g} m, in order)", what,
                                   tolerance));
        continue;
      }
      const Segment& left = path.segments[found];
      const Segment& right = path.segments[found + 1];
      if (waypoint.heading) {
        heading(what + " incoming", endTangent(left, true), *waypoint.heading);
        heading(what + " outgoing", endTangent(right, false), *waypoint.heading);
        if (waypoint.speed) {
          speed(what + " incoming", endSpeed(left, true), *waypoint.speed);
          speed(what + " outgoing", endSpeed(right, false), *waypoint.speed);
        }
      }
      join = found + 1;
    }
  }

  std::vector<std::string> take() { return std::move(out_); }

 private:
  // Positions of norm up to `magnitude` are compared: the scale's part plus their rounding.
  double positionTolerance(double magnitude) const {
    return position_tolerance_ + kRoundingFactor * kEpsilon * magnitude;
  }

  const Problem& problem_;
  const ConstraintChecks& checks_;
  double position_tolerance_;
  std::vector<std::string> out_;
};

}  // namespace

double scenarioScale(const Problem& problem) {
  Point low = problem.start.position;
  Point high = problem.start.position;
  const auto include = [&](const Point& p) {
    if (p.size() != low.size()) return;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  };
  include(problem.goal.position);
  for (const auto& waypoint : problem.waypoints) include(waypoint.position);
  for (const auto& point : problem.control_points) {
    if (point) include(*point);
  }
  double scale = (high - low).norm();
  if (!(scale > 0.0)) {
    scale = std::max(problem.start.speed.value_or(0.0), problem.goal.speed.value_or(0.0));
  }
  return std::max(scale, std::numeric_limits<double>::min());
}

std::vector<std::string> constraintViolations(const Path& path, const Problem& problem,
                                              const ConstraintChecks& checks) {
  Checker checker(problem, checks);
  if (path.segments.empty()) return {"the path has no segment"};
  if (checks.fixed_control_points && !problem.control_points.empty()) {
    checker.controlPoints(path);
  } else {
    checker.ends(path);
  }
  // Waypoints of a plan block are the planner's polyline, a means and not the scenario's
  // constraint: a smoother may leave them (ompl-smoothing shortcuts them by design).
  if (!problem.waypoints.empty() && !problem.plan) checker.waypoints(path);
  return checker.take();
}

}  // namespace smoothbench
