// Problem: one planning query, as read from a scenario file (format: data/README.md).
//
// Units: positions in metres, angles in degrees, speeds in metres per unit of the curve parameter
// (|P'| at the end, t ∈ [0, 1]). Headings: u(yaw φ, pitch ψ) = (cos ψ cos φ, cos ψ sin φ, sin ψ),
// in 2D (cos φ, sin φ); yaw is measured from +x towards +y, pitch upwards from the xy plane.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solvers/expected.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

struct Pose {
  Point position;
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  /// |P'| at this end; empty means the chord length of the adjacent segment (|goal − start|
  /// without waypoints; |first waypoint − start| at the start of a chain, mirrored at the goal).
  std::optional<double> speed;
};

/// A given heading u(yaw, pitch), as for a Pose (pitch is ignored in 2D).
struct Heading {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
};

/// A point the path passes through between start and goal. With S = waypoints + 1 segments, the
/// path is a chain of S Bézier curves of the problem's degree, C2 at every waypoint in the
/// segments' own parameters: P(1) = Q(0), P'(1) = Q'(0), P''(1) = Q''(0) (eq. 11 of the paper).
struct Waypoint {
  Point position;
  /// Given: the tangent at the join is this heading. Empty: free (each solver says how it
  /// chooses it; the composite joint solve optimizes it, the sequential one takes the bisector of
  /// the adjacent legs).
  std::optional<Heading> heading;
  /// |P'| at the join (the same in both adjacent segments, C1 in their own parameters); needs a
  /// heading. Empty: the mean of the two adjacent chord lengths (waypointSpeed).
  std::optional<double> speed;
  /// Zero curvature at the join (P'' ∥ P' there: p_{n−2} = 2 p_{n−1} − p_n, so with eq. 11 the
  /// five points p_{n−2}, p_{n−1}, p_n = q0, q1, q2 are equally spaced on the tangent line); needs
  /// a heading. Not a scenario field: set on the junctions the composite solver inserts to avoid
  /// obstacles (obstacle_splitting.hpp). The sequential construction has it at every waypoint.
  bool zero_curvature = false;
};

/// Circle (2D) or sphere (3D).
struct Obstacle {
  Point center;
  double radius = 0.0;
};

/// A request to plan the waypoints (scenario field `plan`, data/README.md): a sampling planner
/// finds a collision-free polyline from start to goal inside a box, among the obstacles, and its
/// interior vertices become the problem's waypoints (free headings). Planning is the harness's job
/// (bench/plan), done once per scenario before any solver runs; solvers only see the waypoints.
struct PlanRequest {
  std::string planner = "rrtstar";  // the only planner: OMPL's RRTstar
  Point bounds_min;                 // the box the planner samples in, metres, `dim` coordinates
  Point bounds_max;                 // each coordinate > the same one of bounds_min
  std::uint32_t seed = 0;           // the planner's random seed: the same seed, the same polyline
  int iterations = 0;               // iteration budget (not a time limit: reproducible), > 0
  double range = 0.0;               // longest edge the planner adds in one step, metres, > 0
  /// Obstacles are inflated by this much for planning (metres, ≥ 0), so the polyline keeps that
  /// clearance and a smooth path near it has room.
  double margin = 0.0;
  /// How many times the scenario is planned (`plan.trials`, ≥ 1): trial t plans with seed + t,
  /// and every solver smooths every trial's polyline (one problem instance per trial).
  int trials = 1;
  /// Which of them this problem is (0-based; the runner makes one problem per trial, its seed
  /// already seed + trial).
  int trial = 0;
};

struct Problem {
  std::string name;
  std::string description;
  std::string source;  // file it came from, for messages
  int dim = 2;
  int degree = 6;
  Pose start;
  /// Ordered points between start and goal; empty for a one-curve problem.
  std::vector<Waypoint> waypoints;
  Pose goal;
  bool end_curvature_zero = false;
  /// Optional explicit control points (degree + 1 entries, empty optional = movable). When
  /// present they replace start/goal/end_curvature_zero for Bézier solvers. One curve only: not
  /// together with waypoints.
  std::vector<std::optional<Point>> control_points;
  /// Composite weight settings this scenario is run with; each entry is (w1, w2[, w3[, w4]]).
  std::vector<std::vector<double>> weights{{0.0, 1.0}};
  double turning_radius = 1.0;  // metres, for Dubins
  double max_climb_deg = 15.0;  // climb-angle bound, for 3D Dubins (Dubins airplane)
  std::vector<Obstacle> obstacles;
  std::vector<std::string> tags;
  /// Waypoints to be planned (empty: none). Kept after planning, beside the planned waypoints.
  std::optional<PlanRequest> plan;
};

/// The rules every solver relies on, in one place (the scenario loader adds only the file format's
/// own checks: JSON types, unknown keys, names). The first broken rule gives
/// "<source or problem 'name'>: field '<field>' = <value>: <rule>", with the field named as in
/// the scenario format (e.g. "obstacles[1].radius"). The rules:
///  - dim is 2 or 3; degree in [kMinProblemDegree, kMaxDegree]; end_curvature_zero needs
///    degree >= 5; control_points is empty or has degree + 1 entries;
///  - every point (poses, explicit control points, obstacle centres) has dim finite coordinates;
///    yaw and pitch are finite; a given speed is finite and > 0; when start and goal positions
///    coincide, both speeds are given (the default speed, the chord length, would be 0);
///  - each weights entry has 2 to 4 finite weights >= 0, at least one > 0 (an empty list means
///    the format's default);
///  - turning_radius and every obstacle radius are finite and > 0; max_climb_deg is in (0, 90);
///  - waypoints: consecutive points of the path (start, waypoints, goal) distinct, a waypoint
///    speed or zero curvature only with a heading, no explicit control_points together with
///    waypoints;
///  - obstacles: start, goal and every waypoint strictly outside every obstacle (|p − c| > r; on
///    the boundary counts as inside), the message naming the point, the obstacle and distances.
///  - plan: planner "rrtstar"; bounds of dim finite coordinates, min < max in each (a non-empty
///    box); start and goal inside the box (the planner cannot leave it); iterations > 0; range
///    finite and > 0; margin finite and >= 0; start and goal clear of the inflated obstacles.
/// Solver::solve() calls it before any solver runs. Allocates nothing unless a rule is broken.
Status validateProblem(const Problem& problem);

/// Unit heading u(yaw, pitch) in `dim` dimensions (pitch ignored in 2D).
Point headingVector(double yaw_deg, double pitch_deg, int dim);

/// Number of segments of the path: waypoints + 1.
int segmentCount(const Problem& problem);
/// Junction j of the path, 0 ≤ j ≤ segmentCount: 0 the start, j the waypoint j − 1, last the goal.
const Point& junctionPosition(const Problem& problem, int junction);
/// Chord length of segment s: |junction(s + 1) − junction(s)|.
double segmentChord(const Problem& problem, int segment);

/// Speed |P'| used at the start and at the goal: pose.speed or the adjacent segment's chord length
/// (without waypoints: |goal − start|).
double startSpeed(const Problem& problem);
double goalSpeed(const Problem& problem);
/// Speed at waypoints[index]: its speed or the mean of the chord lengths of the two segments it
/// joins.
double waypointSpeed(const Problem& problem, int index);
/// Below this |e_in + e_out| (unit leg directions) a free heading's bisector is undefined.
inline constexpr double kMinBisectorNorm = 1e-9;
/// Unit tangent at waypoints[index]: its heading, or for a free heading the unit bisector
/// (e_in + e_out)/|e_in + e_out| of the directions of the legs into and out of it (the paper's
/// choice for a waypoint given as a point). Fails, naming the waypoint, when the bisector is
/// undefined: the path reverses there (|e_in + e_out| < kMinBisectorNorm).
Expected<Point> waypointTangent(const Problem& problem, int index);

/// The control points a pose fixes on a Bézier curve of degree n. At the start: p0 = position,
/// p1 = p0 + (v_s/n) u_s and p2 = 2 p1 − p0 (fixed only with end_curvature_zero: P''(0) ∥ P'(0)).
/// At the goal, mirrored: p0 holds p_n, p1 holds p_{n−1} = p_n − (v_f/n) u_f, p2 holds p_{n−2}.
struct EndControlPoints {
  Point p0;
  Point p1;
  Point p2;
};
EndControlPoints startControlPoints(const Problem& problem);
EndControlPoints goalControlPoints(const Problem& problem);

/// The control polygon a Bézier solver starts from: fixed rows set, movable rows zero.
struct BezierTemplate {
  ControlPoints points;
  MovableMask movable = 0;

  int degree() const { return static_cast<int>(points.rows()) - 1; }
  int dim() const { return static_cast<int>(points.cols()); }
  bool isMovable(int i) const { return (movable >> i) & 1u; }
};

/// Fixed control points from the poses (p0, p1, p_{n−1}, p_n; with end_curvature_zero also p2 and
/// p_{n−2}) or from explicit control_points, for a problem that passes validateProblem. It checks
/// again (with validateProblem's messages) the rules without which no template can be built: dim,
/// degree range, zero-curvature ends on a degree < 5, explicit control points of the wrong count.
/// A template with no movable point is valid: the curve is then fully determined. A problem with
/// waypoints has no one-curve template (error; see solvers/bezier_chain.hpp).
Expected<BezierTemplate> bezierTemplate(const Problem& problem);
/// bezierTemplate into `out`, for a caller that keeps the points where they are used (no copy of
/// the control polygon); on failure `out` is unspecified.
Status fillBezierTemplate(const Problem& problem, BezierTemplate& out);

/// Mask with bits [0, count) set.
inline MovableMask lowBits(int count) {
  return count >= 32 ? ~MovableMask{0} : ((MovableMask{1} << count) - 1u);
}

}  // namespace smoothbench
