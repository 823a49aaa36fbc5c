// Whether a path meets the constraints its scenario fixes: the end poses, the fixed waypoints and,
// for a solver that honours them, the explicit control points. The harness, not the solver,
// decides: an ok answer that misses one is recorded as `constraint_violation` (bench/run/
// measure_result.hpp), so that a wrong answer never counts as ok.
//
// What is checked, with its tolerance (scale = scenarioScale(problem), metres). Each tolerance is
// the accuracy asked of a solver plus the rounding of the quantities compared: a double holds a
// coordinate to ε/2 of its magnitude (ε = machine epsilon), so a quantity computed from stored
// coordinates of magnitude S carries an error up to about ε·S per operation, whatever the
// solver's accuracy; kRoundingFactor · ε · S allows the few operations of building and comparing
// them (bench/README.md, "Constraints are part of ok"). An exact answer is then never a violation,
// however large its coordinates are against the distances compared (a 5e-5 m leg at 68 m).
//  - end positions: |P(0) − start|, |P(end) − goal| ≤ kPositionTolerance · scale +
//    kRoundingFactor · ε · max(|P(end)|, |pose position|);
//  - end headings: the angle between the path's end tangent (the first non-vanishing derivative
//    at a Bézier end) and u(yaw, pitch) ≤ kHeadingToleranceRad + kRoundingFactor · ε · D / |d|,
//    d that derivative and D the bound of its rounding (k-th derivative of degree n:
//    n!/(n−k)! · 2^k · the largest |p_i| of the k + 1 end control points; a line: its end points'
//    largest norm); with free_end_pitch (3D) only the yaw is checked: the angle between the
//    horizontal projections;
//  - end speeds |P'| at a Bézier end (arcs and lines have no parameter speed): the error to
//    v = startSpeed / goalSpeed (the pose's speed or the chord, solvers/problem.hpp) ≤
//    kSpeedToleranceRelative · v + kRoundingFactor · ε · (n · max(|p_n|, |p_{n−1}|) + v)
//    (P'(1) = n (p_n − p_{n−1})), unless free_end_speed;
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
/// Operations of rounding allowed for in every comparison, in units of ε · (the magnitude of the
/// quantities compared): building an end control point (p_{n−1} = p_n − (v/n) u: a product and a
/// subtraction), differencing two stored points and scaling by n are each ≤ ε/2 of their operand;
/// 8 covers them with a margin of 2 (a PH quintic's points are sums of five hodograph steps: 5/2).
inline constexpr double kRoundingFactor = 8.0;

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
