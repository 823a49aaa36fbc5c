#include "solvers/problem.hpp"

#include "solvers/parameters.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace smoothbench {
namespace {

constexpr const char* kSpeedNeedsHeadingRule =
    "needs a heading (yaw_deg, and pitch_deg in 3D): a speed fixes |P'| along a given tangent, "
    "and at a free-heading waypoint the solver chooses the tangent";
constexpr const char* kZeroCurvatureNeedsHeadingRule =
    "needs a heading (yaw_deg, and pitch_deg in 3D): zero curvature fixes p_{n-2} on the given "
    "tangent line";
constexpr const char* kOutsideObstaclesRule =
    "start, goal and waypoints must lie strictly outside every obstacle";
constexpr const char* kDistinctPointsRule =
    "consecutive points of the path (start, waypoints, goal) must differ";
constexpr const char* kControlPointsWithWaypointsRule =
    "cannot be combined with waypoints (explicit control points describe one curve)";

std::string where(const Problem& problem) {
  return problem.source.empty() ? std::string("problem '" + problem.name + "'") : problem.source;
}

bool finitePoint(const Point& p) {
  return p.allFinite();
}

// Junction j (0 start, last goal) by its field name, for messages.
std::string junctionName(const Problem& problem, int junction) {
  if (junction == 0) return "start";
  if (junction == segmentCount(problem)) return "goal";
  return "waypoints[" + std::to_string(junction - 1) + "]";
}

std::string fieldError(const Problem& problem, const std::string& field, const std::string& rule) {
  return where(problem) + ": field '" + field + "': " + rule;
}

std::string dimensionRule(const Problem& problem) {
  return "must have " + std::to_string(problem.dim) + " finite coordinates";
}

// Names are built only on failure: a chain of 1000 waypoints is validated before every solve.
Status validateWaypoint(const Problem& problem, size_t index) {
  const Waypoint& waypoint = problem.waypoints[index];
  const auto field = [&](const char* name) {
    return "waypoints[" + std::to_string(index) + "]." + name;
  };
  if (waypoint.position.size() != problem.dim || !finitePoint(waypoint.position))
    return Error{fieldError(problem, field("position"), dimensionRule(problem))};
  if (waypoint.heading) {
    if (!std::isfinite(waypoint.heading->yaw_deg))
      return Error{fieldError(problem, field("yaw_deg"), "must be finite")};
    if (!std::isfinite(waypoint.heading->pitch_deg))
      return Error{fieldError(problem, field("pitch_deg"), "must be finite")};
  }
  if (waypoint.speed) {
    if (!(std::isfinite(*waypoint.speed) && *waypoint.speed > 0.0)) {
      return Error{fieldError(problem, field("speed"),
                              "= " + formatNumber(*waypoint.speed) + ": must be finite and > 0")};
    }
    if (!waypoint.heading)
      return Error{fieldError(problem, field("speed"), kSpeedNeedsHeadingRule)};
  }
  if (waypoint.zero_curvature && !waypoint.heading)
    return Error{fieldError(problem, field("zero_curvature"), kZeroCurvatureNeedsHeadingRule)};
  return okStatus();
}

std::string pointText(const Point& p) {
  std::string text = "[";
  for (Eigen::Index c = 0; c < p.size(); ++c) {
    if (c > 0) text += ", ";
    text += formatNumber(p[c]);
  }
  return text + "]";
}

// Start, goal and waypoints must lie strictly outside every obstacle: a path through a point on or
// inside an obstacle collides whatever the solver does. Names are built only on failure.
Status validateClearOfObstacles(const Problem& problem) {
  for (int j = 0; j <= segmentCount(problem); ++j) {
    const Point& p = junctionPosition(problem, j);
    for (size_t k = 0; k < problem.obstacles.size(); ++k) {
      const Obstacle& obstacle = problem.obstacles[k];
      const double distance = (p - obstacle.center).norm();
      if (distance > obstacle.radius) continue;
      return Error{where(problem) + ": field '" + junctionName(problem, j) + ".position' = " +
                   pointText(p) + ": lies " + (distance == obstacle.radius ? "on" : "inside") +
                   " obstacles[" + std::to_string(k) + "] (centre " + pointText(obstacle.center) +
                   "): distance " + "to its centre " + formatNumber(distance) + " <= radius " +
                   formatNumber(obstacle.radius) + "; " + kOutsideObstaclesRule};
    }
  }
  return okStatus();
}

}  // namespace

Status validateProblem(const Problem& problem) {
  if (problem.dim != 2 && problem.dim != 3) {
    return Error{
        fieldError(problem, "dim", "= " + std::to_string(problem.dim) + ": must be 2 or 3")};
  }
  const auto check_point = [&](const Point& p, const std::string& field) -> Status {
    if (p.size() != problem.dim || !finitePoint(p))
      return Error{fieldError(problem, field, dimensionRule(problem))};
    return okStatus();
  };
  for (const auto& [pose, label] :
       {std::pair{&problem.start, "start"}, std::pair{&problem.goal, "goal"}}) {
    const std::string base(label);
    if (auto s = check_point(pose->position, base + ".position"); !s) return s;
    if (!std::isfinite(pose->yaw_deg))
      return Error{fieldError(problem, base + ".yaw_deg", "must be finite")};
    if (!std::isfinite(pose->pitch_deg))
      return Error{fieldError(problem, base + ".pitch_deg", "must be finite")};
    if (pose->speed && !(std::isfinite(*pose->speed) && *pose->speed > 0.0)) {
      return Error{fieldError(problem, base + ".speed",
                              "= " + formatNumber(*pose->speed) + ": must be finite and > 0")};
    }
  }
  for (size_t i = 0; i < problem.waypoints.size(); ++i) {
    if (auto s = validateWaypoint(problem, i); !s) return s;
  }
  // Consecutive points of the path must differ: a segment between equal points has no chord
  // (default speeds 0) and no direction.
  for (int j = 0; j < segmentCount(problem) && !problem.waypoints.empty(); ++j) {
    if (junctionPosition(problem, j) == junctionPosition(problem, j + 1)) {
      const int waypoint = j < static_cast<int>(problem.waypoints.size()) ? j : j - 1;
      return Error{fieldError(problem, "waypoints[" + std::to_string(waypoint) + "].position",
                              "coincides with " + junctionName(problem, waypoint == j ? j : j + 1) +
                                  ".position: " + kDistinctPointsRule)};
    }
  }
  if (!problem.waypoints.empty() && !problem.control_points.empty()) {
    return Error{fieldError(problem, "control_points", kControlPointsWithWaypointsRule)};
  }
  for (size_t i = 0; i < problem.control_points.size(); ++i) {
    if (problem.control_points[i]) {
      if (auto s =
              check_point(*problem.control_points[i], "control_points[" + std::to_string(i) + "]");
          !s)
        return s;
    }
  }
  for (size_t i = 0; i < problem.weights.size(); ++i) {
    for (size_t k = 0; k < problem.weights[i].size(); ++k) {
      const double w = problem.weights[i][k];
      if (!(std::isfinite(w) && w >= 0.0)) {
        return Error{fieldError(problem,
                                "weights[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                                "= " + formatNumber(w) + ": must be finite and >= 0")};
      }
    }
  }
  if (!(std::isfinite(problem.turning_radius) && problem.turning_radius > 0.0)) {
    return Error{
        fieldError(problem, "turning_radius",
                   "= " + formatNumber(problem.turning_radius) + ": must be finite and > 0")};
  }
  if (!(problem.max_climb_deg > 0.0 && problem.max_climb_deg < 90.0)) {
    return Error{fieldError(problem, "max_climb_deg",
                            "= " + formatNumber(problem.max_climb_deg) + ": must be in (0, 90)")};
  }
  for (size_t i = 0; i < problem.obstacles.size(); ++i) {
    const std::string base = "obstacles[" + std::to_string(i) + "]";
    if (auto s = check_point(problem.obstacles[i].center, base + ".center"); !s) return s;
    const double r = problem.obstacles[i].radius;
    if (!(std::isfinite(r) && r > 0.0)) {
      return Error{fieldError(problem, base + ".radius",
                              "= " + formatNumber(r) + ": must be finite and > 0")};
    }
  }
  return validateClearOfObstacles(problem);
}

Point headingVector(double yaw_deg, double pitch_deg, int dim) {
  const double yaw = yaw_deg * std::numbers::pi / 180.0;
  const double pitch = pitch_deg * std::numbers::pi / 180.0;
  Point u(dim);
  if (dim == 2) {
    u << std::cos(yaw), std::sin(yaw);
  } else {
    u << std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch);
  }
  return u;
}

int segmentCount(const Problem& problem) {
  return static_cast<int>(problem.waypoints.size()) + 1;
}

const Point& junctionPosition(const Problem& problem, int junction) {
  if (junction == 0) return problem.start.position;
  if (junction == segmentCount(problem)) return problem.goal.position;
  return problem.waypoints[static_cast<size_t>(junction - 1)].position;
}

double segmentChord(const Problem& problem, int segment) {
  return (junctionPosition(problem, segment + 1) - junctionPosition(problem, segment)).norm();
}

double startSpeed(const Problem& problem) {
  return problem.start.speed.value_or(segmentChord(problem, 0));
}

double goalSpeed(const Problem& problem) {
  return problem.goal.speed.value_or(segmentChord(problem, segmentCount(problem) - 1));
}

double waypointSpeed(const Problem& problem, int index) {
  const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(index)];
  return waypoint.speed.value_or(0.5 *
                                 (segmentChord(problem, index) + segmentChord(problem, index + 1)));
}

Expected<Point> waypointTangent(const Problem& problem, int index) {
  const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(index)];
  if (waypoint.heading) {
    return headingVector(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, problem.dim);
  }
  const Point& before = junctionPosition(problem, index);
  const Point& after = junctionPosition(problem, index + 2);
  const Point sum =
      (waypoint.position - before).normalized() + (after - waypoint.position).normalized();
  const double norm = sum.norm();
  // |e_in + e_out| = 2 cos(θ/2) for a turn by θ: below 1e-9 the path turns back on itself within
  // ~1e-9 rad and the bisector's direction is mostly round-off.
  if (!(norm >= kMinBisectorNorm)) {
    return Error{where(problem) + ": field 'waypoints[" + std::to_string(index) +
                 "]': free heading undefined: the path reverses there (the legs in and out are "
                 "antiparallel, so their bisector vanishes); give yaw_deg" +
                 std::string(problem.dim == 3 ? " and pitch_deg" : "")};
  }
  return Point(sum / norm);
}

EndControlPoints startControlPoints(const Problem& problem) {
  const int n = problem.degree;
  const Point u = headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim);
  EndControlPoints points;
  points.p0 = problem.start.position;
  points.p1 = points.p0 + (startSpeed(problem) / n) * u;
  points.p2 = 2.0 * points.p1 - points.p0;
  return points;
}

EndControlPoints goalControlPoints(const Problem& problem) {
  const int n = problem.degree;
  const Point u = headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim);
  EndControlPoints points;
  points.p0 = problem.goal.position;
  points.p1 = points.p0 - (goalSpeed(problem) / n) * u;
  points.p2 = 2.0 * points.p1 - points.p0;
  return points;
}

Expected<BezierTemplate> bezierTemplate(const Problem& problem) {
  const int n = problem.degree;
  if (n < kMinProblemDegree || n > kMaxDegree) {
    return Error{where(problem) + ": field 'degree' = " + std::to_string(n) +
                 ": must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                 std::to_string(kMaxDegree) + "]"};
  }
  BezierTemplate result;
  result.points = ControlPoints::Zero(n + 1, problem.dim);

  if (!problem.waypoints.empty()) {
    return Error{
        where(problem) + ": field 'waypoints' has " + std::to_string(problem.waypoints.size()) +
        " entries: a single Bézier curve cannot pass through waypoints (a chain of " +
        std::to_string(segmentCount(problem)) + " segments is built by solvers/bezier_chain.hpp)"};
  }
  if (!problem.control_points.empty()) {
    if (static_cast<int>(problem.control_points.size()) != n + 1) {
      return Error{where(problem) + ": field 'control_points' has " +
                   std::to_string(problem.control_points.size()) +
                   " entries: must have degree + 1 = " + std::to_string(n + 1)};
    }
    for (int i = 0; i <= n; ++i) {
      const auto& p = problem.control_points[static_cast<size_t>(i)];
      if (p) {
        result.points.row(i) = p->transpose();
      } else {
        result.movable |= MovableMask{1} << i;
      }
    }
    return result;
  }

  if (problem.end_curvature_zero && n < 5) {
    return Error{where(problem) + ": field 'end_curvature_zero' = true with 'degree' = " +
                 std::to_string(n) + ": needs degree >= 5 so that p2 and p_{n-2} are distinct"};
  }
  const EndControlPoints start = startControlPoints(problem);
  const EndControlPoints goal = goalControlPoints(problem);
  result.points.row(0) = start.p0.transpose();
  result.points.row(1) = start.p1.transpose();
  result.points.row(n - 1) = goal.p1.transpose();
  result.points.row(n) = goal.p0.transpose();
  MovableMask fixed = (MovableMask{1} << 0) | (MovableMask{1} << 1) | (MovableMask{1} << (n - 1)) |
                      (MovableMask{1} << n);
  if (problem.end_curvature_zero) {
    result.points.row(2) = start.p2.transpose();
    result.points.row(n - 2) = goal.p2.transpose();
    fixed |= (MovableMask{1} << 2) | (MovableMask{1} << (n - 2));
  }
  result.movable = lowBits(n + 1) & ~fixed;
  return result;
}

}  // namespace smoothbench
