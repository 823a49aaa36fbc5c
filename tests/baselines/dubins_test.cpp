// Tests of the dubins baseline: the planar geometry (baselines/dubins_geometry.hpp) against the
// known lengths in algorithms.md and against OMPL's DubinsStateSpace (a second, independent
// implementation) on random pose pairs; every candidate word integrated forward must reach the
// goal; the Solver's path must chain continuously with curvature 1/ρ on its arcs; the 3D
// low-altitude Dubins airplane length √(L_h² + Δz²), the end-pitch modes and the invalid cases
// (medium and high altitude: dubins_airplane_test.cpp).
#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "baselines/dubins_geometry.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

// Length of OMPL's shortest Dubins path, metres. OMPL's distance() is ρ·(t + p + q).
double omplDubinsLength(const PlanarPose& a, const PlanarPose& b, double radius) {
  ompl::base::DubinsStateSpace space(radius);
  ompl::base::State* sa = space.allocState();
  ompl::base::State* sb = space.allocState();
  sa->as<ompl::base::SE2StateSpace::StateType>()->setXY(a.x, a.y);
  sa->as<ompl::base::SE2StateSpace::StateType>()->setYaw(a.heading);
  sb->as<ompl::base::SE2StateSpace::StateType>()->setXY(b.x, b.y);
  sb->as<ompl::base::SE2StateSpace::StateType>()->setYaw(b.heading);
  const double length = space.distance(sa, sb);
  space.freeState(sa);
  space.freeState(sb);
  return length;
}

// Smallest angle between two headings, radians.
double headingGap(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi));
}

// Flies the three pieces of `candidate` forward from `start` (closed-form circle steps, written
// independently of the solver's path construction) and returns the end pose.
PlanarPose flyCandidate(const PlanarPose& start, const DubinsCandidate& candidate, double radius) {
  PlanarPose pose = start;
  for (int i = 0; i < 3; ++i) {
    const double len = candidate.normalized[static_cast<std::size_t>(i)];
    const int turn = dubinsPieceTurn(candidate.word, i);
    if (turn == 0) {
      pose.x += radius * len * std::cos(pose.heading);
      pose.y += radius * len * std::sin(pose.heading);
    } else {
      const double h1 = pose.heading + turn * len;
      pose.x += turn * radius * (std::sin(h1) - std::sin(pose.heading));
      pose.y += turn * radius * (std::cos(pose.heading) - std::cos(h1));
      pose.heading = h1;
    }
  }
  return pose;
}

Problem planarProblem(const PlanarPose& a, const PlanarPose& b, double radius) {
  Problem problem;
  problem.name = "dubins-test";
  problem.dim = 2;
  problem.start.position = point({a.x, a.y});
  problem.start.yaw_deg = a.heading * kDeg;
  problem.goal.position = point({b.x, b.y});
  problem.goal.yaw_deg = b.heading * kDeg;
  problem.turning_radius = radius;
  return problem;
}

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

double angleBetween(const Point& a, const Point& b) {
  const Point ua = a.normalized();
  const Point ub = b.normalized();
  return 2.0 * std::asin(std::min(1.0, (ua - ub).norm() / 2.0));
}

double pathLength(const Path& path) {
  double total = 0.0;
  for (const auto& segment : path.segments) total += segmentLength(segment);
  return total;
}

// Joins continuous in position and tangent, arcs of radius ρ with curvature 1/ρ (2D) or the
// helix curvature ρ/(ρ² + b²) (3D), at least one segment, no zero-length pieces.
void expectWellFormed(const Path& path, double radius, double scale) {
  ASSERT_FALSE(path.segments.empty());
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const Segment& segment = path.segments[i];
    EXPECT_EQ(segmentDim(segment), path.dim);
    if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      EXPECT_DOUBLE_EQ(arc->radius, radius);
      if (path.dim == 2) {
        EXPECT_NEAR(segmentCurvature(segment, 0.5), 1.0 / radius, 1e-12 / radius);
      }
    } else {
      EXPECT_TRUE(std::holds_alternative<LineSegment>(segment)) << "only arcs and lines";
      EXPECT_EQ(segmentCurvature(segment, 0.5), 0.0);
    }
    EXPECT_GT(segmentLength(segment), 0.0) << "segment " << i << " has zero length";
    if (i + 1 < path.segments.size()) {
      const Segment& next = path.segments[i + 1];
      EXPECT_LE((segmentPoint(segment, 1.0) - segmentPoint(next, 0.0)).norm(), 1e-9 * scale)
          << "gap after segment " << i;
      EXPECT_LE(angleBetween(segmentUnitTangent(segment, 1.0), segmentUnitTangent(next, 0.0)), 1e-9)
          << "kink after segment " << i;
    }
  }
}

TEST(DubinsGeometry, KnownLengthsFromAlgorithmsDoc) {
  EXPECT_NEAR(shortestDubinsPath({0, 0, kPi / 2}, {4, 0, -kPi / 2}, 3.0).length, 16.453004, 1e-6);
  EXPECT_NEAR(shortestDubinsPath({0, 0, kPi / 2}, {1, 0, -kPi / 2}, 1.0).length, 6.032530, 1e-6);
  EXPECT_NEAR(shortestDubinsPath({0, 0, 0}, {4, 4, 3.142}, 1.0).length, 7.614500, 1e-6);
}

TEST(DubinsGeometry, NoSpuriousLoop) {
  // A quarter circle: p² rounds to ~0 and q to ~2π in some words; the answer is π/2, not 5π/2.
  const DubinsPath2D path = shortestDubinsPath({0, 0, 0}, {1, 1, kPi / 2}, 1.0);
  EXPECT_NEAR(path.length, kPi / 2, 1e-12);
  const Result result = solveWith(planarProblem({0, 0, 0}, {1, 1, kPi / 2}, 1.0));
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_NEAR(pathLength(result.path), kPi / 2, 1e-12);
  expectWellFormed(result.path, 1.0, 1.0);
}

TEST(DubinsGeometry, GoalOnTheStartCircleIsOneArc) {
  // The goal is the end of a single arc of θ ≤ 1.5 rad from the start: length ρθ exactly. Here
  // the word's circles coincide or touch, where rounding makes spurious loops and √ε errors.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> sweep(0.01, 1.5);
  std::uniform_real_distribution<double> radius_of(0.3, 3.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    const double theta = sweep(rng);
    const double radius = radius_of(rng);
    const int turn = trial % 2 == 0 ? 1 : -1;
    const double h1 = a.heading + turn * theta;
    const PlanarPose b{a.x + turn * radius * (std::sin(h1) - std::sin(a.heading)),
                       a.y + turn * radius * (std::cos(a.heading) - std::cos(h1)), h1};
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const DubinsPath2D path = shortestDubinsPath(a, b, radius);
    ASSERT_NEAR(path.length, radius * theta, 1e-9 * radius);
    // The same arc followed by a straight run, and a straight run followed by the arc.
    const double run = 5.0 * sweep(rng);
    const PlanarPose after_run{b.x + run * std::cos(h1), b.y + run * std::sin(h1), h1};
    ASSERT_NEAR(shortestDubinsPath(a, after_run, radius).length, radius * theta + run,
                1e-9 * radius);
    const PlanarPose before_run{a.x - run * std::cos(a.heading), a.y - run * std::sin(a.heading),
                                a.heading};
    ASSERT_NEAR(shortestDubinsPath(before_run, b, radius).length, radius * theta + run,
                1e-9 * radius);
    // Words tie here (LSL = L·0·0 = RSL with R = 0 and S = 0): check pieces, not the word.
    for (int i = 0; i < 3; ++i) {
      if (dubinsPieceTurn(path.word, i) != turn) {
        EXPECT_LE(path.normalized[static_cast<std::size_t>(i)], 1e-9) << "piece " << i;
      }
    }
  }
}

TEST(DubinsGeometry, StraightAheadIsOneLine) {
  const Result result = solveWith(
      planarProblem({1, 2, 0.3}, {1 + 5 * std::cos(0.3), 2 + 5 * std::sin(0.3), 0.3}, 2.0));
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.path.segments.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<LineSegment>(result.path.segments[0]));
  EXPECT_NEAR(pathLength(result.path), 5.0, 1e-12);
}

// The documented tie rule (dubins_geometry.hpp): among words of exactly equal length the first in
// DubinsWord order wins. Straight ahead by d = 1.5 ρ (a 3-4-5 triangle, so every formula is
// exact: the cross words' inner tangent has p = √(d² + 4 − 4) = 1.5 bit for bit), LSL, RSR, LSR
// and RSL are all the one line of length 1.5 ρ; the answer is LSL, not a mirror or a cross word;
// in 3D (low altitude) too.
TEST(DubinsGeometry, AnExactTieKeepsTheFirstWord) {
  const DubinsPath2D path = shortestDubinsPath({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 2.0);
  for (DubinsWord word : {DubinsWord::kLSL, DubinsWord::kRSR, DubinsWord::kLSR, DubinsWord::kRSL}) {
    const auto& candidate = path.candidates[static_cast<std::size_t>(word)];
    ASSERT_TRUE(candidate.feasible) << dubinsWordName(word);
    ASSERT_EQ(candidate.length, 3.0) << dubinsWordName(word) << ": the case must be an exact tie";
  }
  EXPECT_EQ(path.word, DubinsWord::kLSL);
  EXPECT_EQ(path.length, 3.0);

  const Result planar = solveWith(planarProblem({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 2.0));
  ASSERT_TRUE(planar.ok()) << planar.message;
  const DiagnosticValue* word = planar.diagnostics.find("word");
  ASSERT_NE(word, nullptr);
  EXPECT_EQ(std::get<std::string>(*word), "LSL");

  Problem climb = planarProblem({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 2.0);
  climb.dim = 3;
  climb.start.position = point({0.0, 0.0, 0.0});
  climb.goal.position = point({3.0, 0.0, 0.4});
  const Result spatial = solveWith(climb);
  ASSERT_TRUE(spatial.ok()) << spatial.message;
  const DiagnosticValue* spatial_word = spatial.diagnostics.find("word");
  ASSERT_NE(spatial_word, nullptr);
  EXPECT_EQ(std::get<std::string>(*spatial_word), "LSL");
}

TEST(DubinsGeometry, MatchesOmplAndEveryCandidateReachesTheGoal) {
  std::mt19937_64 rng(20250703);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> log_radius(std::log(0.2), std::log(5.0));
  int words_seen[kDubinsWordCount] = {};
  for (int trial = 0; trial < 3000; ++trial) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    // A quarter of the pairs close together, where the CCC words win.
    const double spread = trial % 4 == 0 ? 0.2 : 1.0;
    const PlanarPose b{a.x + spread * coordinate(rng), a.y + spread * coordinate(rng),
                       heading(rng)};
    const double radius = std::exp(log_radius(rng));
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": (" << a.x << ", " << a.y << ", " << a.heading
                 << ") -> (" << b.x << ", " << b.y << ", " << b.heading << "), radius " << radius);

    const DubinsPath2D path = shortestDubinsPath(a, b, radius);
    const double expected = omplDubinsLength(a, b, radius);
    ASSERT_NEAR(path.length, expected, 1e-9 * std::max(expected, radius));
    ++words_seen[static_cast<int>(path.word)];

    const double scale = 1.0 + std::abs(a.x) + std::abs(a.y) + std::abs(b.x) + std::abs(b.y);
    double shortest = std::numeric_limits<double>::infinity();
    for (const DubinsCandidate& candidate : path.candidates) {
      if (!candidate.feasible) continue;
      SCOPED_TRACE(dubinsWordName(candidate.word));
      const PlanarPose end = flyCandidate(a, candidate, radius);
      EXPECT_LE(std::hypot(end.x - b.x, end.y - b.y), 1e-9 * scale);
      EXPECT_LE(headingGap(end.heading, b.heading), 1e-9);
      for (int i = 0; i < 3; ++i) {
        const double piece = candidate.normalized[static_cast<std::size_t>(i)];
        EXPECT_GE(piece, 0.0);
        // Arcs turn at most a full circle; a straight piece is any length (in units of ρ).
        if (dubinsPieceTurn(candidate.word, i) != 0) {
          EXPECT_LE(piece, 2.0 * kPi);
        }
      }
      shortest = std::min(shortest, candidate.length);
    }
    EXPECT_EQ(path.length, shortest);
  }
  for (int w = 0; w < kDubinsWordCount; ++w) {
    EXPECT_GT(words_seen[w], 0) << dubinsWordName(static_cast<DubinsWord>(w))
                                << " never won: the random pairs do not cover it";
  }
}

// Cross tangents (LSR, RSL) exist only between circles at least 2ρ apart: circles overlapping
// by 1e−5 ρ give none (the words are infeasible), not a path that misses the goal. Start at the
// origin heading +x (left circle centred at (0, ρ)), goal at (0, δ) heading +x (right circle at
// (0, δ − ρ)): centres 2ρ − δ apart.
TEST(DubinsGeometry, CrossTangentsNeedCirclesAtLeastTwoRadiiApart) {
  for (const double radius : {1.0, 2.5}) {
    for (const double overlap : {1e-5, 1e-4}) {
      const PlanarPose a{0.0, 0.0, 0.0};
      const PlanarPose b{0.0, overlap * radius, 0.0};
      const DubinsPath2D path = shortestDubinsPath(a, b, radius);
      SCOPED_TRACE(::testing::Message() << "radius " << radius << ", overlap " << overlap);
      EXPECT_FALSE(path.candidates[static_cast<int>(DubinsWord::kLSR)].feasible);
      for (const DubinsCandidate& candidate : path.candidates) {
        if (!candidate.feasible) continue;
        const PlanarPose end = flyCandidate(a, candidate, radius);
        EXPECT_LE(std::hypot(end.x - b.x, end.y - b.y), 1e-9 * (1.0 + radius))
            << dubinsWordName(candidate.word);
        EXPECT_LE(headingGap(end.heading, b.heading), 1e-9) << dubinsWordName(candidate.word);
      }
    }
  }
}

TEST(DubinsSolver, PathChainsAndMeetsThePoses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int trial = 0; trial < 1000; ++trial) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    const double spread = trial % 3 == 0 ? 0.1 : 1.0;
    const PlanarPose b{a.x + spread * coordinate(rng), a.y + spread * coordinate(rng),
                       heading(rng)};
    const double radius = 0.5 + trial % 5;
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const Problem problem = planarProblem(a, b, radius);
    const Result result = solveWith(problem);
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_EQ(result.path.dim, 2);
    const double scale = 1.0 + problem.start.position.norm() + problem.goal.position.norm();
    expectWellFormed(result.path, radius, scale);
    EXPECT_LE((pathStartPoint(result.path) - problem.start.position).norm(), 1e-9 * scale);
    EXPECT_LE((pathEndPoint(result.path) - problem.goal.position).norm(), 1e-9 * scale);
    EXPECT_LE(angleBetween(pathStartTangent(result.path),
                           point({std::cos(a.heading), std::sin(a.heading)})),
              1e-9);
    EXPECT_LE(angleBetween(pathEndTangent(result.path),
                           point({std::cos(b.heading), std::sin(b.heading)})),
              1e-9);

    const double expected = omplDubinsLength(a, b, radius);
    EXPECT_NEAR(pathLength(result.path), expected, 1e-9 * std::max(expected, radius));
    EXPECT_NEAR(diagnosticNumber(result, "length"), expected, 1e-9 * std::max(expected, radius));
    EXPECT_EQ(diagnosticNumber(result, "horizontal_length"), diagnosticNumber(result, "length"));
    // The word's letters are the segment kinds, in order, with zero-length pieces left out.
    const std::string word = diagnosticText(result, "word");
    ASSERT_EQ(word.size(), 3u);
    std::string kinds;
    double sum = 0.0;
    const std::string lengths = diagnosticText(result, "segment_lengths");
    std::size_t from = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t comma = lengths.find(',', from);
      const double piece = std::stod(lengths.substr(from, comma - from));
      from = comma + 1;
      sum += piece;
      if (piece > 1e-12 * radius) kinds += word[static_cast<std::size_t>(i)];
    }
    EXPECT_NEAR(sum, expected, 1e-9 * std::max(expected, radius));
    std::string segment_kinds;
    for (const auto& segment : result.path.segments) {
      if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
        segment_kinds += arc->sweep > 0.0 ? 'L' : 'R';
      } else {
        segment_kinds += 'S';
      }
    }
    if (!kinds.empty()) {
      EXPECT_EQ(segment_kinds, kinds);
    }
  }
}

TEST(DubinsSolver, RadiusComesFromTheScenarioAndCanBeOverridden) {
  const PlanarPose a{0, 0, 0};
  const PlanarPose b{3, 1, 2.0};
  Problem problem = planarProblem(a, b, 2.5);
  const auto settings = dubinsSolver().scenarioSettings(problem);
  ASSERT_EQ(settings.size(), 1u);
  EXPECT_EQ(std::get<double>(settings.front().at("radius")), 2.5);
  const Result by_scenario = solveWith(problem);
  ASSERT_TRUE(by_scenario.ok()) << by_scenario.message;
  EXPECT_NEAR(pathLength(by_scenario.path), omplDubinsLength(a, b, 2.5), 1e-9);
  const Result overridden = solveWith(problem, {{"radius", 0.75}});
  ASSERT_TRUE(overridden.ok()) << overridden.message;
  EXPECT_NEAR(pathLength(overridden.path), omplDubinsLength(a, b, 0.75), 1e-9);
}

TEST(DubinsSolver, TurnOnTheSpotIsALoopNotAnError) {
  // Same position, opposite heading: a valid (non-empty) Dubins path.
  const PlanarPose a{1, 1, 0};
  const PlanarPose b{1, 1, kPi};
  Problem problem = planarProblem(a, b, 1.0);
  // A problem with coincident positions must give its end speeds (validateProblem: the default,
  // the chord length, would be 0); Dubins does not use them.
  problem.start.speed = problem.goal.speed = 1.0;
  const Result result = solveWith(problem);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_NEAR(pathLength(result.path), omplDubinsLength(a, b, 1.0), 1e-9);
  expectWellFormed(result.path, 1.0, 2.0);
}

TEST(DubinsSolver, BadRadiusAndClimbAreRefusedByTheParameterRanges) {
  // The ranges are the one check (a ParamValues comes only from resolveParams).
  const Solver& solver = dubinsSolver();
  for (double radius : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(radius);
    const auto params = resolveParams(solver.parameters(), {{"radius", radius}});
    ASSERT_FALSE(params.ok());
    EXPECT_NE(params.error().find("parameter 'radius'"), std::string::npos) << params.error();
  }
  EXPECT_TRUE(resolveParams(solver.parameters(), {{"radius", 1e-300}}).ok());
  for (double climb : {0.0, 90.0}) {
    const auto params = resolveParams(solver.parameters(), {{"max_climb_deg", climb}});
    ASSERT_FALSE(params.ok());
    EXPECT_NE(params.error().find("must be in (0, 90)"), std::string::npos) << params.error();
  }
}

TEST(DubinsSolver, CoincidentPosesAreInvalidInput) {
  Problem problem = planarProblem({2, 3, 0.5}, {2, 3, 0.5}, 1.0);
  problem.start.speed = problem.goal.speed = 1.0;  // past validateProblem, to Dubins' own rule
  const Result result = solveWith(problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("start and goal coincide"), std::string::npos) << result.message;
}

TEST(DubinsSolver, NonFinitePoseIsInvalidInput) {
  const Result result =
      solveWith(planarProblem({0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 1, 0}, 1.0));
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("goal"), std::string::npos) << result.message;
}

Problem spatialProblem(const PlanarPose& a, double z0, const PlanarPose& b, double z1,
                       double radius) {
  Problem problem = planarProblem(a, b, radius);
  problem.dim = 3;
  problem.start.position = point({a.x, a.y, z0});
  problem.goal.position = point({b.x, b.y, z1});
  return problem;
}

TEST(DubinsAirplane, LowAltitudeLengthAndConstantClimb) {
  const PlanarPose a{0, 0, 0.2};
  const PlanarPose b{8, 5, 2.5};
  const double radius = 1.5;
  const double horizontal = omplDubinsLength(a, b, radius);
  const double dz = 0.8 * horizontal * std::tan(15.0 / kDeg);  // inside the 15° bound
  Problem problem = spatialProblem(a, 2.0, b, 2.0 + dz, radius);
  const double climb_deg = std::atan2(dz, horizontal) * kDeg;

  // Level end poses cannot be met at a constant climb angle: end_pitch=match refuses; the 3D
  // scenario setting, end_pitch=path, accepts the climb angle as the end pitch and says so.
  const Result strict = solveWith(problem, {{"end_pitch", std::string("match")}});
  EXPECT_EQ(strict.status, SolveStatus::kUnsupported);
  EXPECT_NE(strict.message.find("pitch"), std::string::npos) << strict.message;

  const Result accepted = solveWith(problem);
  ASSERT_TRUE(accepted.ok()) << accepted.message;
  EXPECT_NEAR(diagnosticNumber(accepted, "start_pitch_error_deg"), climb_deg, 1e-9);
  EXPECT_NE(accepted.message.find("end pitch is the climb angle"), std::string::npos)
      << accepted.message;

  // With the climb angle as the end pitch, end_pitch=match solves and meets the poses.
  problem.start.pitch_deg = climb_deg;
  problem.goal.pitch_deg = climb_deg;
  const Result result = solveWith(problem, {{"end_pitch", std::string("match")}});
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(result.path.dim, 3);
  const double expected = std::hypot(horizontal, dz);
  EXPECT_NEAR(pathLength(result.path), expected, 1e-9 * expected);
  EXPECT_NEAR(diagnosticNumber(result, "length"), expected, 1e-9 * expected);
  EXPECT_NEAR(diagnosticNumber(result, "horizontal_length"), horizontal, 1e-9 * horizontal);
  const double scale = 1.0 + problem.goal.position.norm();
  expectWellFormed(result.path, radius, scale);
  EXPECT_LE((pathStartPoint(result.path) - problem.start.position).norm(), 1e-9 * scale);
  EXPECT_LE((pathEndPoint(result.path) - problem.goal.position).norm(), 1e-9 * scale);
  const Point u0 = headingVector(problem.start.yaw_deg, problem.start.pitch_deg, 3);
  const Point u1 = headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, 3);
  EXPECT_LE(angleBetween(pathStartTangent(result.path), u0), 1e-9);
  EXPECT_LE(angleBetween(pathEndTangent(result.path), u1), 1e-9);
  // Every piece climbs at the same angle: tangent pitch = atan(Δz / L_h) at several points.
  for (const auto& segment : result.path.segments) {
    for (double s : {0.0, 0.3, 1.0}) {
      const Point u = segmentUnitTangent(segment, s);
      EXPECT_NEAR(std::asin(u(2)) * kDeg, climb_deg, 1e-9);
    }
  }
}

TEST(DubinsAirplane, ClimbBeyondTheLowAltitudeBoundFliesAtTheBound) {
  const PlanarPose a{0, 0, 0};
  const PlanarPose b{6, 2, 1.0};
  const double horizontal = omplDubinsLength(a, b, 1.0);
  const double limit = horizontal * std::tan(15.0 / kDeg);
  const Problem high = spatialProblem(a, 0.0, b, 1.01 * limit, 1.0);
  // Medium altitude: an intermediate arc lengthens the path until the climb fits at 15°.
  const Result result = solveWith(high);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(diagnosticText(result, "altitude_case"), "medium");
  EXPECT_NEAR(diagnosticNumber(result, "climb_angle_deg"), 15.0, 1e-9);
  const double shortest = 1.01 * limit / std::sin(15.0 / kDeg);
  EXPECT_NEAR(pathLength(result.path), shortest, 1e-9 * shortest);
  // A steeper bound makes the same climb a low-altitude one.
  const Result steeper = solveWith(high, {{"max_climb_deg", 30.0}});
  ASSERT_TRUE(steeper.ok()) << steeper.message;
  EXPECT_EQ(diagnosticText(steeper, "altitude_case"), "low");
  EXPECT_NEAR(pathLength(steeper.path), std::hypot(horizontal, 1.01 * limit), 1e-9);
  // And the scenario's bound is the default.
  Problem scenario_bound = high;
  scenario_bound.max_climb_deg = 30.0;
  EXPECT_EQ(diagnosticText(solveWith(scenario_bound), "altitude_case"), "low");
}

TEST(DubinsAirplane, VerticalClimbIsAHelixAndCoincidentPosesFailClearly) {
  // Same xy and yaw: L_h = 0, so the climb of 3 m is flown in helix turns (3 / tan 15° = 11.2 m
  // of horizontal path: one turn of radius 11.2 / 2π); no climb at all is "coincide".
  Problem vertical = spatialProblem({1, 1, 0.5}, 0.0, {1, 1, 0.5}, 3.0, 1.0);
  vertical.goal.pitch_deg = 20.0;
  const Result climb = solveWith(vertical);
  ASSERT_TRUE(climb.ok()) << climb.message;
  EXPECT_EQ(diagnosticText(climb, "altitude_case"), "high");
  EXPECT_NEAR(pathLength(climb.path), 3.0 / std::sin(15.0 / kDeg), 1e-9);
  EXPECT_NEAR(diagnosticNumber(climb, "helix_radius"), 3.0 / std::tan(15.0 / kDeg) / (2 * kPi),
              1e-12);
  Problem same = spatialProblem({1, 1, 0.5}, 2.0, {1, 1, 0.5}, 2.0, 1.0);
  same.goal.pitch_deg = 20.0;
  const Result coincide = solveWith(same);
  EXPECT_EQ(coincide.status, SolveStatus::kInvalidInput);
  EXPECT_NE(coincide.message.find("coincide"), std::string::npos) << coincide.message;
}

TEST(DubinsAirplane, LevelFlightIsThePlanarPathIn3D) {
  const PlanarPose a{1, -2, 0.7};
  const PlanarPose b{-3, 4, -2.0};
  const Result result = solveWith(spatialProblem(a, 5.0, b, 5.0, 2.0));
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_NEAR(pathLength(result.path), omplDubinsLength(a, b, 2.0), 1e-9);
  for (const auto& segment : result.path.segments) {
    EXPECT_NEAR(segmentPoint(segment, 0.5)(2), 5.0, 1e-12);
  }
}

// The solver's word search (bounds, words solved in ascending order of bound, early stop) must
// choose exactly what the six-word comparison chooses: same word, pieces and length, bit for
// bit, ties included. Random pairs, a share of them close together (CCC words), and the
// degenerate families where the bounds are tight or words tie: coincident positions, equal or
// opposite headings, goals on a start circle or straight ahead, circles tangent (d = 2, 4).
TEST(DubinsGeometry, ShortestWordIsTheSixWordChoiceBitForBit) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> log_radius(std::log(0.05), std::log(20.0));
  std::uniform_int_distribution<int> family(0, 9);
  const double quarter[] = {0.0, kPi / 2, kPi, -kPi / 2, 2 * kPi, -kPi};
  int checked = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    PlanarPose b{coordinate(rng), coordinate(rng), heading(rng)};
    double radius = std::exp(log_radius(rng));
    switch (family(rng)) {
      case 0:  // close together
        b.x = a.x + 0.1 * (b.x - a.x);
        b.y = a.y + 0.1 * (b.y - a.y);
        break;
      case 1:  // coincident positions
        b.x = a.x;
        b.y = a.y;
        break;
      case 2:  // equal or opposite headings, axis-aligned
        a.heading = quarter[trial % 6];
        b.heading = quarter[(trial / 6) % 6];
        b.x = std::round(b.x);
        b.y = std::round(a.y);
        a.x = std::round(a.x);
        radius = 1.0;
        break;
      case 3: {  // the goal at distance 2ρ or 4ρ (tangent circles)
        const double angle = heading(rng);
        const double d = (trial % 2 == 0 ? 2.0 : 4.0) * radius;
        b.x = a.x + d * std::cos(angle);
        b.y = a.y + d * std::sin(angle);
        break;
      }
      case 4:  // straight ahead
        b.heading = a.heading;
        b.x = a.x + 3.0 * radius * std::cos(a.heading);
        b.y = a.y + 3.0 * radius * std::sin(a.heading);
        break;
      default:
        break;
    }
    const DubinsPath2D full = shortestDubinsPath(a, b, radius);
    const DubinsShortest fast = shortestDubinsWord(a, b, radius);
    ASSERT_EQ(fast.word, full.word) << "trial " << trial;
    ASSERT_EQ(fast.length, full.length) << "trial " << trial;
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(fast.normalized[static_cast<std::size_t>(i)],
                full.normalized[static_cast<std::size_t>(i)])
          << "trial " << trial;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}

// Our lengths equal OMPL's DubinsStateSpace::dubins (ρ·(t + p + q) of its shortest word) to 1e−12
// relative on random pairs (ties between words may give different words: the lengths agree).
TEST(DubinsGeometry, LengthsEqualOmplTo1e12) {
  std::mt19937_64 rng(1014);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::uniform_real_distribution<double> log_radius(std::log(0.2), std::log(5.0));
  ompl::base::DubinsStateSpace space(1.0);
  ompl::base::State* sa = space.allocState();
  ompl::base::State* sb = space.allocState();
  double worst = 0.0;
  for (int trial = 0; trial < 100000; ++trial) {
    const PlanarPose a{coordinate(rng), coordinate(rng), heading(rng)};
    const double spread = trial % 4 == 0 ? 0.2 : 1.0;
    const PlanarPose b{a.x + spread * coordinate(rng), a.y + spread * coordinate(rng),
                       heading(rng)};
    const double radius = std::exp(log_radius(rng));
    // OMPL normalizes by its ρ; scale the poses instead of building a space per radius.
    sa->as<ompl::base::SE2StateSpace::StateType>()->setXY(a.x / radius, a.y / radius);
    sa->as<ompl::base::SE2StateSpace::StateType>()->setYaw(a.heading);
    sb->as<ompl::base::SE2StateSpace::StateType>()->setXY(b.x / radius, b.y / radius);
    sb->as<ompl::base::SE2StateSpace::StateType>()->setYaw(b.heading);
    const double ompl_length = radius * space.dubins(sa, sb).length();
    const double ours = shortestDubinsWord(a, b, radius).length;
    const double relative = std::abs(ours - ompl_length) / std::max(radius, ompl_length);
    worst = std::max(worst, relative);
    ASSERT_LE(relative, 1e-12) << "trial " << trial << ": ours " << ours << ", OMPL "
                               << ompl_length;
  }
  space.freeState(sa);
  space.freeState(sb);
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

}  // namespace
}  // namespace smoothbench
