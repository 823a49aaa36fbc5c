#include "solvers/problem.hpp"

#include "solvers/parameters.hpp"

#include <math.h>  // sincos (glibc)

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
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

// The checks below return true when their rules hold, and otherwise false with `error` set (the
// first broken rule). They run inside every timed solve, so the success path builds no text and
// allocates nothing: a failure's text is made by a lambda that only fail() calls, out of line.

// A broken rule: the field (named as in the scenario format), its value, the rule.
struct Breach {
  std::string field;
  std::string value;
  std::string rule;
};

std::string where(const Problem& problem) {
  return problem.source.empty() ? std::string("problem '" + problem.name + "'") : problem.source;
}

// Sets "<where>: field '<field>' = <value>: <rule>" (the form of the scenario loader's messages).
template <class Describe>
[[gnu::cold, gnu::noinline]] bool fail(Error& error, const Problem& problem, Describe describe) {
  const Breach breach = describe();
  error.message =
      where(problem) + ": field '" + breach.field + "' = " + breach.value + ": " + breach.rule;
  return false;
}

// Junction j (0 start, last goal) by its field name, for messages.
std::string junctionName(const Problem& problem, int junction) {
  if (junction == 0) return "start";
  if (junction == segmentCount(problem)) return "goal";
  return "waypoints[" + std::to_string(junction - 1) + "]";
}

std::string listText(const double* values, Eigen::Index count) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < count; ++i) {
    if (i > 0) out += ',';
    out += formatNumber(values[i]);
  }
  out += ']';
  return out;
}

std::string pointText(const Point& p) {
  return listText(p.data(), p.size());
}

std::string indexed(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

// A point of the problem: `dim` coordinates, all finite. `field` names it (called on failure).
template <class FieldName>
bool checkPoint(const Problem& problem, const Point& p, FieldName field, Error& error) {
  if (p.size() != problem.dim) {
    return fail(error, problem, [&] {
      const std::string dim = std::to_string(problem.dim);
      return Breach{field(), pointText(p), "must have " + dim + " coordinates (dim = " + dim + ")"};
    });
  }
  // x − x is +0 for a finite x and NaN for ±inf or NaN: one test for all coordinates, no branch
  // per coordinate (cheaper than allFinite() here).
  double zero = 0.0;
  for (Eigen::Index c = 0; c < p.size(); ++c) zero += p[c] - p[c];
  if (!(zero == 0.0)) {
    return fail(error, problem, [&] { return Breach{field(), pointText(p), "must be finite"}; });
  }
  return true;
}

// A speed or a length in metres: finite and > 0.
template <class FieldName>
bool checkPositive(const Problem& problem, double value, FieldName field, const char* meaning,
                   Error& error) {
  if (!std::isfinite(value)) {
    return fail(error, problem, [&] {
      return Breach{field(), formatNumber(value), "must be a finite number"};
    });
  }
  if (!(value > 0.0)) {
    return fail(error, problem, [&] {
      return Breach{field(), formatNumber(value), std::string("must be > 0 (") + meaning + ")"};
    });
  }
  return true;
}

// The rules bezierTemplate needs to build a control polygon at all (so it checks them too, for a
// caller that did not validate): dimension, degree, zero-curvature ends, explicit point count.
bool checkShape(const Problem& problem, Error& error) {
  if (problem.dim != 2 && problem.dim != 3) {
    return fail(error, problem, [&] {
      return Breach{"dim", std::to_string(problem.dim), "must be 2 or 3"};
    });
  }
  if (problem.degree < kMinProblemDegree || problem.degree > kMaxDegree) {
    return fail(error, problem, [&] {
      return Breach{"degree", std::to_string(problem.degree),
                    "must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                        std::to_string(kMaxDegree) + "]"};
    });
  }
  if (problem.end_curvature_zero && problem.degree < 5) {
    return fail(error, problem, [&] {
      return Breach{"end_curvature_zero", "true",
                    "needs degree >= 5 so that p2 and p_{n-2} are distinct (degree is " +
                        std::to_string(problem.degree) + ")"};
    });
  }
  const std::size_t points = static_cast<std::size_t>(problem.degree) + 1;
  if (!problem.control_points.empty() && problem.control_points.size() != points) {
    return fail(error, problem, [&] {
      return Breach{"control_points", std::to_string(problem.control_points.size()) + " entries",
                    "must have degree + 1 = " + std::to_string(points) +
                        " entries (a point, or null for a movable one)"};
    });
  }
  return true;
}

bool checkPose(const Problem& problem, const Pose& pose, const char* label, Error& error) {
  const auto field = [label](const char* member) { return std::string(label) + "." + member; };
  if (!checkPoint(
          problem, pose.position, [&] { return field("position"); }, error))
    return false;
  if (!std::isfinite(pose.yaw_deg)) {
    return fail(error, problem, [&] {
      return Breach{field("yaw_deg"), formatNumber(pose.yaw_deg), "must be a finite number"};
    });
  }
  if (!std::isfinite(pose.pitch_deg)) {
    return fail(error, problem, [&] {
      return Breach{field("pitch_deg"), formatNumber(pose.pitch_deg), "must be a finite number"};
    });
  }
  return !pose.speed ||
         checkPositive(
             problem, *pose.speed, [&] { return field("speed"); }, "|P'| at this end", error);
}

// The default end speed is the chord length: with the ends at one position it would be 0.
// With waypoints the chain's end speeds default to the first and last legs (a loop is fine).
bool checkCoincidentEnds(const Problem& problem, Error& error) {
  if (problem.waypoints.empty() && problem.start.position == problem.goal.position &&
      (!problem.start.speed || !problem.goal.speed)) {
    return fail(error, problem, [&] {
      return Breach{problem.start.speed ? "goal.speed" : "start.speed", "(missing)",
                    "required when start and goal positions coincide (the default, the chord "
                    "length, would be 0)"};
    });
  }
  return true;
}

bool checkControlPoints(const Problem& problem, Error& error) {
  for (std::size_t i = 0; i < problem.control_points.size(); ++i) {
    if (!problem.control_points[i]) continue;
    const auto field = [i] { return indexed("control_points", i); };
    if (!checkPoint(problem, *problem.control_points[i], field, error)) return false;
  }
  return true;
}

bool checkWeights(const Problem& problem, Error& error) {
  for (std::size_t i = 0; i < problem.weights.size(); ++i) {
    const std::vector<double>& setting = problem.weights[i];
    const auto setting_text = [&] {
      return listText(setting.data(), static_cast<Eigen::Index>(setting.size()));
    };
    if (setting.size() < 2 || setting.size() > 4) {
      return fail(error, problem, [&] {
        return Breach{indexed("weights", i), setting_text(),
                      "must have 2 to 4 weights [w1, w2[, w3[, w4]]]"};
      });
    }
    // The usual case in one pass without branches: every weight finite (w − w = +0) and >= 0,
    // one > 0. Otherwise the loop below finds the first broken rule.
    double zero = 0.0;
    bool all_non_negative = true;
    bool any_positive = false;
    for (const double w : setting) {
      zero += w - w;
      all_non_negative = all_non_negative & (w >= 0.0);
      any_positive = any_positive | (w > 0.0);
    }
    if (zero == 0.0 && all_non_negative && any_positive) continue;
    any_positive = false;
    for (std::size_t k = 0; k < setting.size(); ++k) {
      const double w = setting[k];
      if (!std::isfinite(w)) {
        return fail(error, problem, [&] {
          return Breach{indexed(indexed("weights", i), k), formatNumber(w),
                        "must be a finite number"};
        });
      }
      if (w < 0.0) {
        return fail(error, problem, [&] {
          return Breach{indexed(indexed("weights", i), k), formatNumber(w),
                        "must be >= 0 (weights are non-negative)"};
        });
      }
      any_positive = any_positive || w > 0.0;
    }
    if (!any_positive) {
      return fail(error, problem, [&] {
        return Breach{indexed("weights", i), setting_text(), "at least one weight must be > 0"};
      });
    }
  }
  return true;
}

bool checkTurnAndClimb(const Problem& problem, Error& error) {
  if (!checkPositive(
          problem, problem.turning_radius, [] { return "turning_radius"; }, "metres", error)) {
    return false;
  }
  if (!(problem.max_climb_deg > 0.0 && problem.max_climb_deg < 90.0)) {
    return fail(error, problem, [&] {
      return Breach{"max_climb_deg", formatNumber(problem.max_climb_deg),
                    "must be in (0, 90) degrees"};
    });
  }
  return true;
}

bool checkObstacles(const Problem& problem, Error& error) {
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const auto field = [i](const char* member) { return indexed("obstacles", i) + "." + member; };
    const Obstacle& obstacle = problem.obstacles[i];
    if (!checkPoint(
            problem, obstacle.center, [&] { return field("center"); }, error) ||
        !checkPositive(
            problem, obstacle.radius, [&] { return field("radius"); }, "metres", error)) {
      return false;
    }
  }
  return true;
}

// Start, goal and waypoints must lie strictly outside every obstacle: a path through a point on or
// inside an obstacle collides whatever the solver does.
bool checkClearOfObstacles(const Problem& problem, Error& error) {
  if (problem.obstacles.empty()) return true;
  for (int j = 0; j <= segmentCount(problem); ++j) {
    const Point& p = junctionPosition(problem, j);
    for (std::size_t k = 0; k < problem.obstacles.size(); ++k) {
      const Obstacle& obstacle = problem.obstacles[k];
      const double distance = (p - obstacle.center).norm();
      if (distance > obstacle.radius) continue;
      return fail(error, problem, [&] {
        return Breach{junctionName(problem, j) + ".position", pointText(p),
                      std::string("lies ") + (distance == obstacle.radius ? "on" : "inside") +
                          " obstacles[" + std::to_string(k) + "] (centre " +
                          pointText(obstacle.center) + "): distance to its centre " +
                          formatNumber(distance) + " <= radius " + formatNumber(obstacle.radius) +
                          "; " + kOutsideObstaclesRule};
      });
    }
  }
  return true;
}

// Waypoints: each point and heading finite, a speed only with a heading; consecutive points of
// the path (start, waypoints, goal) distinct; no explicit control points beside them. Names are
// built only on failure: a chain of 1000 waypoints is validated before every solve.
bool checkWaypoints(const Problem& problem, Error& error) {
  for (std::size_t i = 0; i < problem.waypoints.size(); ++i) {
    const Waypoint& waypoint = problem.waypoints[i];
    const auto field = [i](const char* member) { return indexed("waypoints", i) + "." + member; };
    if (!checkPoint(
            problem, waypoint.position, [&] { return field("position"); }, error))
      return false;
    if (waypoint.heading) {
      if (!std::isfinite(waypoint.heading->yaw_deg)) {
        return fail(error, problem, [&] {
          return Breach{field("yaw_deg"), formatNumber(waypoint.heading->yaw_deg),
                        "must be a finite number"};
        });
      }
      if (!std::isfinite(waypoint.heading->pitch_deg)) {
        return fail(error, problem, [&] {
          return Breach{field("pitch_deg"), formatNumber(waypoint.heading->pitch_deg),
                        "must be a finite number"};
        });
      }
    }
    if (waypoint.speed) {
      if (!checkPositive(
              problem, *waypoint.speed, [&] { return field("speed"); }, "|P'| at the join", error))
        return false;
      if (!waypoint.heading) {
        return fail(error, problem, [&] {
          return Breach{field("speed"), formatNumber(*waypoint.speed), kSpeedNeedsHeadingRule};
        });
      }
    }
    if (waypoint.zero_curvature && !waypoint.heading) {
      return fail(error, problem, [&] {
        return Breach{field("zero_curvature"), "true", kZeroCurvatureNeedsHeadingRule};
      });
    }
  }
  // A segment between equal points has no chord (default speeds 0) and no direction.
  for (int j = 0; j < segmentCount(problem) && !problem.waypoints.empty(); ++j) {
    if (junctionPosition(problem, j) == junctionPosition(problem, j + 1)) {
      const int waypoint = j < static_cast<int>(problem.waypoints.size()) ? j : j - 1;
      return fail(error, problem, [&] {
        return Breach{indexed("waypoints", static_cast<std::size_t>(waypoint)) + ".position",
                      pointText(problem.waypoints[static_cast<std::size_t>(waypoint)].position),
                      "coincides with " + junctionName(problem, waypoint == j ? j : j + 1) +
                          ".position: " + kDistinctPointsRule};
      });
    }
  }
  if (!problem.waypoints.empty() && !problem.control_points.empty()) {
    return fail(error, problem, [&] {
      return Breach{"control_points", std::to_string(problem.control_points.size()) + " entries",
                    kControlPointsWithWaypointsRule};
    });
  }
  return true;
}

// The plan block: a known planner, a non-empty box holding start and goal, a positive budget
// and step, start and goal clear of the obstacles inflated by the margin.
bool checkPlan(const Problem& problem, Error& error) {
  if (!problem.plan) return true;
  const PlanRequest& plan = *problem.plan;
  if (plan.planner != "rrtstar") {
    return fail(error, problem, [&] {
      return Breach{"plan.planner", "\"" + plan.planner + "\"",
                    "unknown planner (known planners: rrtstar)"};
    });
  }
  if (!checkPoint(
          problem, plan.bounds_min, [] { return std::string("plan.bounds.min"); }, error) ||
      !checkPoint(
          problem, plan.bounds_max, [] { return std::string("plan.bounds.max"); }, error)) {
    return false;
  }
  for (int c = 0; c < problem.dim; ++c) {
    if (!(plan.bounds_min[c] < plan.bounds_max[c])) {
      return fail(error, problem, [&] {
        return Breach{
            "plan.bounds",
            "{min " + pointText(plan.bounds_min) + ", max " + pointText(plan.bounds_max) + "}",
            "is empty: coordinate " + std::to_string(c) + " of min must be < that of max"};
      });
    }
  }
  for (const char* end : {"start", "goal"}) {
    const Point& p =
        std::string_view(end) == "start" ? problem.start.position : problem.goal.position;
    if (p.size() != problem.dim) continue;  // checkPose's rule
    for (int c = 0; c < problem.dim; ++c) {
      if (p[c] < plan.bounds_min[c] || p[c] > plan.bounds_max[c]) {
        return fail(error, problem, [&] {
          return Breach{std::string(end) + ".position", pointText(p),
                        "lies outside plan.bounds (min " + pointText(plan.bounds_min) + ", max " +
                            pointText(plan.bounds_max) + "): the planner samples only inside"};
        });
      }
    }
  }
  if (plan.iterations <= 0) {
    return fail(error, problem, [&] {
      return Breach{"plan.iterations", std::to_string(plan.iterations),
                    "must be an integer > 0 (the planner's iteration budget)"};
    });
  }
  if (!checkPositive(
          problem, plan.range, [] { return std::string("plan.range"); },
          "metres, the longest edge added in one step", error)) {
    return false;
  }
  if (!std::isfinite(plan.margin) || plan.margin < 0.0) {
    return fail(error, problem, [&] {
      return Breach{"plan.margin", formatNumber(plan.margin),
                    "must be a finite number >= 0 (metres)"};
    });
  }
  for (const char* end : {"start", "goal"}) {
    const Point& p =
        std::string_view(end) == "start" ? problem.start.position : problem.goal.position;
    for (std::size_t k = 0; k < problem.obstacles.size(); ++k) {
      const Obstacle& obstacle = problem.obstacles[k];
      const double distance = (p - obstacle.center).norm();
      if (distance > obstacle.radius + plan.margin) continue;
      return fail(error, problem, [&] {
        return Breach{std::string(end) + ".position", pointText(p),
                      "lies within plan.margin " + formatNumber(plan.margin) + " of obstacles[" +
                          std::to_string(k) + "] (distance to its centre " +
                          formatNumber(distance) + " <= radius + margin " +
                          formatNumber(obstacle.radius + plan.margin) +
                          "): the planner starts and ends clear of the inflated obstacles"};
      });
    }
  }
  return true;
}

}  // namespace

// Flattened: the checks' calls cost more than their tests on the success path (the failure
// text is built out of line, in fail()).
[[gnu::flatten]] Status validateProblem(const Problem& problem) {
  Error error;  // an empty string: no allocation
  if (checkShape(problem, error) && checkPose(problem, problem.start, "start", error) &&
      checkPose(problem, problem.goal, "goal", error) && checkCoincidentEnds(problem, error) &&
      checkWaypoints(problem, error) && checkControlPoints(problem, error) &&
      checkWeights(problem, error) && checkTurnAndClimb(problem, error) &&
      checkObstacles(problem, error) && checkClearOfObstacles(problem, error) &&
      checkPlan(problem, error)) {
    return okStatus();
  }
  return error;
}

namespace {

// sin x and cos x in one call where the C library has it (glibc's sincos gives the bits of its
// sin and cos): GCC fuses std::sin and std::cos of one angle only sometimes, and this runs twice
// inside every timed solve.
void sinCos(double x, double& sine, double& cosine) {
#if defined(__GLIBC__)
  ::sincos(x, &sine, &cosine);
#else
  sine = std::sin(x);
  cosine = std::cos(x);
#endif
}

// The unit heading's coordinates into `u`, without making a Point (headingVector wraps it):
// bezierTemplate runs it inside every timed solve.
void headingInto(double yaw_deg, double pitch_deg, int dim, double u[kMaxDim]) {
  const double yaw = yaw_deg * std::numbers::pi / 180.0;
  if (dim == 2) {
    sinCos(yaw, u[1], u[0]);
    return;
  }
  const double pitch = pitch_deg * std::numbers::pi / 180.0;
  u[0] = std::cos(pitch) * std::cos(yaw);
  u[1] = std::cos(pitch) * std::sin(yaw);
  u[2] = std::sin(pitch);
}

}  // namespace

Point headingVector(double yaw_deg, double pitch_deg, int dim) {
  double u[kMaxDim];
  headingInto(yaw_deg, pitch_deg, dim, u);
  return Point(Eigen::Map<const Point>(u, dim));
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

[[gnu::flatten]] Status fillBezierTemplate(const Problem& problem, BezierTemplate& out) {
  if (Error error; !checkShape(problem, error)) return error;
  if (!problem.waypoints.empty()) {
    return Error{
        where(problem) + ": field 'waypoints' has " + std::to_string(problem.waypoints.size()) +
        " entries: a single Bézier curve cannot pass through waypoints (a chain of " +
        std::to_string(segmentCount(problem)) + " segments is built by solvers/bezier_chain.hpp)"};
  }
  const int n = problem.degree;
  const int dim = problem.dim;
  out.points.setZero(n + 1, dim);
  out.movable = 0;
  if (!problem.control_points.empty()) {
    for (int i = 0; i <= n; ++i) {
      const auto& p = problem.control_points[static_cast<size_t>(i)];
      if (p) {
        out.points.row(i) = p->transpose();
      } else {
        out.movable |= MovableMask{1} << i;
      }
    }
    return okStatus();
  }

  // p1 = p0 + (v_s/n)·u_s, p_{n−1} = p_n − (v_g/n)·u_g (and with zero-curvature ends p2 = 2p1 − p0,
  // p_{n−2} = 2p_{n−1} − p_n), coordinate by coordinate: it runs inside every timed solve.
  double u_start[kMaxDim];
  double u_goal[kMaxDim];
  headingInto(problem.start.yaw_deg, problem.start.pitch_deg, dim, u_start);
  headingInto(problem.goal.yaw_deg, problem.goal.pitch_deg, dim, u_goal);
  const double chord = segmentChord(problem, 0);  // no waypoints here: the start-goal chord
  const double start_step = problem.start.speed.value_or(chord) / n;
  const double goal_step = problem.goal.speed.value_or(chord) / n;
  ControlPoints& points = out.points;
  for (int c = 0; c < dim; ++c) {
    const double p0 = problem.start.position(c);
    const double pn = problem.goal.position(c);
    const double p1 = p0 + start_step * u_start[c];
    const double pn1 = pn - goal_step * u_goal[c];
    points(0, c) = p0;
    points(1, c) = p1;
    points(n - 1, c) = pn1;
    points(n, c) = pn;
    if (problem.end_curvature_zero) {
      points(2, c) = 2.0 * p1 - p0;
      points(n - 2, c) = 2.0 * pn1 - pn;
    }
  }
  MovableMask fixed = (MovableMask{1} << 0) | (MovableMask{1} << 1) | (MovableMask{1} << (n - 1)) |
                      (MovableMask{1} << n);
  if (problem.end_curvature_zero) fixed |= (MovableMask{1} << 2) | (MovableMask{1} << (n - 2));
  out.movable = lowBits(n + 1) & ~fixed;
  return okStatus();
}

Expected<BezierTemplate> bezierTemplate(const Problem& problem) {
  BezierTemplate result;
  if (auto filled = fillBezierTemplate(problem, result); !filled) return Error{filled.error()};
  return result;
}

}  // namespace smoothbench
