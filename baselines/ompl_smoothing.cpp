// The "ompl-smoothing" solver: what a user of OMPL gets from its own path post-processing. The
// polyline start → waypoints → goal is shortcut (PathSimplifier::shortcutPath) and then smoothed
// by PathSimplifier::smoothBSpline, with the scenario's obstacles as the validity checker (a state
// is valid strictly outside every obstacle, a motion when the whole segment is: exact
// segment–sphere distance, solvers/clearance.hpp). The answer is a polyline (line segments): its
// curvature is 0 on every segment and undefined at the vertices, which is why the harness reports
// discrete_max_curvature for it (bench/measure/discrete_curvature.hpp).
//
// The poses' headings: a polyline has no tangent at a vertex, so the ends get a short straight
// stub along the start and goal headings (a fraction `end_stub` of the adjacent leg), kept fixed;
// OMPL simplifies and smooths the polyline between the two stub ends. Waypoints with a fixed
// heading cannot be honoured (unsupported). Randomness: the shortcutting draws from a generator
// seeded locally with `seed`, so a solve is reproducible whatever ran before it.
//
// Status: ok only when the result is collision-free (harness rule: clearance > 0); otherwise
// collision, the message naming the obstacle (OMPL only keeps changes that are valid, so a
// collision comes from the input polyline itself).
//
// Summary: iterative (randomized shortcutting); iterations, evaluations and objective empty
// (PathSimplifier counts nothing it reports). Diagnostics: vertices in and out.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "solvers/clearance.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Point toPoint(const ob::State* state, int dim) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Point p(dim);
  for (int c = 0; c < dim; ++c) p[c] = values[c];
  return p;
}

void setState(ob::State* state, const Point& p) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (Eigen::Index c = 0; c < p.size(); ++c) values[c] = p[c];
}

bool segmentClear(const Point& a, const Point& b, std::span<const Obstacle> obstacles) {
  const Segment segment = LineSegment{a, b};
  return std::all_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
    return closestPointOnSegment(segment, o.center).distance > o.radius;
  });
}

class OutsideObstacles : public ob::StateValidityChecker {
 public:
  OutsideObstacles(const ob::SpaceInformationPtr& si, std::span<const Obstacle> obstacles, int dim)
      : ob::StateValidityChecker(si), obstacles_(obstacles), dim_(dim) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && pointClearance(toPoint(state, dim_), obstacles_) > 0.0;
  }

 private:
  std::span<const Obstacle> obstacles_;
  int dim_;
};

class SegmentOutsideObstacles : public ob::MotionValidator {
 public:
  SegmentOutsideObstacles(const ob::SpaceInformationPtr& si, std::span<const Obstacle> obstacles,
                          int dim)
      : ob::MotionValidator(si), obstacles_(obstacles), dim_(dim) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return si_->isValid(s2) && segmentClear(toPoint(s1, dim_), toPoint(s2, dim_), obstacles_);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // PathSimplifier does not ask for the last valid state; report none (fraction 0).
    last_valid.second = 0.0;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    return false;
  }

 private:
  std::span<const Obstacle> obstacles_;
  int dim_;
};

// PathSimplifier whose shortcutting generator is seeded locally.
class SeededPathSimplifier : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

void quietOmpl() {
  static const bool once = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)once;
}

class OmplSmoothingSolver final : public Solver {
 public:
  std::string_view name() const override { return "ompl-smoothing"; }
  std::string_view description() const override {
    return "OMPL PathSimplifier on the start-waypoints-goal polyline: shortcutting, then "
           "smoothBSpline, obstacles as validity checker; a polyline";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::integer("seed", 1, 0, 4294967295L,
                           "seed of the shortcutting's random generator (reproducible solves)"),
        ParamSpec::integer("shortcut_steps", 0, 0, 1000000,
                           "shortcut attempts (PathSimplifier::shortcutPath maxSteps; 0 = OMPL's "
                           "default, the number of vertices)"),
        ParamSpec::integer("bspline_steps", 5, 1, 20,
                           "smoothing passes (smoothBSpline maxSteps; each may double the "
                           "vertices)"),
        ParamSpec::real("end_stub", 0.1, ParamRange::openClosed(0.0, 0.5),
                        "length of the fixed straight stubs along the start and goal headings, "
                        "as a fraction of the adjacent leg"),
    };
    return specs;
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "nothing explicitly: OMPL's randomized shortcutting (shorter valid polyline) then B-spline "
        "vertex smoothing, every change kept only if clear of the obstacles";
    can.method = SolverCapabilities::Method::kIterative;
    // OMPL's process-wide random-seed sequence and log settings are shared state.
    can.thread_safe = false;
    can.planar = true;
    can.spatial = true;
    can.waypoints = true;
    can.obstacles = true;
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    if (!problem.control_points.empty()) {
      return Result::failure(SolveStatus::kUnsupported,
                             "explicit control_points: the polyline goes through points only");
    }
    if (problem.end_curvature_zero) {
      return Result::failure(SolveStatus::kUnsupported,
                             "end_curvature_zero: a polyline has no curvature to set");
    }
    const int dim = problem.dim;
    std::vector<Point> points{problem.start.position};
    for (std::size_t i = 0; i < problem.waypoints.size(); ++i) {
      if (problem.waypoints[i].heading) {
        return Result::failure(SolveStatus::kUnsupported,
                               "waypoints[" + std::to_string(i) +
                                   "] has a fixed heading: a polyline has no tangent at a vertex");
      }
      points.push_back(problem.waypoints[i].position);
    }
    points.push_back(problem.goal.position);
    const double first_leg = (points[1] - points[0]).norm();
    const double last_leg = (points.back() - points[points.size() - 2]).norm();
    if (!(first_leg > 0.0) || !(last_leg > 0.0)) {
      return Result::failure(SolveStatus::kInvalidInput,
                             "start and goal coincide without waypoints: no polyline");
    }
    const double stub = params.real("end_stub");
    const Point stub_start =
        problem.start.position +
        stub * first_leg * headingVector(problem.start.yaw_deg, problem.start.pitch_deg, dim);
    const Point stub_goal =
        problem.goal.position -
        stub * last_leg * headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, dim);

    quietOmpl();
    // A box holding every point and obstacle, padded (smoothing stays in the polyline's hull).
    Point low = stub_start, high = stub_start;
    const auto include = [&](const Point& p, double pad) {
      low = low.cwiseMin(p - Point::Constant(dim, pad));
      high = high.cwiseMax(p + Point::Constant(dim, pad));
    };
    for (const Point& p : points) include(p, 0.0);
    include(stub_goal, 0.0);
    for (const Obstacle& o : problem.obstacles) include(o.center, o.radius);
    const double pad = 0.1 * (high - low).norm() + 1.0;
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dim));
    ob::RealVectorBounds bounds(static_cast<unsigned>(dim));
    for (int c = 0; c < dim; ++c) {
      bounds.setLow(static_cast<unsigned>(c), low[c] - pad);
      bounds.setHigh(static_cast<unsigned>(c), high[c] + pad);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const std::span<const Obstacle> obstacles(problem.obstacles);
    si->setStateValidityChecker(std::make_shared<OutsideObstacles>(si, obstacles, dim));
    si->setMotionValidator(std::make_shared<SegmentOutsideObstacles>(si, obstacles, dim));
    si->setup();

    og::PathGeometric path(si);
    ob::State* state = si->allocState();
    const auto append = [&](const Point& p) {
      setState(state, p);
      path.append(state);
    };
    append(stub_start);
    for (std::size_t i = 1; i + 1 < points.size(); ++i) append(points[i]);
    append(stub_goal);
    si->freeState(state);
    const std::size_t vertices_in = path.getStateCount() + 2;

    SeededPathSimplifier simplifier(si, static_cast<std::uint32_t>(params.integer("seed")));
    simplifier.shortcutPath(path, static_cast<unsigned>(params.integer("shortcut_steps")));
    simplifier.smoothBSpline(path, static_cast<unsigned>(params.integer("bspline_steps")));

    std::vector<Point> vertices{problem.start.position};
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      vertices.push_back(toPoint(path.getState(i), dim));
    }
    vertices.push_back(problem.goal.position);
    Result result;
    result.path.dim = dim;
    for (std::size_t i = 1; i < vertices.size(); ++i) {
      if (vertices[i] == vertices[i - 1]) continue;  // no zero-length segments
      result.path.segments.push_back(LineSegment{vertices[i - 1], vertices[i]});
    }
    result.diagnostics.set("vertices_in", static_cast<std::int64_t>(vertices_in));
    result.diagnostics.set("vertices_out", static_cast<std::int64_t>(vertices.size()));
    const PathClearance clearance = pathClearance(result.path, obstacles);
    if (!isCollisionFree(clearance.clearance)) {
      result.status = SolveStatus::kCollision;
      result.message = "the smoothed polyline meets obstacles[" +
                       std::to_string(clearance.obstacle) + "] (clearance " +
                       formatNumber(clearance.clearance) + " m on segment " +
                       std::to_string(clearance.segment) +
                       "): OMPL keeps only valid changes, so the input polyline collides there";
      result.summary.path_kind = PathKind::kLastIterate;
      return result;
    }
    result.status = SolveStatus::kOk;
    result.message.clear();
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> makeOmplSmoothingSolver() {
  return std::make_unique<OmplSmoothingSolver>();
}

}  // namespace smoothbench
