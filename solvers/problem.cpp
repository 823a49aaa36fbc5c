#include "solvers/problem.hpp"

#include "solvers/parameters.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace smoothbench {
namespace {

double chordLength(const Problem& problem) {
  return (problem.goal.position - problem.start.position).norm();
}

// Everything below builds text, and runs only once a rule is broken: on the success path
// validateProblem allocates nothing (it runs inside every timed solve).

std::string where(const Problem& problem) {
  return problem.source.empty() ? std::string("problem '" + problem.name + "'") : problem.source;
}

// "<where>: field '<field>' = <value>: <rule>", the form of the scenario loader's messages.
Error fieldError(const Problem& problem, const std::string& field, const std::string& value,
                 const std::string& rule) {
  return Error{where(problem) + ": field '" + field + "' = " + value + ": " + rule};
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

// A point of the problem: `dim` coordinates, all finite. `field` builds the field's name.
template <class FieldName>
Status checkPoint(const Problem& problem, const Point& p, FieldName field) {
  if (p.size() != problem.dim) {
    return fieldError(problem, field(), pointText(p),
                      "must have " + std::to_string(problem.dim) +
                          " coordinates (dim = " + std::to_string(problem.dim) + ")");
  }
  if (!p.allFinite()) return fieldError(problem, field(), pointText(p), "must be finite");
  return okStatus();
}

// A length in metres (speed, radius): finite and > 0.
template <class FieldName>
Status checkPositive(const Problem& problem, double value, FieldName field, const char* meaning) {
  if (!std::isfinite(value)) {
    return fieldError(problem, field(), formatNumber(value), "must be a finite number");
  }
  if (!(value > 0.0)) {
    return fieldError(problem, field(), formatNumber(value),
                      std::string("must be > 0 (") + meaning + ")");
  }
  return okStatus();
}

// The rules bezierTemplate needs to build a control polygon at all (so it checks them too, for a
// caller that did not validate): dimension, degree, zero-curvature ends, explicit point count.
Status checkShape(const Problem& problem) {
  if (problem.dim != 2 && problem.dim != 3) {
    return fieldError(problem, "dim", std::to_string(problem.dim), "must be 2 or 3");
  }
  if (problem.degree < kMinProblemDegree || problem.degree > kMaxDegree) {
    return fieldError(problem, "degree", std::to_string(problem.degree),
                      "must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                          std::to_string(kMaxDegree) + "]");
  }
  if (problem.end_curvature_zero && problem.degree < 5) {
    return fieldError(problem, "end_curvature_zero", "true",
                      "needs degree >= 5 so that p2 and p_{n-2} are distinct (degree is " +
                          std::to_string(problem.degree) + ")");
  }
  const std::size_t points = static_cast<std::size_t>(problem.degree) + 1;
  if (!problem.control_points.empty() && problem.control_points.size() != points) {
    return fieldError(problem, "control_points",
                      std::to_string(problem.control_points.size()) + " entries",
                      "must have degree + 1 = " + std::to_string(points) +
                          " entries (a point, or null for a movable one)");
  }
  return okStatus();
}

Status checkPose(const Problem& problem, const Pose& pose, const char* label) {
  const auto field = [label](const char* member) { return std::string(label) + "." + member; };
  if (auto s = checkPoint(problem, pose.position, [&] { return field("position"); }); !s) return s;
  if (!std::isfinite(pose.yaw_deg)) {
    return fieldError(problem, field("yaw_deg"), formatNumber(pose.yaw_deg),
                      "must be a finite number");
  }
  if (!std::isfinite(pose.pitch_deg)) {
    return fieldError(problem, field("pitch_deg"), formatNumber(pose.pitch_deg),
                      "must be a finite number");
  }
  if (pose.speed) {
    return checkPositive(
        problem, *pose.speed, [&] { return field("speed"); }, "|P'| at this end");
  }
  return okStatus();
}

Status checkWeights(const Problem& problem) {
  for (std::size_t i = 0; i < problem.weights.size(); ++i) {
    const std::vector<double>& setting = problem.weights[i];
    const auto setting_text = [&] {
      return listText(setting.data(), static_cast<Eigen::Index>(setting.size()));
    };
    if (setting.size() < 2 || setting.size() > 4) {
      return fieldError(problem, indexed("weights", i), setting_text(),
                        "must have 2 to 4 weights [w1, w2[, w3[, w4]]]");
    }
    bool any_positive = false;
    for (std::size_t k = 0; k < setting.size(); ++k) {
      const double w = setting[k];
      if (!std::isfinite(w)) {
        return fieldError(problem, indexed(indexed("weights", i), k), formatNumber(w),
                          "must be a finite number");
      }
      if (w < 0.0) {
        return fieldError(problem, indexed(indexed("weights", i), k), formatNumber(w),
                          "must be >= 0 (weights are non-negative)");
      }
      any_positive = any_positive || w > 0.0;
    }
    if (!any_positive) {
      return fieldError(problem, indexed("weights", i), setting_text(),
                        "at least one weight must be > 0");
    }
  }
  return okStatus();
}

}  // namespace

Status validateProblem(const Problem& problem) {
  if (auto s = checkShape(problem); !s) return s;
  if (auto s = checkPose(problem, problem.start, "start"); !s) return s;
  if (auto s = checkPose(problem, problem.goal, "goal"); !s) return s;
  // The default end speed is the chord length: with the ends at one position it would be 0.
  if (problem.start.position == problem.goal.position &&
      (!problem.start.speed || !problem.goal.speed)) {
    return fieldError(problem, problem.start.speed ? "goal.speed" : "start.speed", "(missing)",
                      "required when start and goal positions coincide (the default, the chord "
                      "length, would be 0)");
  }
  for (std::size_t i = 0; i < problem.control_points.size(); ++i) {
    if (!problem.control_points[i]) continue;
    const auto field = [i] { return indexed("control_points", i); };
    if (auto s = checkPoint(problem, *problem.control_points[i], field); !s) return s;
  }
  if (auto s = checkWeights(problem); !s) return s;
  if (auto s = checkPositive(
          problem, problem.turning_radius, [] { return "turning_radius"; }, "metres");
      !s) {
    return s;
  }
  if (!(problem.max_climb_deg > 0.0 && problem.max_climb_deg < 90.0)) {
    return fieldError(problem, "max_climb_deg", formatNumber(problem.max_climb_deg),
                      "must be in (0, 90) degrees");
  }
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const auto field = [i](const char* member) { return indexed("obstacles", i) + "." + member; };
    const Obstacle& obstacle = problem.obstacles[i];
    if (auto s = checkPoint(problem, obstacle.center, [&] { return field("center"); }); !s) {
      return s;
    }
    if (auto s = checkPositive(
            problem, obstacle.radius, [&] { return field("radius"); }, "metres");
        !s) {
      return s;
    }
  }
  return okStatus();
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

double startSpeed(const Problem& problem) {
  return problem.start.speed.value_or(chordLength(problem));
}

double goalSpeed(const Problem& problem) {
  return problem.goal.speed.value_or(chordLength(problem));
}

Expected<BezierTemplate> bezierTemplate(const Problem& problem) {
  if (auto shape = checkShape(problem); !shape) return Error{shape.error()};
  const int n = problem.degree;
  BezierTemplate result;
  result.points = ControlPoints::Zero(n + 1, problem.dim);

  if (!problem.control_points.empty()) {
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

  const Point u_start = headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim);
  const Point u_goal = headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim);
  const Point& p0 = problem.start.position;
  const Point& pn = problem.goal.position;
  const Point p1 = p0 + (startSpeed(problem) / n) * u_start;
  const Point pn1 = pn - (goalSpeed(problem) / n) * u_goal;
  result.points.row(0) = p0.transpose();
  result.points.row(1) = p1.transpose();
  result.points.row(n - 1) = pn1.transpose();
  result.points.row(n) = pn.transpose();
  MovableMask fixed = (MovableMask{1} << 0) | (MovableMask{1} << 1) | (MovableMask{1} << (n - 1)) |
                      (MovableMask{1} << n);
  if (problem.end_curvature_zero) {
    result.points.row(2) = (2.0 * p1 - p0).transpose();
    result.points.row(n - 2) = (2.0 * pn1 - pn).transpose();
    fixed |= (MovableMask{1} << 2) | (MovableMask{1} << (n - 2));
  }
  result.movable = lowBits(n + 1) & ~fixed;
  return result;
}

}  // namespace smoothbench
