#include "solvers/obstacle_splitting.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

/// Lowest degree of a chain with waypoints (bezier_chain.hpp).
constexpr int kMinSplitDegree = 5;
/// Closer to the centre than this fraction of the radius, the direction v/|v| is rounding noise.
constexpr double kCentreTolerance = 1e-9;
/// Below this fraction of |C'| the tangent's component perpendicular to v counts as zero.
constexpr double kTangentTolerance = 1e-9;
/// |C'| below this fraction of the segment's control-point scale counts as a stop.
constexpr double kZeroSpeedRelative = 1e-12;

constexpr const char* kPrefix = "obstacle avoidance (split): ";

std::string pointText(const Point& p) {
  std::string text = "[";
  for (Eigen::Index c = 0; c < p.size(); ++c) {
    if (c > 0) text += ", ";
    text += formatNumber(p[c]);
  }
  return text + "]";
}

std::string obstacleName(int k) {
  return "obstacles[" + std::to_string(k) + "]";
}

// The field name of junction j of `problem` (0 start, last goal).
std::string junctionName(const Problem& problem, int j) {
  if (j == 0) return "start";
  if (j == segmentCount(problem)) return "goal";
  return "waypoints[" + std::to_string(j - 1) + "]";
}

Heading headingOf(const Point& u) {
  Heading heading;
  heading.yaw_deg = std::atan2(u[1], u[0]) * 180.0 / std::numbers::pi;
  if (u.size() == 3) {
    heading.pitch_deg = std::atan2(u[2], std::hypot(u[0], u[1])) * 180.0 / std::numbers::pi;
  }
  return heading;
}

// "obstacles[2] is hit: clearance -0.3 m (inside) on segment 1 at t = 0.4", or "... is too close:
// clearance 0.02 m, below clearance_margin/2 = 0.05 m ...".
std::string clearanceText(const PathClearance& clearance, double required) {
  std::string text = obstacleName(clearance.obstacle);
  if (clearance.clearance <= 0.0) {
    text += " is hit: clearance " + formatNumber(clearance.clearance) + " m (" +
            (clearance.clearance < 0.0 ? "inside" : "touching") + ")";
  } else {
    text += " is too close: clearance " + formatNumber(clearance.clearance) +
            " m, below clearance_margin/2 = " + formatNumber(required) + " m";
  }
  return text + " on segment " + std::to_string(clearance.segment) +
         " at t = " + formatNumber(clearance.parameter);
}

void addDiagnostics(Result& result, const std::vector<SplitJunction>& junctions,
                    const PathClearance& clearance) {
  std::string positions = "[";
  std::string obstacles = "[";
  for (size_t i = 0; i < junctions.size(); ++i) {
    if (i > 0) {
      positions += ", ";
      obstacles += ", ";
    }
    positions += pointText(junctions[i].position);
    obstacles += std::to_string(junctions[i].obstacle);
  }
  result.diagnostics.set("splits", static_cast<std::int64_t>(junctions.size()));
  result.diagnostics.set("split_junctions", positions + "]");
  result.diagnostics.set("split_obstacles", obstacles + "]");
  result.diagnostics.set("clearance", clearance.clearance);
  result.diagnostics.set("clearance_obstacle", static_cast<std::int64_t>(clearance.obstacle));
}

Result collision(Result last, std::string message, const std::vector<SplitJunction>& junctions,
                 const PathClearance& clearance) {
  last.status = SolveStatus::kCollision;
  last.message = kPrefix + std::move(message);
  last.summary.path_kind = PathKind::kLastIterate;
  addDiagnostics(last, junctions, clearance);
  return last;
}

// Why no split can help, or empty: a given point too close, or a problem that cannot be a chain.
std::string splitImpossible(const Problem& problem, double required) {
  for (int j = 0; j <= segmentCount(problem); ++j) {
    int k = -1;
    const double clearance = pointClearance(junctionPosition(problem, j), problem.obstacles, &k);
    if (clearance < required) {
      return junctionName(problem, j) + ".position " + pointText(junctionPosition(problem, j)) +
             " has clearance " + formatNumber(clearance) + " m from " + obstacleName(k) +
             ", below clearance_margin/2 = " + formatNumber(required) +
             " m: every path through it comes that close (lower clearance_margin)";
    }
  }
  if (!problem.control_points.empty()) {
    return "cannot split a path given by explicit control_points (they describe one curve)";
  }
  if (problem.degree < kMinSplitDegree) {
    return "cannot split at degree " + std::to_string(problem.degree) +
           ": a chain through a new junction needs degree >= 5";
  }
  return {};
}

}  // namespace

Expected<SplitJunction> splitJunction(const Problem& problem, const Path& path,
                                      const PathClearance& hit, double clearance_margin) {
  const std::string name = obstacleName(hit.obstacle);
  if (hit.segment < 0 || hit.segment >= static_cast<int>(path.segments.size()) ||
      hit.obstacle < 0 || hit.obstacle >= static_cast<int>(problem.obstacles.size())) {
    return Error{"no closest point to split at (clearance " + formatNumber(hit.clearance) + ")"};
  }
  const auto* bezier = std::get_if<BezierSegment>(&path.segments[static_cast<size_t>(hit.segment)]);
  if (!bezier) {
    return Error{"cannot split at " + name + ": segment " + std::to_string(hit.segment) +
                 " is not a Bezier curve"};
  }
  const BezierCurve& curve = bezier->curve;
  const Obstacle& obstacle = problem.obstacles[static_cast<size_t>(hit.obstacle)];
  const double t = hit.parameter;
  const Point closest = curve.evaluate(t);
  const Point v = closest - obstacle.center;
  const double distance = v.norm();
  if (!(distance > kCentreTolerance * obstacle.radius)) {
    return Error{"cannot split at " + name + ": the path passes through its centre " +
                 pointText(obstacle.center) + " (segment " + std::to_string(hit.segment) +
                 ", t = " + formatNumber(t) + "), so the side to put the junction on is undefined"};
  }
  const Point radial = v / distance;

  const Point derivative = curve.derivative(t, 1);
  double scale = 0.0;
  for (int i = 0; i < curve.degree(); ++i) {
    scale = std::max(scale, (curve.controlPoint(i + 1) - curve.controlPoint(i)).norm());
  }
  const double speed = derivative.norm();
  const Point across = derivative - derivative.dot(radial) * radial;
  if (!(speed > kZeroSpeedRelative * curve.degree() * scale) ||
      !(across.norm() > kTangentTolerance * speed)) {
    return Error{"cannot split at " + name + ": the tangent at the closest point " +
                 pointText(closest) + " is undefined (" +
                 (speed > kZeroSpeedRelative * curve.degree() * scale
                      ? "the path heads straight at the centre"
                      : "the speed vanishes there") +
                 ")"};
  }

  SplitJunction junction;
  junction.position = obstacle.center + (obstacle.radius + clearance_margin) * radial;
  junction.tangent = across / across.norm();
  junction.speed = curve.degree() * 0.5 * obstacle.radius;
  junction.obstacle = hit.obstacle;

  const double required = 0.5 * clearance_margin;
  for (size_t k = 0; k < problem.obstacles.size(); ++k) {
    if (static_cast<int>(k) == hit.obstacle) continue;
    const Obstacle& other = problem.obstacles[k];
    const double clearance = (junction.position - other.center).norm() - other.radius;
    if (clearance < required) {
      return Error{
          "cannot split at " + name + ": its junction " + pointText(junction.position) +
          " would lie " + (clearance <= 0.0 ? "inside " : "within clearance_margin/2 of ") +
          obstacleName(static_cast<int>(k)) + " (clearance " + formatNumber(clearance) + " m)"};
    }
  }
  return junction;
}

Problem withSplitJunction(const Problem& problem, int segment, const SplitJunction& junction) {
  Problem result = problem;
  Waypoint waypoint;
  waypoint.position = junction.position;
  waypoint.heading = headingOf(junction.tangent);
  waypoint.speed = junction.speed;
  waypoint.zero_curvature = true;
  result.waypoints.insert(result.waypoints.begin() + segment, std::move(waypoint));
  return result;
}

Result solveAvoidingObstacles(const Problem& problem, const SplitSettings& settings,
                              const ChainSolver& solve) {
  Result result = solve(problem);
  if (!result.ok() || problem.obstacles.empty()) return result;
  const double required = 0.5 * settings.clearance_margin;
  std::vector<SplitJunction> junctions;
  PathClearance clearance = pathClearance(result.path, problem.obstacles);
  Problem current;
  for (;;) {
    if (clearance.clearance >= required) {
      addDiagnostics(result, junctions, clearance);
      // A default end speed (the adjacent chord) follows the split polyline, by construction (see
      // the header): the answer then declares its end speeds free of the unsplit chord.
      if (!junctions.empty() && (!problem.start.speed || !problem.goal.speed)) {
        result.summary.free_end_speed = true;
      }
      return result;
    }
    const std::string after = " after " + std::to_string(junctions.size()) + " split(s)";
    if (std::isnan(clearance.clearance)) {
      Result failed =
          collision(std::move(result), "the path's clearance is undefined (NaN)" + after, junctions,
                    clearance);
      failed.status = SolveStatus::kNumericalFailure;
      return failed;
    }
    if (const std::string why = splitImpossible(problem, required); !why.empty()) {
      return collision(std::move(result), clearanceText(clearance, required) + after + "; " + why,
                       junctions, clearance);
    }
    if (static_cast<int>(junctions.size()) >= settings.max_splits) {
      return collision(std::move(result),
                       clearanceText(clearance, required) + after +
                           " (max_splits = " + std::to_string(settings.max_splits) + ")",
                       junctions, clearance);
    }
    auto junction = splitJunction(problem, result.path, clearance, settings.clearance_margin);
    if (!junction) {
      return collision(std::move(result),
                       clearanceText(clearance, required) + after + "; " + junction.error(),
                       junctions, clearance);
    }
    if (junctions.empty()) current = problem;
    Problem next = withSplitJunction(current, clearance.segment, *junction);
    if (auto valid = validateProblem(next); !valid) {
      return collision(std::move(result),
                       clearanceText(clearance, required) + after +
                           "; the new junction makes an invalid chain: " + valid.error(),
                       junctions, clearance);
    }
    Result solved = solve(next);
    junctions.push_back(*junction);
    if (!solved.ok()) {
      solved.message = kPrefix + std::string("solve failed after ") +
                       std::to_string(junctions.size()) + " split(s) (the last for " +
                       obstacleName(junction->obstacle) + "): " + solved.message;
      addDiagnostics(solved, junctions, clearance);
      return solved;
    }
    current = std::move(next);
    result = std::move(solved);
    clearance = pathClearance(result.path, problem.obstacles);
  }
}

}  // namespace smoothbench
