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

std::string where(const Problem& problem) {
  return problem.source.empty() ? std::string("problem '" + problem.name + "'") : problem.source;
}

bool finitePoint(const Point& p) {
  return p.allFinite();
}

std::string fieldError(const Problem& problem, const std::string& field, const std::string& rule) {
  return where(problem) + ": field '" + field + "': " + rule;
}

}  // namespace

Status validateProblem(const Problem& problem) {
  if (problem.dim != 2 && problem.dim != 3) {
    return Error{
        fieldError(problem, "dim", "= " + std::to_string(problem.dim) + ": must be 2 or 3")};
  }
  const std::string dim_rule = "must have " + std::to_string(problem.dim) + " finite coordinates";
  const auto check_point = [&](const Point& p, const std::string& field) -> Status {
    if (p.size() != problem.dim || !finitePoint(p))
      return Error{fieldError(problem, field, dim_rule)};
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
  const int n = problem.degree;
  if (n < kMinProblemDegree || n > kMaxDegree) {
    return Error{where(problem) + ": field 'degree' = " + std::to_string(n) +
                 ": must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                 std::to_string(kMaxDegree) + "]"};
  }
  BezierTemplate result;
  result.points = ControlPoints::Zero(n + 1, problem.dim);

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
