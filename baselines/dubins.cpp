// The "dubins" solver: the shortest path with a bounded turning radius, as circular arcs and lines.
//
// 2D: the planar Dubins path (baselines/dubins_geometry.hpp) from the start to the goal pose.
// 3D: the Dubins airplane (baselines/dubins_airplane.hpp): the xy projection is a path of turning
// radius ρ (headings = yaw) and the path climbs at one constant flight-path angle γ_path within
// ±max_climb: low altitude (the planar Dubins path, γ_path = atan(Δz / L_h)), medium altitude (an
// intermediate arc lengthens the horizontal path until the climb fits at the bound) and high
// altitude (whole helix turns at the start or before the goal). Arcs are helix arcs, lines 3D
// lines. Because the climb angle is constant, the path's pitch at both ends is γ_path, in general
// not the poses' pitch. Parameter end_pitch decides: "match" returns ok only when both poses'
// pitch equals γ_path to 1e−9 rad (so an ok result meets the poses, as every solver's must), else
// kUnsupported; "path" accepts γ_path as the end pitch, says so in the message and reports the
// deviation (diagnostics start_pitch_error_deg, goal_pitch_error_deg = γ_path − pose pitch). The
// parameter's default is "match"; the settings a 3D scenario asks for (scenarioSettings, used by
// `run` and `solve`) set "path", so that comparisons of 3D scenarios have a Dubins row.
//
// Construction: the pieces before the Dubins word's middle piece are built forward from the start
// pose, the pieces after it backward from the goal pose (so the path starts and ends exactly at
// the poses); a straight middle piece joins the two exactly, an arc middle piece (CCC words)
// starts where the previous piece ended, so rounding only appears as a ~1e−15·scale gap at one
// inner join. Medium and high altitude paths (found by a search) are checked for gaps and kinks
// above 1e−9 before they are returned.
//
// Summary: objective = the path length in metres; iterations and evaluations empty (closed form).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "baselines/dubins_airplane.hpp"
#include "baselines/dubins_geometry.hpp"
#include "baselines/leg_chain.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kHalfPi = std::numbers::pi / 2.0;
// Pieces shorter than this (normalized, i.e. radians of turn or metres/ρ) are left out.
constexpr double kSkipPieceBelow = 1e-12;
// end_pitch=match: largest accepted difference between a pose's pitch and the climb angle, radians.
constexpr double kPitchMatchTolerance = 1e-9;
// Self-check of searched (medium, high) paths: largest gap (relative to the scale) and kink
// (radians) accepted at a join.
constexpr double kJoinTolerance = 1e-9;

std::string text(double value) {
  return formatNumber(value);
}

// Appends text(value) to `out` without a temporary string (the same characters: shortest
// round-trip form, "nan", "inf", "-inf").
void appendNumber(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += text(value);
    return;
  }
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (error == std::errc()) {
    out.append(buffer, end);
  } else {
    out += text(value);
  }
}

// Numbers in messages: six significant digits.
std::string shortText(double value) {
  char buffer[32];
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 6);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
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

// One horizontal piece of the path: an arc (turn ±1) or a straight (turn 0), radius·normalized
// horizontal metres long (for an arc, normalized is its angle in radians).
struct Piece {
  int turn = 0;
  double radius = 0.0;
  double normalized = 0.0;
};

// The pieces in flight order: the three of a Dubins word and at most one extension (intermediate
// arc or helix turns) before or after them. `join` is the word's middle piece; every other piece
// is an arc (the outer pieces of every Dubins word and every extension turn).
struct PieceList {
  std::array<Piece, 4> pieces{};
  int count = 0;
  int join = 1;

  void add(const Piece& piece) { pieces[static_cast<std::size_t>(count++)] = piece; }
  const Piece& operator[](int i) const { return pieces[static_cast<std::size_t>(i)]; }
};

template <class Planar>  // DubinsPath2D or DubinsShortest
void addWord(PieceList& list, const Planar& planar) {
  for (int i = 0; i < 3; ++i) {
    list.add({dubinsPieceTurn(planar.word, i), planar.radius,
              planar.normalized[static_cast<std::size_t>(i)]});
  }
}

PieceList airplanePieces(const DubinsAirplanePath& airplane) {
  PieceList list;
  const AirplaneTurn& extension = airplane.extension;
  const Piece extra{extension.turn, extension.radius, extension.angle};
  if (extension.turn != 0 && airplane.extension_at_start) list.add(extra);
  list.join = list.count + 1;
  addWord(list, airplane.planar);
  if (extension.turn != 0 && !airplane.extension_at_start) list.add(extra);
  return list;
}

// The first join of `path` with a gap or kink above kJoinTolerance, or its end off the goal, in
// words; empty when there is none.
std::string joinDefect(const Path& path, const Point& goal, double scale) {
  for (std::size_t i = 0; i + 1 < path.segments.size(); ++i) {
    const Segment& a = path.segments[i];
    const Segment& b = path.segments[i + 1];
    const double gap = (segmentPoint(a, 1.0) - segmentPoint(b, 0.0)).norm();
    const Point ta = segmentUnitTangent(a, 1.0);
    const Point tb = segmentUnitTangent(b, 0.0);
    const double kink = 2.0 * std::asin(std::min(1.0, (ta - tb).norm() / 2.0));
    if (!(gap <= kJoinTolerance * scale) || !(kink <= kJoinTolerance)) {
      return "join " + std::to_string(i + 1) + " has a gap of " + shortText(gap) +
             " m and a kink of " + shortText(kink) + " rad";
    }
  }
  const double miss = (pathEndPoint(path) - goal).norm();
  if (!(miss <= kJoinTolerance * scale)) {
    return "the path ends " + shortText(miss) + " m off the goal";
  }
  return {};
}

// The extension's letter(s) and the word's, in flight order, e.g. "RLSR".
std::string wordText(const DubinsAirplanePath& airplane) {
  std::string word(dubinsWordName(airplane.planar.word));
  if (airplane.altitude != DubinsAltitude::kMedium || airplane.helix_turns > 0) return word;
  const char letter = airplane.extension.turn > 0 ? 'L' : 'R';
  return airplane.extension_at_start ? letter + word : word + letter;
}

// Appends the pieces to `out`: one growing buffer instead of a temporary string per `+`.
void append(std::string& out, std::initializer_list<std::string_view> pieces) {
  for (const std::string_view piece : pieces) out += piece;
}

// The message of an ok 3D result, e.g. "ok: medium-altitude Dubins airplane RLSR, climb angle
// 15 deg (the bound)", with the helix turns, why the climb angle is below the bound when it is,
// and with end_pitch=path that the end pitch is the climb angle, not the poses'.
std::string airplaneMessage(const DubinsAirplanePath& airplane, const Problem& problem,
                            double max_climb_deg, bool accept_path_pitch) {
  const std::string climb_deg = shortText(std::atan(airplane.slope) / kDegToRad);
  std::string out;
  out.reserve(400);
  append(out, {"ok: ", dubinsAltitudeName(airplane.altitude), "-altitude Dubins airplane ",
               wordText(airplane)});
  if (airplane.helix_turns > 0) {
    append(out, {", ", std::to_string(airplane.helix_turns), " helix turn",
                 airplane.helix_turns == 1 ? "" : "s", " of radius ",
                 shortText(airplane.extension.radius), " m at the ",
                 airplane.extension_at_start ? "start" : "goal"});
  }
  append(out, {", climb angle ", climb_deg, " deg"});
  if (airplane.at_climb_bound) {
    out += " (the bound)";
  } else if (airplane.altitude == DubinsAltitude::kMedium) {
    append(out, {" (below the bound ", shortText(max_climb_deg),
                 " deg: no path of this construction is ",
                 shortText(airplane.required_horizontal_length),
                 " m long horizontally, as the bound needs; the shortest longer one is ",
                 shortText(airplane.horizontal_length), " m)"});
  }
  if (accept_path_pitch) {
    append(out, {"; its end pitch is the climb angle ", climb_deg, " deg, the poses' pitch is ",
                 shortText(problem.start.pitch_deg), " deg (start) and ",
                 shortText(problem.goal.pitch_deg), " deg (goal)"});
  }
  return out;
}

class DubinsSolver final : public Solver {
 public:
  std::string_view name() const override { return "dubins"; }
  std::string_view description() const override {
    return "shortest path with turning radius (Dubins; 3D: the Dubins airplane, low, medium and "
           "high altitude, one constant climb angle within max_climb_deg, which is also its end "
           "pitch: 3D scenarios run with end_pitch=path)";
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
                          "constant climb angle; 'path' = accept the climb angle as end pitch "
                          "(what 3D scenarios run with)"),
    };
    return specs;
  }
  std::vector<ParamSettings> scenarioSettings(const Problem& problem) const override {
    ParamSettings settings{{"radius", problem.turning_radius},
                           {"max_climb_deg", problem.max_climb_deg}};
    // The Dubins airplane cannot meet an end pitch other than its climb angle: in 3D the runs
    // that compare solvers accept the climb angle as the end pitch (the message says so).
    if (problem.dim == 3) settings["end_pitch"] = std::string("path");
    return {settings};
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
    can.waypoints = true;  // leg by leg, G1 at the waypoints (leg_chain.hpp)
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    // Ranges checked by resolveParams, the problem by validateProblem (Solver::solve).
    if (!problem.waypoints.empty()) {
      return solveLegByLeg(problem, [&](const Problem& leg) { return solveImpl(leg, params); });
    }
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
    if (dim == 2) return solvePlanar(problem, radius);
    return solveAirplane(problem, params, radius, max_climb_deg, scale);
  }

 private:
  static Result solvePlanar(const Problem& problem, double radius) {
    const Point& p0 = problem.start.position;
    const Point& p1 = problem.goal.position;
    const DubinsShortest planar =
        shortestDubinsWord({p0(0), p0(1), problem.start.yaw_deg * kDegToRad},
                           {p1(0), p1(1), problem.goal.yaw_deg * kDegToRad}, radius);
    if (!std::isfinite(planar.length)) {
      return Result::failure(SolveStatus::kNumericalFailure,
                             "no finite Dubins word (length " + text(planar.length) + ")");
    }
    PieceList pieces;
    addWord(pieces, planar);
    Result result;
    result.status = SolveStatus::kOk;
    result.message = "ok";
    result.path = buildPath(pieces, problem, 0.0);
    result.summary.objective = planar.length;  // a closed form: no iterations
    result.summary.path_kind = PathKind::kAnswer;
    result.diagnostics.set("word", std::string(dubinsWordName(planar.word)));
    std::string lengths;
    lengths.reserve(3 * 25);
    for (int i = 0; i < 3; ++i) {
      if (i > 0) lengths += ',';
      appendNumber(lengths, planar.pieceLength(i));
    }
    result.diagnostics.set("segment_lengths", std::move(lengths));
    result.diagnostics.set("length", planar.length);
    result.diagnostics.set("horizontal_length", planar.length);
    return result;
  }

  static Result solveAirplane(const Problem& problem, const ParamValues& params, double radius,
                              double max_climb_deg, double scale) {
    const Point& p0 = problem.start.position;
    const Point& p1 = problem.goal.position;
    const auto found = shortestDubinsAirplanePath(
        {p0(0), p0(1), p0(2), problem.start.yaw_deg * kDegToRad},
        {p1(0), p1(1), p1(2), problem.goal.yaw_deg * kDegToRad}, radius, max_climb_deg * kDegToRad);
    if (!found) return Result::failure(SolveStatus::kUnsupported, found.error());
    const DubinsAirplanePath& airplane = *found;
    if (!std::isfinite(airplane.length)) {
      return Result::failure(
          SolveStatus::kNumericalFailure,
          "no finite Dubins airplane path (length " + text(airplane.length) + ")");
    }

    const double slope = airplane.slope;
    // The geometry keeps |slope| ≤ tan γ̄ (low altitude: to 1e−12); never return ok above it.
    const double tan_bound = std::tan(max_climb_deg * kDegToRad);
    if (!(std::abs(slope) <= tan_bound * (1.0 + 1e-12))) {
      return Result::failure(
          SolveStatus::kNumericalFailure,
          "internal check: climb " + text(std::abs(slope)) +
              " m per horizontal metre exceeds tan(max_climb_deg) = " + text(tan_bound));
    }
    const double climb_rad = std::atan(slope);
    const double climb_deg = climb_rad / kDegToRad;
    const bool accept_path_pitch = params.choice("end_pitch") == "path";
    for (const auto& [label, pose] :
         {std::pair{"start", &problem.start}, std::pair{"goal", &problem.goal}}) {
      if (!accept_path_pitch &&
          std::abs(climb_rad - pose->pitch_deg * kDegToRad) > kPitchMatchTolerance) {
        return Result::failure(
            SolveStatus::kUnsupported,
            std::string(label) + ".pitch_deg = " + text(pose->pitch_deg) +
                ": the Dubins airplane flies at one climb angle, here " + text(climb_deg) +
                " deg, and cannot meet another end pitch (end_pitch=path accepts the climb "
                "angle as the end pitch)");
      }
    }

    const PieceList pieces = airplanePieces(airplane);
    Path path = buildPath(pieces, problem, slope);
    if (airplane.altitude != DubinsAltitude::kLow) {
      if (const std::string defect = joinDefect(path, p1, scale); !defect.empty()) {
        return Result::failure(SolveStatus::kNumericalFailure,
                               "the " + std::string(dubinsAltitudeName(airplane.altitude)) +
                                   "-altitude path failed its check: " + defect);
      }
    }

    Result result;
    result.status = SolveStatus::kOk;
    result.message = airplaneMessage(airplane, problem, max_climb_deg, accept_path_pitch);
    result.path = std::move(path);
    result.summary.objective = airplane.length;  // a closed form: no iterations
    result.summary.path_kind = PathKind::kAnswer;
    result.summary.free_end_pitch = accept_path_pitch;  // the climb angle, stated in the message

    const double stretch = std::sqrt(1.0 + slope * slope);  // 3D length per horizontal metre
    // One length per letter of the word; the helix turns have their own diagnostics.
    const int helix_piece = airplane.helix_turns == 0     ? -1
                            : airplane.extension_at_start ? 0
                                                          : pieces.count - 1;
    std::string lengths;
    for (int i = 0; i < pieces.count; ++i) {
      if (i == helix_piece) continue;
      if (!lengths.empty()) lengths += ',';
      lengths += text(pieces[i].radius * pieces[i].normalized * stretch);
    }
    result.diagnostics.set("word", wordText(airplane));
    result.diagnostics.set("segment_lengths", lengths);
    result.diagnostics.set("length", airplane.length);
    result.diagnostics.set("horizontal_length", airplane.horizontal_length);
    result.diagnostics.set("climb_angle_deg", climb_deg);
    result.diagnostics.set("start_pitch_error_deg", climb_deg - problem.start.pitch_deg);
    result.diagnostics.set("goal_pitch_error_deg", climb_deg - problem.goal.pitch_deg);
    result.diagnostics.set("altitude_case", std::string(dubinsAltitudeName(airplane.altitude)));
    result.diagnostics.set("helix_turns", static_cast<std::int64_t>(airplane.helix_turns));
    result.diagnostics.set("required_horizontal_length", airplane.required_horizontal_length);
    if (airplane.altitude != DubinsAltitude::kLow) {
      result.diagnostics.set("extension_at",
                             std::string(airplane.extension_at_start ? "start" : "goal"));
      result.diagnostics.set("climb_at_bound", std::string(airplane.at_climb_bound ? "yes" : "no"));
    }
    if (airplane.helix_turns > 0) {
      result.diagnostics.set("helix_radius", airplane.extension.radius);
      result.diagnostics.set("helix_length",
                             airplane.extension.radius * airplane.extension.angle * stretch);
    } else if (airplane.altitude == DubinsAltitude::kMedium) {
      result.diagnostics.set("intermediate_arc_deg", airplane.extension.angle / kDegToRad);
    }
    return result;
  }

  // Arcs and lines of `pieces`, lifted to 3D with `slope` metres of climb per horizontal metre.
  static Path buildPath(const PieceList& pieces, const Problem& problem, double slope) {
    const bool is3d = problem.dim == 3;
    const PathPose start{problem.start.position, problem.start.yaw_deg * kDegToRad};
    const PathPose goal{problem.goal.position, problem.goal.yaw_deg * kDegToRad};
    const auto present = [&](int i) { return pieces[i].normalized > kSkipPieceBelow; };
    const auto climb = [&](int i) {
      return is3d ? slope * pieces[i].radius * pieces[i].normalized : 0.0;
    };
    const auto arcAt = [&](const PathPose& pose, int i) {
      ArcSegment arc = tangentArc(pose, pieces[i].turn, pieces[i].radius);
      arc.sweep = pieces[i].turn * pieces[i].normalized;
      arc.climb = climb(i);
      return arc;
    };

    Path path;
    path.dim = problem.dim;
    path.segments.reserve(static_cast<std::size_t>(pieces.count));  // one allocation

    // Pieces before the join, forward from the start pose; `forward` is where the join begins.
    PathPose forward = start;
    for (int i = 0; i < pieces.join; ++i) {
      if (!present(i)) continue;
      const ArcSegment arc = arcAt(forward, i);
      path.segments.emplace_back(arc);
      forward.position = segmentPoint(path.segments.back(), 1.0);
      forward.heading += arc.sweep;
    }

    // Pieces after the join, backward from the goal pose; `backward` is where they begin.
    PathPose backward = goal;
    std::array<ArcSegment, 3> after{};
    int after_count = 0;
    for (int i = pieces.count - 1; i > pieces.join; --i) {
      if (!present(i)) continue;
      ArcSegment arc = arcAt(backward, i);
      arc.start_angle -= arc.sweep;
      if (is3d) arc.center(2) -= arc.climb;
      backward.position = segmentPoint(arc, 0.0);
      backward.heading -= arc.sweep;
      after[static_cast<std::size_t>(after_count++)] = std::move(arc);
    }

    // The join: a line joins the two exactly; a middle arc (CCC) starts where `forward` is.
    if (present(pieces.join)) {
      if (pieces[pieces.join].turn == 0) {
        path.segments.emplace_back(LineSegment{forward.position, backward.position});
      } else {
        path.segments.emplace_back(arcAt(forward, pieces.join));
      }
    }
    for (int i = after_count - 1; i >= 0; --i) {
      path.segments.emplace_back(std::move(after[static_cast<std::size_t>(i)]));
    }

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
