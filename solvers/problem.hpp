// Problem: one planning query, as read from a scenario file (format: data/README.md).
//
// Units: positions in metres, angles in degrees, speeds in metres per unit of the curve parameter
// (|P'| at the end, t ∈ [0, 1]). Headings: u(yaw φ, pitch ψ) = (cos ψ cos φ, cos ψ sin φ, sin ψ),
// in 2D (cos φ, sin φ); yaw is measured from +x towards +y, pitch upwards from the xy plane.
#pragma once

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
  /// |P'| at this end; empty means the chord length |p_n − p_0|.
  std::optional<double> speed;
};

/// Circle (2D) or sphere (3D).
struct Obstacle {
  Point center;
  double radius = 0.0;
};

struct Problem {
  std::string name;
  std::string description;
  std::string source;  // file it came from, for messages
  int dim = 2;
  int degree = 6;
  Pose start;
  Pose goal;
  bool end_curvature_zero = false;
  /// Optional explicit control points (degree + 1 entries, empty optional = movable). When
  /// present they replace start/goal/end_curvature_zero for Bézier solvers.
  std::vector<std::optional<Point>> control_points;
  /// Composite weight settings this scenario is run with; each entry is (w1, w2[, w3[, w4]]).
  std::vector<std::vector<double>> weights{{0.0, 1.0}};
  double turning_radius = 1.0;  // metres, for Dubins
  double max_climb_deg = 15.0;  // climb-angle bound, for 3D Dubins (Dubins airplane)
  std::vector<Obstacle> obstacles;
  std::vector<std::string> tags;
};

/// Checks what every solver relies on: every number finite, every point of size `dim` (2 or 3),
/// speeds, turning radius and obstacle radii > 0, weights ≥ 0, max_climb_deg in (0, 90).
/// Solver::solve() calls it before any solver runs; the scenario loader reports the same rules
/// with file names first.
Status validateProblem(const Problem& problem);

/// Unit heading u(yaw, pitch) in `dim` dimensions (pitch ignored in 2D).
Point headingVector(double yaw_deg, double pitch_deg, int dim);

/// Speed |P'| used at the start and at the goal: pose.speed or the chord length.
double startSpeed(const Problem& problem);
double goalSpeed(const Problem& problem);

/// The control polygon a Bézier solver starts from: fixed rows set, movable rows zero.
struct BezierTemplate {
  ControlPoints points;
  MovableMask movable = 0;

  int degree() const { return static_cast<int>(points.rows()) - 1; }
  int dim() const { return static_cast<int>(points.cols()); }
  bool isMovable(int i) const { return (movable >> i) & 1u; }
};

/// Fixed control points from the poses (p0, p1, p_{n−1}, p_n; with end_curvature_zero also p2 and
/// p_{n−2}) or from explicit control_points. Fails with a message naming the field and rule when the
/// problem cannot define a Bézier template (degree out of range, zero-curvature ends on a degree < 5
/// where p2 and p_{n−2} cannot be fixed separately, explicit control points of the wrong count).
/// A template with no movable point is valid: the curve is then fully determined.
Expected<BezierTemplate> bezierTemplate(const Problem& problem);

/// Mask with bits [0, count) set.
inline MovableMask lowBits(int count) {
  return count >= 32 ? ~MovableMask{0} : ((MovableMask{1} << count) - 1u);
}

}  // namespace smoothbench
