// Tests of the 3D dubins solver, the Dubins airplane (baselines/dubins_airplane.hpp):
//  - every case (low, medium, high altitude; climbs and descents; each of the six planar Dubins
//    words) meets the poses' positions and yaws to 1e−9, never exceeds the climb bound (each
//    segment's climb per horizontal metre, and the end tangents), is continuous (the harness's own
//    metrics: no gap or kink beyond 1e−9), and is at least as long as the planar Dubins path and
//    |Δz| / sin γ̄, which it equals when it climbs at the bound;
//  - the low-altitude case (and 2D) equals the previous solver bit for bit: its construction is
//    written again below and its numbers computed from its formula;
//  - against a brute-force search over the helix turns and the intermediate arc (either end,
//    either turn, angle sampled finely then refined, any of the six words after it) the length is
//    the minimum to 1e−9 relative, also where no member meets the climb bound exactly;
//  - end pitch: end_pitch=match refuses, end_pitch=path (the 3D scenario setting) says so; the
//    pitch-error diagnostics with unequal start and goal pitches; the helix-turn limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "baselines/dubins_airplane.hpp"
#include "baselines/dubins_geometry.hpp"
#include "baselines/builtin_solvers.hpp"
#include "bench/measure/metrics.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegToRad = kPi / 180.0;  // as the solver converts degrees
constexpr double kInfinity = std::numeric_limits<double>::infinity();

const Solver& dubinsSolver() {
  const Solver* solver = builtinSolvers().find("dubins");
  EXPECT_NE(solver, nullptr);
  return *solver;
}

// Solves with the scenario's settings plus `overrides`, as the CLI does with --set.
Result solveWith(const Problem& problem, const ParamSettings& overrides = {}) {
  const Solver& solver = dubinsSolver();
  ParamSettings settings = solver.scenarioSettings(problem).front();
  for (const auto& [key, value] : overrides) settings[key] = value;
  const auto params = resolveParams(solver.parameters(), settings);
  if (!params.ok()) return Result::failure(SolveStatus::kInvalidInput, params.error());
  return solver.solve(problem, *params);
}

double diagnosticNumber(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (value == nullptr || !std::holds_alternative<double>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not a number";
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::get<double>(*value);
}

std::string diagnosticText(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (value == nullptr || !std::holds_alternative<std::string>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not text";
    return {};
  }
  return std::get<std::string>(*value);
}

std::int64_t diagnosticInteger(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (value == nullptr || !std::holds_alternative<std::int64_t>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not an integer";
    return -1;
  }
  return std::get<std::int64_t>(*value);
}

Problem spatialProblem(const PlanarPose& a, double z0, const PlanarPose& b, double z1,
                       double radius, double max_climb_deg) {
  Problem problem;
  problem.name = "dubins-airplane-test";
  problem.dim = 3;
  problem.start.position = point({a.x, a.y, z0});
  problem.start.yaw_deg = a.heading / kDegToRad;
  problem.goal.position = point({b.x, b.y, z1});
  problem.goal.yaw_deg = b.heading / kDegToRad;
  problem.turning_radius = radius;
  problem.max_climb_deg = max_climb_deg;
  return problem;
}

// The poses as the solver reads them (yaw in degrees back to radians).
PlanarPose planarStart(const Problem& problem) {
  return {problem.start.position(0), problem.start.position(1), problem.start.yaw_deg * kDegToRad};
}
PlanarPose planarGoal(const Problem& problem) {
  return {problem.goal.position(0), problem.goal.position(1), problem.goal.yaw_deg * kDegToRad};
}

double planarLength(const Problem& problem) {
  return shortestDubinsPath(planarStart(problem), planarGoal(problem), problem.turning_radius)
      .length;
}

double angleBetween(const Point& a, const Point& b) {
  const Point ua = a.normalized();
  const Point ub = b.normalized();
  return 2.0 * std::asin(std::min(1.0, (ua - ub).norm() / 2.0));
}

// ---------------------------------------------------------------------------------------------
// Sampled cases: random pose pairs (a third of them close, where CCC words win and the planar
// Dubins distance jumps), grouped by the planar word, each given a low, medium or high altitude
// climb or descent.

struct AirplaneCase {
  Problem problem;
  DubinsWord word;          // the planar Dubins word between the poses
  DubinsAltitude altitude;  // the case the climb was chosen for
  double planar_length = 0.0;
  double required = 0.0;  // |Δz| / tan γ̄
};

// Fills every (word, altitude, climb sign) bucket with `per_bucket` cases.
std::vector<AirplaneCase> sampledCases(int per_bucket, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  std::uniform_real_distribution<double> radius_of(0.5, 2.5);
  const double bounds_deg[] = {8.0, 15.0, 25.0, 40.0};
  std::map<std::tuple<int, int, int>, int> filled;
  std::vector<AirplaneCase> cases;
  const std::size_t wanted = static_cast<std::size_t>(kDubinsWordCount * 3 * 2 * per_bucket);
  for (int trial = 0; cases.size() < wanted && trial < 200000; ++trial) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    const double spread = trial % 3 == 0 ? 0.25 : 1.0;
    const PlanarPose b{a.x + spread * coordinate(rng), a.y + spread * coordinate(rng),
                       heading(rng)};
    const double radius = radius_of(rng);
    const double bound_deg = bounds_deg[trial % 4];
    const double tan_bound = std::tan(bound_deg * kDegToRad);
    Problem problem = spatialProblem(a, 1.0, b, 1.0, radius, bound_deg);
    const DubinsPath2D planar =
        shortestDubinsPath(planarStart(problem), planarGoal(problem), radius);
    for (int altitude = 0; altitude < 3; ++altitude) {
      for (int sign : {1, -1}) {
        int& count = filled[{static_cast<int>(planar.word), altitude, sign}];
        if (count >= per_bucket) continue;
        double required = 0.0;
        if (altitude == 0) required = unit(rng) * planar.length;
        if (altitude == 1) required = planar.length + unit(rng) * kTwoPi * radius;
        if (altitude == 2) {
          const int turns = 1 + static_cast<int>(trial % 3);
          required = planar.length + (turns + unit(rng)) * kTwoPi * radius;
        }
        AirplaneCase c{problem, planar.word, static_cast<DubinsAltitude>(altitude), planar.length,
                       required};
        c.problem.goal.position(2) = 1.0 + sign * required * tan_bound;
        c.required = std::abs(c.problem.goal.position(2) - 1.0) / tan_bound;
        cases.push_back(c);
        ++count;
      }
    }
  }
  EXPECT_EQ(cases.size(), wanted) << "the random pairs do not cover every word";
  return cases;
}

std::string caseName(const AirplaneCase& c) {
  const Problem& p = c.problem;
  return std::string(dubinsWordName(c.word)) + " " + std::string(dubinsAltitudeName(c.altitude)) +
         ": (" + std::to_string(p.start.position(0)) + ", " + std::to_string(p.start.position(1)) +
         ", yaw " + std::to_string(p.start.yaw_deg) + ") -> (" +
         std::to_string(p.goal.position(0)) + ", " + std::to_string(p.goal.position(1)) + ", yaw " +
         std::to_string(p.goal.yaw_deg) + "), dz " +
         std::to_string(p.goal.position(2) - p.start.position(2)) + ", radius " +
         std::to_string(p.turning_radius) + ", bound " + std::to_string(p.max_climb_deg);
}

TEST(DubinsAirplane, EveryCaseMeetsThePosesWithinTheClimbBound) {
  int medium = 0, medium_at_bound = 0;
  for (const AirplaneCase& c : sampledCases(6, 12)) {
    SCOPED_TRACE(caseName(c));
    const Problem& problem = c.problem;
    const Result result = solveWith(problem);
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_EQ(result.path.dim, 3);
    const double dz = problem.goal.position(2) - problem.start.position(2);
    const double tan_bound = std::tan(problem.max_climb_deg * kDegToRad);
    const double scale = 1.0 + problem.start.position.norm() + problem.goal.position.norm();
    EXPECT_EQ(diagnosticText(result, "altitude_case"), dubinsAltitudeName(c.altitude));

    // The harness's metrics: ends at the poses' positions, no gap or kink at the joins.
    const PathMetrics metrics = computeMetrics(result.path, problem);
    EXPECT_LE(metrics.start_position_error, 1e-9 * scale);
    EXPECT_LE(metrics.goal_position_error, 1e-9 * scale);
    EXPECT_LE(metrics.max_join_gap, 1e-9 * scale);
    EXPECT_LE(metrics.max_tangent_jump_deg, 1e-9 / kDegToRad);
    EXPECT_NEAR(metrics.length, diagnosticNumber(result, "length"), 1e-12 * metrics.length);

    // Yaw met at both ends; the end pitch is the climb angle, within the bound.
    const double climb_deg = diagnosticNumber(result, "climb_angle_deg");
    EXPECT_LE(std::abs(climb_deg), problem.max_climb_deg * (1.0 + 1e-12));
    EXPECT_NEAR(std::tan(climb_deg * kDegToRad), dz / diagnosticNumber(result, "horizontal_length"),
                1e-12);
    for (const auto& [tangent, pose] : {std::pair{pathStartTangent(result.path), &problem.start},
                                        std::pair{pathEndTangent(result.path), &problem.goal}}) {
      const Point horizontal = point({tangent(0), tangent(1)});
      EXPECT_LE(angleBetween(horizontal, point({std::cos(pose->yaw_deg * kDegToRad),
                                                std::sin(pose->yaw_deg * kDegToRad)})),
                1e-9);
      EXPECT_NEAR(std::asin(tangent(2)) / kDegToRad, climb_deg, 1e-9);
    }

    // Every segment climbs at the same angle, within the bound; arcs have radius ≥ ρ.
    const double slope = dz / diagnosticNumber(result, "horizontal_length");
    for (const Segment& segment : result.path.segments) {
      double rise = 0.0, run = 0.0;
      if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
        EXPECT_GE(arc->radius, problem.turning_radius);
        rise = arc->climb;
        run = arc->radius * std::abs(arc->sweep);
      } else {
        const auto& line = std::get<LineSegment>(segment);
        rise = line.end(2) - line.start(2);
        run = std::hypot(line.end(0) - line.start(0), line.end(1) - line.start(1));
      }
      EXPECT_LE(std::abs(rise), tan_bound * run * (1.0 + 1e-12) + 1e-15 * scale);
      EXPECT_NEAR(rise, slope * run, 1e-12 * scale);
    }

    // Lower bounds, met with equality when the climb is at the bound.
    EXPECT_GE(metrics.length, c.planar_length * (1.0 - 1e-12));
    EXPECT_GE(metrics.length,
              std::abs(dz) / std::sin(problem.max_climb_deg * kDegToRad) * (1.0 - 1e-12));
    if (c.altitude == DubinsAltitude::kLow) {
      EXPECT_NEAR(metrics.length, std::hypot(c.planar_length, dz), 1e-12 * metrics.length);
      EXPECT_EQ(diagnosticInteger(result, "helix_turns"), 0);
      continue;
    }
    // Climbs extend at the start, descents before the goal (a medium one may use the other end).
    const std::string extension_at = diagnosticText(result, "extension_at");
    if (c.altitude == DubinsAltitude::kHigh) {
      EXPECT_EQ(extension_at, dz > 0.0 ? "start" : "goal");
    } else {
      EXPECT_TRUE(extension_at == "start" || extension_at == "goal") << extension_at;
    }
    const bool bound = diagnosticText(result, "climb_at_bound") == "yes";
    if (c.altitude == DubinsAltitude::kMedium) {
      ++medium;
      if (bound) ++medium_at_bound;
    }
    if (bound) {
      EXPECT_NEAR(metrics.length, std::abs(dz) / std::sin(problem.max_climb_deg * kDegToRad),
                  1e-9 * metrics.length);
      EXPECT_NEAR(std::abs(climb_deg), problem.max_climb_deg, 1e-9);
    } else {
      EXPECT_EQ(c.altitude, DubinsAltitude::kMedium) << "high altitude always meets the bound";
      EXPECT_NE(result.message.find("below the bound"), std::string::npos) << result.message;
    }
    if (c.altitude == DubinsAltitude::kHigh) {
      const double turns_real = (c.required - c.planar_length) / (kTwoPi * problem.turning_radius);
      const auto turns = diagnosticInteger(result, "helix_turns");
      EXPECT_EQ(static_cast<double>(turns), std::floor(turns_real));
      const double helix_radius = diagnosticNumber(result, "helix_radius");
      EXPECT_GE(helix_radius, problem.turning_radius);
      EXPECT_LT(helix_radius, problem.turning_radius * (1.0 + 1.0 / static_cast<double>(turns)));
      EXPECT_NE(result.message.find("helix turn"), std::string::npos) << result.message;
    } else {
      EXPECT_EQ(diagnosticText(result, "word").size(),
                diagnosticInteger(result, "helix_turns") == 0 ? 4u : 3u);
    }
  }
  // Most medium cases meet the bound; close poses can fall where the planar lengths jump.
  EXPECT_GE(medium_at_bound, 0.8 * medium);
}

// ---------------------------------------------------------------------------------------------
// The previous solver (low altitude, and 2D), written again from its construction: the planar
// Dubins path, climb per horizontal metre slope = Δz / L_h, piece i climbing slope·ρ·n_i; the first
// piece forward from the start pose, the last backward from the goal pose, the middle one joining.

struct PreviousResult {
  Path path;
  std::string word, segment_lengths;
  double length = 0.0, horizontal_length = 0.0, climb_angle_deg = 0.0;
};

ArcSegment previousTangentArc(const Point& position, double heading, int turn, double radius) {
  ArcSegment arc;
  arc.center = position;
  arc.center(0) -= turn * radius * std::sin(heading);
  arc.center(1) += turn * radius * std::cos(heading);
  arc.radius = radius;
  arc.start_angle = heading - turn * (kPi / 2.0);
  return arc;
}

PreviousResult previousSolver(const Problem& problem) {
  const double rho = problem.turning_radius;
  const DubinsPath2D planar = shortestDubinsPath(planarStart(problem), planarGoal(problem), rho);
  const bool is3d = problem.dim == 3;
  const double slope =
      is3d ? (problem.goal.position(2) - problem.start.position(2)) / planar.length : 0.0;
  const auto n = [&](int i) { return planar.normalized[static_cast<std::size_t>(i)]; };
  const auto turn = [&](int i) { return dubinsPieceTurn(planar.word, i); };
  const auto climb = [&](int i) { return is3d ? slope * rho * n(i) : 0.0; };
  PreviousResult out;
  out.path.dim = problem.dim;
  Point first_end = problem.start.position;
  double first_heading = problem.start.yaw_deg * kDegToRad;
  if (n(0) > 1e-12) {
    ArcSegment arc = previousTangentArc(first_end, first_heading, turn(0), rho);
    arc.sweep = turn(0) * n(0);
    arc.climb = climb(0);
    out.path.segments.emplace_back(arc);
    first_end = segmentPoint(arc, 1.0);
    first_heading += arc.sweep;
  }
  Point last_start = problem.goal.position;
  ArcSegment last;
  if (n(2) > 1e-12) {
    last = previousTangentArc(last_start, problem.goal.yaw_deg * kDegToRad, turn(2), rho);
    last.sweep = turn(2) * n(2);
    last.climb = climb(2);
    last.start_angle -= last.sweep;
    if (is3d) last.center(2) -= last.climb;
    last_start = segmentPoint(last, 0.0);
  }
  if (n(1) > 1e-12) {
    if (turn(1) == 0) {
      out.path.segments.emplace_back(LineSegment{first_end, last_start});
    } else {
      ArcSegment arc = previousTangentArc(first_end, first_heading, turn(1), rho);
      arc.sweep = turn(1) * n(1);
      arc.climb = climb(1);
      out.path.segments.emplace_back(arc);
    }
  }
  if (n(2) > 1e-12) out.path.segments.emplace_back(last);
  const double stretch = std::sqrt(1.0 + slope * slope);
  out.word = dubinsWordName(planar.word);
  out.segment_lengths = formatNumber(rho * n(0) * stretch) + "," +
                        formatNumber(rho * n(1) * stretch) + "," +
                        formatNumber(rho * n(2) * stretch);
  out.length = planar.length * stretch;
  out.horizontal_length = planar.length;
  out.climb_angle_deg = std::atan(slope) / kDegToRad;
  return out;
}

void expectSameSegments(const Path& a, const Path& b) {
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    ASSERT_EQ(a.segments[i].index(), b.segments[i].index());
    if (const auto* arc = std::get_if<ArcSegment>(&a.segments[i])) {
      const auto& other = std::get<ArcSegment>(b.segments[i]);
      EXPECT_EQ(arc->center, other.center);
      EXPECT_EQ(arc->radius, other.radius);
      EXPECT_EQ(arc->start_angle, other.start_angle);
      EXPECT_EQ(arc->sweep, other.sweep);
      EXPECT_EQ(arc->climb, other.climb);
    } else {
      const auto& line = std::get<LineSegment>(a.segments[i]);
      const auto& other = std::get<LineSegment>(b.segments[i]);
      EXPECT_EQ(line.start, other.start);
      EXPECT_EQ(line.end, other.end);
    }
  }
}

TEST(DubinsAirplane, LowAltitudeAndPlanarEqualThePreviousSolverExactly) {
  int compared = 0;
  for (const AirplaneCase& c : sampledCases(4, 99)) {
    if (c.altitude != DubinsAltitude::kLow) continue;
    SCOPED_TRACE(caseName(c));
    for (int dim : {3, 2}) {
      Problem problem = c.problem;
      if (dim == 2) {
        problem.dim = 2;
        problem.start.position = point({problem.start.position(0), problem.start.position(1)});
        problem.goal.position = point({problem.goal.position(0), problem.goal.position(1)});
      }
      const Result result = solveWith(problem);
      ASSERT_TRUE(result.ok()) << result.message;
      const PreviousResult previous = previousSolver(problem);
      expectSameSegments(result.path, previous.path);
      EXPECT_EQ(diagnosticText(result, "word"), previous.word);
      EXPECT_EQ(diagnosticText(result, "segment_lengths"), previous.segment_lengths);
      EXPECT_EQ(diagnosticNumber(result, "length"), previous.length);
      EXPECT_EQ(diagnosticNumber(result, "horizontal_length"), previous.horizontal_length);
      if (dim == 3) {
        EXPECT_EQ(diagnosticNumber(result, "climb_angle_deg"), previous.climb_angle_deg);
        EXPECT_EQ(diagnosticNumber(result, "start_pitch_error_deg"),
                  previous.climb_angle_deg - problem.start.pitch_deg);
        EXPECT_EQ(diagnosticNumber(result, "goal_pitch_error_deg"),
                  previous.climb_angle_deg - problem.goal.pitch_deg);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2 * kDubinsWordCount * 2 * 4);
}

// ---------------------------------------------------------------------------------------------
// Brute force. The family: k ≥ 0 whole helix turns of a radius ρ_h ≥ ρ, an intermediate arc of
// radius ρ and angle a ∈ [0, 2π] at the start or just before the goal, turning left or right, and
// any of the six Dubins words on its other side. With k ≥ 1 the horizontal length reaches any
// value ≥ L_d + 2πρ (ρ_h grows continuously), so the search below is for k = 0: a sampled on a
// grid, then refined by bisection to each crossing of L_req on a continuous stretch of one word,
// by bisection towards each end of a stretch, and by golden sections at the sampled minima.

// The pose after turning `turn` through `angle` on a circle of radius ρ: closed-form circle
// steps, written independently of the solver's construction.
PlanarPose turnBy(const PlanarPose& pose, int turn, double radius, double angle) {
  const double h1 = pose.heading + turn * angle;
  return {pose.x + turn * radius * (std::sin(h1) - std::sin(pose.heading)),
          pose.y + turn * radius * (std::cos(pose.heading) - std::cos(h1)), h1};
}

struct BruteForce {
  PlanarPose start, goal;
  double radius = 0.0;
  double target = 0.0;  // L_req
  bool at_start = true;
  int turn = 1;

  // The candidate words on the other side of the arc of `angle`.
  std::array<DubinsCandidate, kDubinsWordCount> candidates(double angle) const {
    if (at_start) {
      return shortestDubinsPath(turnBy(start, turn, radius, angle), goal, radius).candidates;
    }
    const PlanarPose reversed_goal{goal.x, goal.y, goal.heading + kPi};
    const PlanarPose before = turnBy(reversed_goal, -turn, radius, angle);
    return shortestDubinsPath(start, {before.x, before.y, before.heading - kPi}, radius).candidates;
  }
  // Whether the arc of `angle` and the pieces of `c` fly from the start to the goal (to 1e−10):
  // only members that do are counted. Where a word is about to cease to exist, its closed-form
  // pieces are only √ε accurate, and such a "member" could look a few 1e−9 shorter than it is.
  bool closes(double angle, const DubinsCandidate& c) const {
    PlanarPose pose = start;
    if (at_start) pose = turnBy(pose, turn, radius, angle);
    for (int i = 0; i < 3; ++i) {
      const double n = c.normalized[static_cast<std::size_t>(i)];
      const int piece_turn = dubinsPieceTurn(c.word, i);
      if (piece_turn == 0) {
        pose.x += radius * n * std::cos(pose.heading);
        pose.y += radius * n * std::sin(pose.heading);
      } else {
        pose = turnBy(pose, piece_turn, radius, n);
      }
    }
    if (!at_start) pose = turnBy(pose, turn, radius, angle);
    const double scale = 1.0 + std::abs(goal.x) + std::abs(goal.y);
    return std::hypot(pose.x - goal.x, pose.y - goal.y) <= 1e-10 * scale &&
           std::abs(std::remainder(pose.heading - goal.heading, kTwoPi)) <= 1e-10;
  }
  // Horizontal length with word w, +∞ when w does not exist there or does not close.
  double value(double angle, const DubinsCandidate& c) const {
    return c.feasible && closes(angle, c) ? radius * angle + c.length : kInfinity;
  }
  double value(double angle, int w) const {
    return value(angle, candidates(angle)[static_cast<std::size_t>(w)]);
  }
};

bool sameStretch(const DubinsCandidate& a, const DubinsCandidate& b) {
  if (!a.feasible || !b.feasible) return false;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(a.normalized[static_cast<std::size_t>(i)] -
                 b.normalized[static_cast<std::size_t>(i)]) > 0.5) {
      return false;
    }
  }
  return true;
}

// The shortest horizontal length ≥ L_req of the k = 0 family (both ends, both turns).
double bruteForceHorizontal(const Problem& problem, double target) {
  constexpr int kGrid = 800;
  double best = kInfinity;
  const auto consider = [&](double v) {
    if (v >= target && v < best) best = v;
  };
  for (bool at_start : {true, false}) {
    for (int turn : {1, -1}) {
      const BruteForce f{planarStart(problem),
                         planarGoal(problem),
                         problem.turning_radius,
                         target,
                         at_start,
                         turn};
      std::vector<std::array<DubinsCandidate, kDubinsWordCount>> grid(kGrid + 1);
      std::vector<double> angles(kGrid + 1);
      for (int i = 0; i <= kGrid; ++i) {
        angles[static_cast<std::size_t>(i)] = kTwoPi * i / kGrid;
        grid[static_cast<std::size_t>(i)] = f.candidates(angles[static_cast<std::size_t>(i)]);
      }
      const auto sampled = [&](int i, int w) {
        return f.value(angles[static_cast<std::size_t>(i)],
                       grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(w)]);
      };
      const auto continuous = [&](int i, int j, int w) {
        return sameStretch(grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(w)],
                           grid[static_cast<std::size_t>(j)][static_cast<std::size_t>(w)]);
      };
      for (int w = 0; w < kDubinsWordCount; ++w) {
        for (int i = 0; i <= kGrid; ++i) {
          const double v = sampled(i, w);
          if (!std::isfinite(v)) continue;
          consider(v);
          for (int j : {i - 1, i + 1}) {
            if (j < 0 || j > kGrid) continue;
            const double vj = sampled(j, w);
            if (continuous(i, j, w)) {
              // A crossing of L_req between i and j: bisect to it.
              if (v >= target && vj < target) {
                double above = angles[static_cast<std::size_t>(i)];
                double below = angles[static_cast<std::size_t>(j)];
                for (int step = 0; step < 60; ++step) {
                  const double mid = 0.5 * (above + below);
                  const double vm = f.value(mid, w);
                  if (vm >= target) {
                    above = mid;
                    consider(vm);
                  } else {
                    below = mid;
                  }
                }
              }
            } else if (v >= target) {
              // The stretch ends between i and j: bisect towards its end.
              double inside = angles[static_cast<std::size_t>(i)];
              double outside = angles[static_cast<std::size_t>(j)];
              DubinsCandidate inside_c =
                  grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(w)];
              for (int step = 0; step < 60; ++step) {
                const double mid = 0.5 * (inside + outside);
                const DubinsCandidate c = f.candidates(mid)[static_cast<std::size_t>(w)];
                if (sameStretch(c, inside_c)) {
                  inside = mid;
                  inside_c = c;
                  consider(f.value(mid, c));
                } else {
                  outside = mid;
                }
              }
            }
          }
          // A sampled local minimum above L_req (strictly below both neighbours, so not a flat
          // stretch): golden sections between the neighbours.
          if (i > 0 && i < kGrid && v >= target && continuous(i, i - 1, w) &&
              continuous(i, i + 1, w) && v < sampled(i - 1, w) - 1e-13 &&
              v < sampled(i + 1, w) - 1e-13) {
            double lo = angles[static_cast<std::size_t>(i - 1)];
            double hi = angles[static_cast<std::size_t>(i + 1)];
            const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
            for (int step = 0; step < 80; ++step) {
              const double x1 = hi - ratio * (hi - lo);
              const double x2 = lo + ratio * (hi - lo);
              const double v1 = f.value(x1, w);
              const double v2 = f.value(x2, w);
              consider(v1);
              consider(v2);
              if (v1 < v2) {
                hi = x2;
              } else {
                lo = x1;
              }
            }
          }
        }
      }
    }
  }
  return best;
}

TEST(DubinsAirplane, LengthIsTheBruteForceMinimum) {
  int cases = 0, below_bound = 0;
  std::vector<AirplaneCase> sampled = sampledCases(2, 5);
  // More medium cases with close poses, where the intermediate arc's length can jump over L_req.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  for (int i = 0; i < 60; ++i) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    const PlanarPose b{coordinate(rng), coordinate(rng), heading(rng)};
    Problem problem = spatialProblem(a, 0.0, b, 0.0, 1.0, 15.0);
    const double planar = planarLength(problem);
    const double required = planar + unit(rng) * kTwoPi;
    problem.goal.position(2) = (i % 2 == 0 ? 1.0 : -1.0) * required * std::tan(15.0 * kDegToRad);
    sampled.push_back({problem, DubinsWord::kLSL, DubinsAltitude::kMedium, planar, required});
  }
  for (const AirplaneCase& c : sampled) {
    SCOPED_TRACE(caseName(c));
    const Problem& problem = c.problem;
    const Result result = solveWith(problem);
    ASSERT_TRUE(result.ok()) << result.message;
    const double dz = problem.goal.position(2) - problem.start.position(2);
    const double target = std::abs(dz) / std::tan(problem.max_climb_deg * kDegToRad);
    const double planar = planarLength(problem);
    // k ≥ 1 reaches every horizontal length from L_d + 2πρ on; k = 0 is searched.
    const double with_turns = std::max(target, planar + kTwoPi * problem.turning_radius);
    const double horizontal = std::min(with_turns, bruteForceHorizontal(problem, target));
    const double brute = std::hypot(horizontal, dz);
    const double ours = computeMetrics(result.path, problem).length;
    EXPECT_NEAR(ours, brute, 1e-9 * brute);
    if (diagnosticText(result, "altitude_case") != "low" &&
        diagnosticText(result, "climb_at_bound") == "no") {
      ++below_bound;
    }
    ++cases;
  }
  EXPECT_EQ(cases, kDubinsWordCount * 3 * 2 * 2 + 60);
  // The close medium cases include some where no member meets L_req: that branch is tested too.
  EXPECT_GE(below_bound, 3);
}

// ---------------------------------------------------------------------------------------------

TEST(DubinsAirplane, ScenarioSettingsAcceptThePathPitchIn3DOnly) {
  Problem problem = spatialProblem({0, 0, 0}, 0.0, {8, 3, 1.0}, 1.0, 1.5, 20.0);
  const auto spatial = dubinsSolver().scenarioSettings(problem);
  ASSERT_EQ(spatial.size(), 1u);
  EXPECT_EQ(std::get<std::string>(spatial.front().at("end_pitch")), "path");
  EXPECT_EQ(std::get<double>(spatial.front().at("max_climb_deg")), 20.0);
  problem.dim = 2;
  problem.start.position = point({0.0, 0.0});
  problem.goal.position = point({8.0, 3.0});
  const auto planar = dubinsSolver().scenarioSettings(problem);
  ASSERT_EQ(planar.size(), 1u);
  EXPECT_EQ(planar.front().count("end_pitch"), 0u);
}

TEST(DubinsAirplane, PitchErrorsComeFromEachPosesOwnPitch) {
  // Unequal start and goal pitches, both unlike the climb angle: each error is its own.
  Problem problem = spatialProblem({0, 0, 0.3}, 0.0, {9, 4, 1.2}, 1.5, 1.0, 15.0);
  problem.start.pitch_deg = 7.0;
  problem.goal.pitch_deg = -4.0;
  const Result result = solveWith(problem);
  ASSERT_TRUE(result.ok()) << result.message;
  const double dz = 1.5;
  const double climb_deg = std::atan(dz / planarLength(problem)) / kDegToRad;
  EXPECT_NEAR(diagnosticNumber(result, "climb_angle_deg"), climb_deg, 1e-12);
  EXPECT_NEAR(diagnosticNumber(result, "start_pitch_error_deg"), climb_deg - 7.0, 1e-12);
  EXPECT_NEAR(diagnosticNumber(result, "goal_pitch_error_deg"), climb_deg + 4.0, 1e-12);
  // The message says the end pitch is the climb angle, with the numbers.
  EXPECT_NE(result.message.find("end pitch is the climb angle"), std::string::npos);
  char climb_text[32];
  std::snprintf(climb_text, sizeof(climb_text), "%.6g", climb_deg);
  EXPECT_NE(result.message.find(climb_text), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("7 deg (start)"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("-4 deg (goal)"), std::string::npos) << result.message;
  // The harness's heading errors show the pitch deviations.
  const PathMetrics metrics = computeMetrics(result.path, problem);
  EXPECT_NEAR(metrics.start_heading_error_deg, std::abs(climb_deg - 7.0), 1e-9);
  EXPECT_NEAR(metrics.goal_heading_error_deg, std::abs(climb_deg + 4.0), 1e-9);

  // end_pitch=match refuses, naming the pose whose pitch differs.
  const Result strict = solveWith(problem, {{"end_pitch", std::string("match")}});
  EXPECT_EQ(strict.status, SolveStatus::kUnsupported);
  EXPECT_NE(strict.message.find("start.pitch_deg = 7"), std::string::npos) << strict.message;
  problem.start.pitch_deg = climb_deg;
  const Result goal_differs = solveWith(problem, {{"end_pitch", std::string("match")}});
  EXPECT_EQ(goal_differs.status, SolveStatus::kUnsupported);
  EXPECT_NE(goal_differs.message.find("goal.pitch_deg = -4"), std::string::npos)
      << goal_differs.message;
  problem.goal.pitch_deg = climb_deg;
  const Result matched = solveWith(problem, {{"end_pitch", std::string("match")}});
  EXPECT_TRUE(matched.ok()) << matched.message;
  EXPECT_EQ(matched.message.find("end pitch is"), std::string::npos) << matched.message;
}

TEST(DubinsAirplane, MediumAndHighAltitudeMeetAPitchEqualToTheBound) {
  // A pitch of ±γ̄ at both poses is what medium and high altitude paths fly: match accepts them.
  for (double extra_turns : {0.4, 2.7}) {
    for (double sign : {1.0, -1.0}) {
      SCOPED_TRACE(::testing::Message() << extra_turns << " turns, sign " << sign);
      Problem problem = spatialProblem({1, 2, 0.5}, 3.0, {7, -1, 2.0}, 3.0, 1.2, 12.0);
      const double required = planarLength(problem) + extra_turns * kTwoPi * 1.2;
      problem.goal.position(2) = 3.0 + sign * required * std::tan(12.0 * kDegToRad);
      problem.start.pitch_deg = problem.goal.pitch_deg = sign * 12.0;
      const Result result = solveWith(problem, {{"end_pitch", std::string("match")}});
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_EQ(diagnosticText(result, "altitude_case"), extra_turns < 1.0 ? "medium" : "high");
      const PathMetrics metrics = computeMetrics(result.path, problem);
      EXPECT_LE(metrics.start_heading_error_deg, 1e-9);
      EXPECT_LE(metrics.goal_heading_error_deg, 1e-9);
      EXPECT_NEAR(metrics.length, required / std::cos(12.0 * kDegToRad), 1e-9 * metrics.length);
    }
  }
}

TEST(DubinsAirplane, VerticalClimbLoopsOverTheSamePoint) {
  // Same xy and yaw: L_d = 0. A climb needing less than one turn flies one whole turn of radius
  // ρ below the bound (no shorter closed path of radius ≥ ρ exists); more needs k whole turns.
  const double radius = 2.0;
  const double tan_bound = std::tan(15.0 * kDegToRad);
  for (double turns : {0.3, 1.0, 3.6}) {
    SCOPED_TRACE(turns);
    const double dz = turns * kTwoPi * radius * tan_bound;
    const Problem problem = spatialProblem({1, 1, 0.5}, 0.0, {1, 1, 0.5}, dz, radius, 15.0);
    const Result result = solveWith(problem);
    ASSERT_TRUE(result.ok()) << result.message;
    const PathMetrics metrics = computeMetrics(result.path, problem);
    EXPECT_LE(metrics.goal_position_error, 1e-9);
    EXPECT_LE(metrics.max_join_gap, 1e-9);
    const double horizontal = std::max(1.0, turns) * kTwoPi * radius;
    EXPECT_NEAR(metrics.length, std::hypot(horizontal, dz), 1e-9 * metrics.length);
    EXPECT_EQ(diagnosticInteger(result, "helix_turns"), std::max(1, static_cast<int>(turns)));
    EXPECT_EQ(diagnosticText(result, "climb_at_bound"), turns < 1.0 ? "no" : "yes");
  }
}

TEST(DubinsAirplane, TooManyHelixTurnsAreUnsupportedWithTheNumbers) {
  // 1e6 m of climb at radius 1 m and 15°: ~594000 turns, above the limit of 100000.
  const Problem problem = spatialProblem({0, 0, 0}, 0.0, {5, 0, 0}, 1e6, 1.0, 15.0);
  const Result result = solveWith(problem);
  EXPECT_EQ(result.status, SolveStatus::kUnsupported);
  EXPECT_NE(result.message.find("helix turns"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("100000"), std::string::npos) << result.message;
  EXPECT_TRUE(result.path.empty());
  // Below the limit the same climb is built: 1e4 m needs ~5940 turns.
  const Problem many = spatialProblem({0, 0, 0}, 0.0, {5, 0, 0}, 1e4, 1.0, 15.0);
  const Result built = solveWith(many);
  ASSERT_TRUE(built.ok()) << built.message;
  const PathMetrics metrics = computeMetrics(built.path, many);
  EXPECT_LE(metrics.goal_position_error, 1e-9 * 1e4);
  EXPECT_NEAR(metrics.length, 1e4 / std::sin(15.0 * kDegToRad), 1e-9 * metrics.length);
}

TEST(DubinsAirplane, RandomProblemsAreSolvedWithinTheTolerances) {
  // Turning radii from 1 mm to 100 m, bounds from 1° to 89°, climbs up to 60 m: every problem is
  // solved (or refused for too many helix turns), meets the poses and joins within 1e−9 and
  // keeps every arc within the climb bound.
  std::mt19937_64 rng(2025);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int solved = 0, refused = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double spread = trial % 3 == 0 ? 0.5 : trial % 3 == 1 ? 3.0 : 20.0;
    const PlanarPose a{20 * unit(rng) - 10, 20 * unit(rng) - 10, kTwoPi * unit(rng)};
    const PlanarPose b{a.x + spread * (2 * unit(rng) - 1), a.y + spread * (2 * unit(rng) - 1),
                       kTwoPi * unit(rng)};
    const double radius = std::exp(std::log(1e-3) + unit(rng) * std::log(1e5));
    const double bound_deg = 1.0 + 88.0 * unit(rng);
    const Problem problem =
        spatialProblem(a, 10 * unit(rng), b, (trial % 2 ? 60 : 5) * unit(rng), radius, bound_deg);
    const Result result = solveWith(problem);
    if (result.status == SolveStatus::kUnsupported) {
      EXPECT_NE(result.message.find("helix turns"), std::string::npos) << result.message;
      ++refused;
      continue;
    }
    ASSERT_TRUE(result.ok()) << "trial " << trial << ": " << result.message;
    ++solved;
    const PathMetrics metrics = computeMetrics(result.path, problem);
    const double scale = 1.0 + problem.start.position.norm() + problem.goal.position.norm();
    ASSERT_LE(metrics.start_position_error, 1e-9 * scale) << "trial " << trial;
    ASSERT_LE(metrics.goal_position_error, 1e-9 * scale) << "trial " << trial;
    ASSERT_LE(metrics.max_join_gap, 1e-9 * scale) << "trial " << trial;
    ASSERT_LE(metrics.max_tangent_jump_deg, 1e-9 / kDegToRad) << "trial " << trial;
    const double tan_bound = std::tan(bound_deg * kDegToRad);
    for (const Segment& segment : result.path.segments) {
      if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
        ASSERT_LE(std::abs(arc->climb),
                  tan_bound * arc->radius * std::abs(arc->sweep) * (1.0 + 1e-12))
            << "trial " << trial;
      }
    }
  }
  EXPECT_GT(solved, 19000);
  EXPECT_GT(refused, 0) << "no problem reached the helix-turn limit";
}

}  // namespace
}  // namespace smoothbench
