// Whether a path meets the constraints its scenario fixes: the end poses, the fixed waypoints and,
// for a solver that honours them, the explicit control points. The harness, not the solver,
// decides: an ok answer that misses one is recorded as `constraint_violation` (bench/run/
// measure_result.hpp), so that a wrong answer never counts as ok.
//
// What is checked, with its tolerance (scale = scenarioScale(problem), metres):
//  - end positions: |P(0) − start|, |P(end) − goal| ≤ kPositionTolerance · scale;
//  - end headings: the angle between the path's end tangent (the first non-vanishing derivative
//    at a Bézier end) and u(yaw, pitch) ≤ kHeadingToleranceRad; with free_end_pitch (3D) only the
//    yaw is checked: the angle between the horizontal projections;
//  - end speeds |P'| at a Bézier end (arcs and lines have no parameter speed): relative error to
//    startSpeed / goalSpeed (the pose's speed or the chord, solvers/problem.hpp) ≤
//    kSpeedToleranceRelative, unless free_end_speed;
//  - waypoints, in order (not those a plan block made: the planner's polyline is a means, not
//    a constraint of the scenario): each is a join of the path (a segment boundary within the
//    position tolerance; extra joins, e.g. inserted to avoid obstacles, are allowed); a given
//    heading is met on both sides of the join, a given speed on both Bézier sides;
//  - explicit control points (only with fixed_control_points, a solver that honours them): the
//    path is one Bézier curve of the scenario's degree whose fixed control points are the given
//    ones within the position tolerance. The poses are then not checked: the control points
//    replace them for such a solver.
// End curvature (end_curvature_zero) is not checked here.
#pragma once

#include <string>
#include <vector>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

inline constexpr double kPositionTolerance = 1e-9;       // relative to scenarioScale
inline constexpr double kHeadingToleranceRad = 1e-6;     // radians
inline constexpr double kSpeedToleranceRelative = 1e-9;  // relative to the required speed

/// The length positions are compared at: the diagonal of the bounding box of start, waypoints,
/// goal and explicit control points; when they all coincide, the larger end speed; never below
/// the smallest positive double.
double scenarioScale(const Problem& problem);

/// Which constraints to check beyond positions (see above).
struct ConstraintChecks {
  bool fixed_control_points = false;  // the solver honours Problem::control_points
  bool free_end_pitch = false;        // the answer declares its end pitch free (3D)
  bool free_end_speed = false;        // the answer declares its end speeds free
};

/// One clause per missed constraint, e.g. "goal position misses by 0.001 m (tolerance 1.4e-08
/// m)"; empty when the path meets them all. `path` must be measurable (bench/run's pathDefect is
/// empty).
std::vector<std::string> constraintViolations(const Path& path, const Problem& problem,
                                              const ConstraintChecks& checks);

}  // namespace smoothbench
