// The "dubins" solver: the shortest path with a bounded turning radius, as circular arcs and lines.
//
// 2D: the planar Dubins path (baselines/dubins_geometry.hpp) from the start to the goal pose.
// 3D: the Dubins airplane, low-altitude case (Owen, Beard, McLain, "Implementing Dubins Airplane
// Paths on Fixed-Wing UAVs", 2014): the planar Dubins path of the xy projection (headings = yaw),
// with the height change Δz spread uniformly over its horizontal length L_h, so the path flies at
// one constant flight-path angle γ_path = atan(Δz / L_h) and has length √(L_h² + Δz²). Its arcs are
// helix arcs, its lines 3D lines. Feasible when |Δz| ≤ L_h·tan(max_climb); higher climbs need
// helix turns (the high-altitude case), which this solver does not implement: it returns
// kUnsupported. Because the climb angle is constant, the path's pitch at both ends is γ_path, which
// in general is not the poses' pitch. Parameter end_pitch decides: "match" (default) returns ok
// only when both poses' pitch equals γ_path to 1e−9 rad (so an ok result meets the poses, as every
// solver's must), else kUnsupported; "path" accepts γ_path as the end pitch and reports the
// deviation (diagnostics start_pitch_error_deg, goal_pitch_error_deg).
//
// Construction: the first piece starts exactly at the start pose and the last piece ends exactly
// at the goal pose (it is built backwards from the goal); a straight middle piece joins the two
// exactly, an arc middle piece (CCC words) starts at the first piece's end, so rounding only
// appears as a ~1e−15·scale gap at one inner join.
//
// Summary: objective = the path length in metres; iterations and evaluations empty (closed form).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include "baselines/dubins_geometry.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kHalfPi = std::numbers::pi / 2.0;
// Pieces shorter than this (normalized, i.e. radians of turn or metres/ρ) are left out.
constexpr double kSkipPieceBelow = 1e-12;
// end_pitch=match: largest accepted difference between a pose's pitch and the climb angle, radians.
constexpr double kPitchMatchTolerance = 1e-9;

std::string text(double value) {
  return formatNumber(value);
}

// Shortest angular distance between two angles, radians, in [0, π].
double angleGap(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  return std::abs(d);
}

// A pose on the path during construction: position (2D or 3D) and horizontal heading (radians).
struct PathPose {
  Point position;
  double heading = 0.0;
};

// Circle centre of a turn of direction `turn` (+1 left, −1 right) tangent to `pose`, and the polar
// angle of `pose` on it. In 3D the centre has the pose's height.
ArcSegment tangentArc(const PathPose& pose, int turn, double radius) {
  ArcSegment arc;
  arc.center = pose.position;
  arc.center(0) -= turn * radius * std::sin(pose.heading);
  arc.center(1) += turn * radius * std::cos(pose.heading);
  arc.radius = radius;
  arc.start_angle = pose.heading - turn * kHalfPi;
  return arc;
}

class DubinsSolver final : public Solver {
 public:
  std::string_view name() const override { return "dubins"; }
  std::string_view description() const override {
    return "shortest path with turning radius (Dubins; 3D: Dubins airplane, low-altitude case, "
           "one constant climb angle, which must be the end pitch unless end_pitch=path; helix "
           "climbs unsupported)";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::real("radius", 1.0, ParamRange::openClosed(0.0, 1e9),
                        "minimum turning radius, metres, > 0 (default: scenario turning_radius)"),
        ParamSpec::real("max_climb_deg", 15.0, ParamRange::open(0.0, 90.0),
                        "3D: climb-angle bound, degrees, in (0, 90) (default: scenario "
                        "max_climb_deg)"),
        ParamSpec::choice("end_pitch", {"match", "path"}, "match",
                          "3D: 'match' = fail (unsupported) unless the poses' pitch is the path's "
                          "constant climb angle; 'path' = accept the climb angle as end pitch"),
    };
    return specs;
  }
  std::vector<ParamSettings> scenarioSettings(const Problem& problem) const override {
    return {{{"radius", problem.turning_radius}, {"max_climb_deg", problem.max_climb_deg}}};
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the length of a path of circular arcs and lines whose turning radius is at least the "
        "radius parameter (exact, by comparing the Dubins words; 3D: at one constant climb angle)";
    can.method = SolverCapabilities::Method::kDirect;
    can.thread_safe = true;
    can.planar = true;
    can.spatial = true;
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    // Ranges checked by resolveParams, the problem by validateProblem (Solver::solve).
    const double radius = params.real("radius");
    const double max_climb_deg = params.real("max_climb_deg");
    const int dim = problem.dim;

    const Point& p0 = problem.start.position;
    const Point& p1 = problem.goal.position;
    const double yaw0 = problem.start.yaw_deg * kDegToRad;
    const double yaw1 = problem.goal.yaw_deg * kDegToRad;
    const double scale = std::max({1.0, p0.cwiseAbs().maxCoeff(), p1.cwiseAbs().maxCoeff()});
    // Pitch is not compared: with one position and one yaw no climb angle is defined either.
    if ((p1 - p0).norm() <= 1e-12 * scale && angleGap(yaw0, yaw1) <= 1e-12) {
      return Result::failure(SolveStatus::kInvalidInput,
                             "start and goal coincide (same position and yaw): the Dubins path "
                             "would be empty");
    }

    const DubinsPath2D planar =
        shortestDubinsPath({p0(0), p0(1), yaw0}, {p1(0), p1(1), yaw1}, radius);
    if (!std::isfinite(planar.length)) {
      return Result::failure(SolveStatus::kNumericalFailure,
                             "no finite Dubins word (length " + text(planar.length) + ")");
    }

    // Climb per metre of horizontal travel (3D); 0 in 2D.
    double slope = 0.0;
    if (dim == 3) {
      const double dz = p1(2) - p0(2);
      const double max_climb = planar.length * std::tan(max_climb_deg * kDegToRad);
      if (std::abs(dz) > max_climb * (1.0 + 1e-12) || !(planar.length > 0.0)) {
        return Result::failure(
            SolveStatus::kUnsupported,
            "climb of " + text(std::abs(dz)) + " m needs helix turns: exceeds L_h·tan γ = " +
                text(max_climb) + " m (L_h = " + text(planar.length) +
                " m horizontal Dubins length, max_climb_deg = " + text(max_climb_deg) + ")");
      }
      slope = dz / planar.length;
      const double climb_rad = std::atan(slope);
      for (const auto& [label, pose] :
           {std::pair{"start", &problem.start}, std::pair{"goal", &problem.goal}}) {
        if (params.choice("end_pitch") == "match" &&
            std::abs(climb_rad - pose->pitch_deg * kDegToRad) > kPitchMatchTolerance) {
          return Result::failure(
              SolveStatus::kUnsupported,
              std::string(label) + ".pitch_deg = " + text(pose->pitch_deg) +
                  ": the low-altitude Dubins airplane flies at one climb angle, here " +
                  text(climb_rad / kDegToRad) +
                  " deg, and cannot meet another end pitch (end_pitch=path accepts the climb "
                  "angle as the end pitch)");
        }
      }
    }

    Result result;
    result.status = SolveStatus::kOk;
    result.message = "ok";
    result.path = buildPath(planar, problem, slope);
    const double stretch = std::sqrt(1.0 + slope * slope);  // 3D length per horizontal metre
    result.summary.objective = planar.length * stretch;     // a closed form: no iterations
    result.summary.path_kind = PathKind::kAnswer;

    result.diagnostics.set("word", std::string(dubinsWordName(planar.word)));
    result.diagnostics.set("segment_lengths", text(planar.pieceLength(0) * stretch) + "," +
                                                  text(planar.pieceLength(1) * stretch) + "," +
                                                  text(planar.pieceLength(2) * stretch));
    result.diagnostics.set("length", planar.length * stretch);
    result.diagnostics.set("horizontal_length", planar.length);
    if (dim == 3) {
      const double climb_deg = std::atan(slope) / kDegToRad;
      result.diagnostics.set("climb_angle_deg", climb_deg);
      result.diagnostics.set("start_pitch_error_deg", climb_deg - problem.start.pitch_deg);
      result.diagnostics.set("goal_pitch_error_deg", climb_deg - problem.goal.pitch_deg);
    }
    return result;
  }

 private:
  // Arcs and lines of `planar`, lifted to 3D with `slope` metres of climb per horizontal metre.
  static Path buildPath(const DubinsPath2D& planar, const Problem& problem, double slope) {
    const double rho = planar.radius;
    const bool is3d = problem.dim == 3;
    const PathPose start{problem.start.position, problem.start.yaw_deg * kDegToRad};
    const PathPose goal{problem.goal.position, problem.goal.yaw_deg * kDegToRad};
    const auto turn = [&](int i) { return dubinsPieceTurn(planar.word, i); };
    const auto normalized = [&](int i) { return planar.normalized[static_cast<std::size_t>(i)]; };
    const auto present = [&](int i) { return normalized(i) > kSkipPieceBelow; };
    const auto climb = [&](int i) { return is3d ? slope * rho * normalized(i) : 0.0; };

    Path path;
    path.dim = problem.dim;

    // Piece 0, forward from the start pose; `after_first` is where piece 1 begins.
    PathPose after_first = start;
    if (present(0)) {
      ArcSegment arc = tangentArc(start, turn(0), rho);
      arc.sweep = turn(0) * normalized(0);
      arc.climb = climb(0);
      path.segments.emplace_back(arc);
      after_first.position = segmentPoint(path.segments.back(), 1.0);
      after_first.heading = start.heading + arc.sweep;
    }

    // Piece 2, backward from the goal pose; `before_last` is where it begins.
    PathPose before_last = goal;
    ArcSegment last_arc;
    if (present(2)) {
      last_arc = tangentArc(goal, turn(2), rho);
      last_arc.sweep = turn(2) * normalized(2);
      last_arc.climb = climb(2);
      last_arc.start_angle -= last_arc.sweep;
      if (is3d) last_arc.center(2) -= last_arc.climb;
      before_last.position = segmentPoint(last_arc, 0.0);
      before_last.heading = goal.heading - last_arc.sweep;
    }

    // Piece 1: a line joins the two exactly; a middle arc (CCC) starts where piece 0 ended.
    if (present(1)) {
      if (turn(1) == 0) {
        path.segments.emplace_back(LineSegment{after_first.position, before_last.position});
      } else {
        ArcSegment arc = tangentArc(after_first, turn(1), rho);
        arc.sweep = turn(1) * normalized(1);
        arc.climb = climb(1);
        path.segments.emplace_back(arc);
      }
    }
    if (present(2)) path.segments.emplace_back(last_arc);

    // Every piece below the skip threshold (start ≈ goal): keep one segment, a line.
    if (path.segments.empty()) {
      path.segments.emplace_back(LineSegment{start.position, goal.position});
    }
    return path;
  }
};

}  // namespace

std::unique_ptr<Solver> makeDubinsSolver() {
  return std::make_unique<DubinsSolver>();
}

}  // namespace smoothbench
