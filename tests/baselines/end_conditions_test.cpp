// End conditions of one side only, for every registered solver (issue 25): each end speed given
// alone, both, neither, with start and goal speeds unequal and unequal first and last legs, so a
// rule that reads the wrong end (or fires only when both ends are defaulted) changes the answer.
// Every ok answer is judged by the harness (measureResult: no constraint_violation), meets the
// poses (pitch errors declared per end, unequal end pitches in 3D) and, where its end segment is a
// Bézier curve and it does not declare its end speeds free, has |P'| at each end equal to that
// end's speed: the given one, else the chord of the adjacent leg (computed here). Each setting the
// solver can run with is tried: its scenario setting and every other choice of each choice
// parameter (ph-quintic mode=hermite, composite joining=sequential, ...). Also: obstacle splitting
// with exactly one end speed given (the defaulted end follows the split polyline, so the answer
// declares its end speeds free, while the given end is still met exactly), coincident ends need
// both speeds (each missing one named), the default speed at a waypoint is the mean of its legs
// on both sides in both joinings, and ompl-smoothing's end stubs follow their own legs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "bench/measure/constraint_check.hpp"
#include "bench/run/measure_result.hpp"
#include "solvers/composite_solver.hpp"
#include "support/conformance_checks.hpp"
#include "support/conformance_registry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::conformanceRegistry;
using testing::point;
using testing::withoutTimeLimit;

constexpr double kStartSpeed = 9.0;  // both differ from every chord below and from each other
constexpr double kGoalSpeed = 3.5;

enum class Given { kNeither, kStartOnly, kGoalOnly, kBoth };
const Given kAllCases[] = {Given::kNeither, Given::kStartOnly, Given::kGoalOnly, Given::kBoth};

const char* caseName(Given given) {
  switch (given) {
    case Given::kNeither:
      return "neither speed given";
    case Given::kStartOnly:
      return "start speed only";
    case Given::kGoalOnly:
      return "goal speed only";
    case Given::kBoth:
      return "both speeds given";
  }
  return "?";
}

void giveSpeeds(Problem& problem, Given given) {
  if (given == Given::kStartOnly || given == Given::kBoth) problem.start.speed = kStartSpeed;
  if (given == Given::kGoalOnly || given == Given::kBoth) problem.goal.speed = kGoalSpeed;
}

// One curve, 2D or 3D; in 3D the end pitches differ (a solver that reads one end's pitch for the
// other misses the pose or declares the wrong pitch error).
Problem singleCurve(int dim, Given given) {
  Problem problem;
  problem.name = std::string(dim == 2 ? "planar" : "spatial") + ", " + caseName(given);
  problem.dim = dim;
  problem.degree = 6;
  problem.start.position = dim == 2 ? point(0.0, 0.0) : point(0.0, 0.0, 0.0);
  problem.start.yaw_deg = 0.0;
  problem.goal.position = dim == 2 ? point(5.0, 3.0) : point(5.0, 3.0, 0.6);
  problem.goal.yaw_deg = 60.0;
  if (dim == 3) {
    problem.start.pitch_deg = 2.0;
    problem.goal.pitch_deg = 9.0;
  }
  problem.turning_radius = 0.5;
  giveSpeeds(problem, given);
  return problem;
}

// Two free-heading waypoints, the first leg (1.70 m) much shorter than the last (2.92 m).
Problem chain(int dim, Given given) {
  Problem problem = singleCurve(dim, given);
  problem.name = std::string(dim == 2 ? "planar chain" : "spatial chain") + ", " + caseName(given);
  problem.degree = 7;
  Waypoint a, b;
  a.position = dim == 2 ? point(1.5, 0.8) : point(1.5, 0.8, 0.1);
  b.position = dim == 2 ? point(6.0, 1.0) : point(6.0, 1.0, 0.5);
  problem.waypoints = {a, b};
  problem.goal.position = dim == 2 ? point(7.5, 3.5) : point(7.5, 3.5, 0.9);
  return problem;
}

// The speed the pose asks for, computed here: the given one, else the adjacent leg's chord.
double wantedStartSpeed(const Problem& problem) {
  const Point& next =
      problem.waypoints.empty() ? problem.goal.position : problem.waypoints.front().position;
  return problem.start.speed.value_or((next - problem.start.position).norm());
}
double wantedGoalSpeed(const Problem& problem) {
  const Point& before =
      problem.waypoints.empty() ? problem.start.position : problem.waypoints.back().position;
  return problem.goal.speed.value_or((problem.goal.position - before).norm());
}

const BezierCurve* bezierOf(const Segment& segment) {
  const auto* bezier = std::get_if<BezierSegment>(&segment);
  return bezier ? &bezier->curve : nullptr;
}

// The other settings a solver is tried with: each other choice of each of its choice parameters
// on top of its scenario setting; not the optimizers' `algorithm` choices (the same constraints,
// another search; their effect is shown in parameter_effects_test.cpp).
std::vector<ParamSettings> otherChoices(const Solver& solver, const Problem& problem) {
  std::vector<ParamSettings> out;
  const auto scenario = solver.scenarioSettings(problem);
  const ParamSettings base = scenario.empty() ? ParamSettings{} : scenario.front();
  for (const ParamSpec& spec : solver.parameters()) {
    if (spec.type != ParamType::kChoice || spec.name == "algorithm") continue;
    for (const std::string& choice : spec.choices) {
      const auto it = base.find(spec.name);
      const std::string current =
          it != base.end() && std::holds_alternative<std::string>(it->second)
              ? std::get<std::string>(it->second)
              : spec.default_choice;
      if (choice == current) continue;
      ParamSettings setting = base;
      setting[spec.name] = choice;
      out.push_back(setting);
    }
  }
  return out;
}

std::string settingText(const ParamSettings& setting) {
  std::string text;
  for (const auto& [name, value] : setting) {
    if (!text.empty()) text += ";";
    text += name + "=";
    text += std::holds_alternative<std::string>(value) ? std::get<std::string>(value)
                                                       : formatNumber(std::get<double>(value));
  }
  return text.empty() ? "(defaults)" : text;
}

// Solves `problem` with `setting` and checks the answer if it is ok; returns the result.
Result solveAndCheck(const Solver& solver, const Problem& problem, const ParamSettings& setting) {
  auto params = resolveParams(solver.parameters(), withoutTimeLimit(solver, setting));
  EXPECT_TRUE(params.ok()) << params.error();
  if (!params.ok()) return Result::failure(SolveStatus::kInvalidInput, params.error());
  Result result = solver.solve(problem, *params);
  if (!result.ok()) return result;
  testing::expectPosesMetAndFiniteMetrics(problem, result);
  const ResultRow row = measureResult(problem, solver.capabilities(), result,
                                      identityRow(solver, problem, settingText(setting), ""));
  if (row.status == "constraint_violation") {
    // ompl-smoothing shortcuts the polyline's vertices by design (its header): waypoints that
    // are no joins are its one accepted miss; anything else, and every other solver's, is not.
    const auto violations =
        constraintViolations(result.path, problem,
                             {solver.capabilities().explicit_control_points,
                              result.summary.free_end_pitch, result.summary.free_end_speed});
    for (const std::string& violation : violations) {
      const bool shortcut = solver.name() == "ompl-smoothing" &&
                            violation.find("is not a join of the path") != std::string::npos;
      EXPECT_TRUE(shortcut) << violation;
    }
  }
  if (result.summary.free_end_speed) return result;
  if (const BezierCurve* first = bezierOf(result.path.segments.front())) {
    const double wanted = wantedStartSpeed(problem);
    EXPECT_NEAR(first->startDerivative(1).norm(), wanted, 1e-9 * wanted) << "|P'| at the start";
  }
  if (const BezierCurve* last = bezierOf(result.path.segments.back())) {
    const double wanted = wantedGoalSpeed(problem);
    EXPECT_NEAR(last->endDerivative(1).norm(), wanted, 1e-9 * wanted) << "|P'| at the goal";
  }
  return result;
}

// Settings that may leave these easy problems unsolved, with the reason. Everything else that
// the solver's capabilities admit must be ok.
bool mayFail(std::string_view solver, const ParamSettings& setting, const Result& result) {
  const auto choice = [&](const char* name) {
    const auto it = setting.find(name);
    return it != setting.end() && std::holds_alternative<std::string>(it->second)
               ? std::get<std::string>(it->second)
               : std::string();
  };
  // The Dubins airplane flies one climb angle: with the end pitches unequal, end_pitch=match
  // cannot meet them (the 3D scenario setting is end_pitch=path).
  if (solver == "dubins" && choice("end_pitch") == "match") {
    return result.status == SolveStatus::kUnsupported;
  }
  // ∫κ² ds may have no minimizer over the family (reports/README.md, findings): not_converged is
  // its word.
  if (solver == "exact-bending") return result.status == SolveStatus::kNotConverged;
  return false;
}

class EndConditions : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return *conformanceRegistry().find(GetParam()); }
};

ParamSettings scenarioSetting(const Solver& solver, const Problem& problem) {
  const auto settings = solver.scenarioSettings(problem);
  return settings.empty() ? ParamSettings{} : settings.front();
}

TEST_P(EndConditions, EachEndSpeedAloneBothAndNeitherOnOneCurve) {
  const SolverCapabilities can = solver().capabilities();
  for (int dim : {2, 3}) {
    if (!(dim == 2 ? can.planar : can.spatial)) continue;
    for (Given given : kAllCases) {
      const Problem problem = singleCurve(dim, given);
      const ParamSettings setting = scenarioSetting(solver(), problem);
      SCOPED_TRACE(problem.name + ", " + settingText(setting));
      const Result result = solveAndCheck(solver(), problem, setting);
      EXPECT_TRUE(result.ok() || mayFail(solver().name(), setting, result))
          << statusName(result.status) << ": " << result.message;
    }
  }
}

// The other modes (ph-quintic mode=hermite, composite joining, the optimizers' init, ...) on the
// two one-sided cases, where reading the wrong end shows.
TEST_P(EndConditions, EveryOtherChoiceWithOneEndSpeedGiven) {
  const SolverCapabilities can = solver().capabilities();
  const int dim = can.planar ? 2 : 3;
  for (Given given : {Given::kStartOnly, Given::kGoalOnly}) {
    const Problem problem = singleCurve(dim, given);
    for (const ParamSettings& setting : otherChoices(solver(), problem)) {
      SCOPED_TRACE(problem.name + ", " + settingText(setting));
      const Result result = solveAndCheck(solver(), problem, setting);
      EXPECT_TRUE(result.ok() || mayFail(solver().name(), setting, result))
          << statusName(result.status) << ": " << result.message;
    }
  }
}

TEST_P(EndConditions, EachEndSpeedAloneBothAndNeitherThroughWaypoints) {
  const SolverCapabilities can = solver().capabilities();
  if (!can.waypoints) GTEST_SKIP() << "no waypoints";
  for (int dim : {2, 3}) {
    if (!(dim == 2 ? can.planar : can.spatial)) continue;
    for (Given given : kAllCases) {
      const Problem problem = chain(dim, given);
      const ParamSettings setting = scenarioSetting(solver(), problem);
      SCOPED_TRACE(problem.name + ", " + settingText(setting));
      const Result result = solveAndCheck(solver(), problem, setting);
      EXPECT_TRUE(result.ok() || mayFail(solver().name(), setting, result))
          << statusName(result.status) << ": " << result.message;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EverySolver, EndConditions,
                         ::testing::ValuesIn(testing::conformanceSolverNames()),
                         testing::solverTestName);

// ph-quintic's hermite mode takes both scenario speeds as they are (the closed form has no other
// freedom): unequal end speeds, each given alone and both, reach |P'| at their own end.
TEST(PhQuinticHermite, UnequalEndSpeedsReachTheirOwnEnds) {
  const Solver& solver = *conformanceRegistry().find("ph-quintic");
  for (int dim : {2, 3}) {
    for (Given given : kAllCases) {
      const Problem problem = singleCurve(dim, given);
      SCOPED_TRACE(problem.name);
      const Result result = solveAndCheck(solver, problem, {{"mode", std::string("hermite")}});
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_FALSE(result.summary.free_end_speed);
      const BezierCurve* curve = bezierOf(result.path.segments.front());
      ASSERT_NE(curve, nullptr);
      EXPECT_NEAR(curve->startDerivative(1).norm(), wantedStartSpeed(problem), 1e-9 * kStartSpeed);
      EXPECT_NEAR(curve->endDerivative(1).norm(), wantedGoalSpeed(problem), 1e-9 * kStartSpeed);
    }
  }
}

// The obstacle sits on the straight start-goal line, so the plain path meets it and one split is
// needed; the start heading points at the goal.
Problem obstacleScene(Given given) {
  Problem problem;
  problem.name = std::string("split, ") + caseName(given);
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(0.0, 0.0);
  problem.goal.position = point(10.0, 0.0);
  problem.start.yaw_deg = 0.0;
  problem.goal.yaw_deg = 0.0;
  problem.obstacles = {Obstacle{point(5.0, 0.3), 1.0}};
  giveSpeeds(problem, given);
  return problem;
}

std::int64_t splitsOf(const Result& result) {
  const DiagnosticValue* value = result.diagnostics.find("splits");
  return value && std::holds_alternative<std::int64_t>(*value) ? std::get<std::int64_t>(*value)
                                                               : -1;
}

// After a split the default end speed (the adjacent chord) is the chord of the split polyline's
// first or last leg, no longer |goal − start|: whenever either end is defaulted the answer
// declares its end speeds free (the harness then does not compare them with the unsplit chord),
// and a given end speed is still met exactly.
TEST(ObstacleSplitting, EitherDefaultedEndSpeedFreesTheEndSpeedsAndAGivenOneIsStillMet) {
  const auto solver = makeCompositeSolver();
  for (Given given : kAllCases) {
    const Problem problem = obstacleScene(given);
    SCOPED_TRACE(problem.name);
    const ParamSettings setting{{"w1", 0.1}, {"w2", 0.9}};
    const Result result = solveAndCheck(*solver, problem, setting);
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_GE(splitsOf(result), 1) << "the scene must need a split";
    EXPECT_EQ(result.summary.free_end_speed, given != Given::kBoth);
    const BezierCurve* first = bezierOf(result.path.segments.front());
    const BezierCurve* last = bezierOf(result.path.segments.back());
    ASSERT_TRUE(first && last);
    if (problem.start.speed) {
      EXPECT_NEAR(first->startDerivative(1).norm(), kStartSpeed, 1e-9 * kStartSpeed);
    }
    if (problem.goal.speed) {
      EXPECT_NEAR(last->endDerivative(1).norm(), kGoalSpeed, 1e-9 * kGoalSpeed);
    }
    const ResultRow row = measureResult(problem, solver->capabilities(), result,
                                        identityRow(*solver, problem, "", ""));
    EXPECT_EQ(row.status, "ok") << row.message;
  }
}

// Every solver that takes obstacles, on the same scene with each end speed alone: an ok answer is
// never a constraint_violation and meets its end speeds (solveAndCheck).
TEST(ObstacleSplitting, EverySolverWithObstaclesJudgedOkWithEachEndSpeedAlone) {
  int solvers = 0;
  for (const auto& name : testing::conformanceSolverNames()) {
    const Solver& solver = *conformanceRegistry().find(name);
    if (!solver.capabilities().obstacles) continue;
    ++solvers;
    for (Given given : kAllCases) {
      const Problem problem = obstacleScene(given);
      const auto settings = solver.scenarioSettings(problem);
      const ParamSettings setting = settings.empty() ? ParamSettings{} : settings.front();
      SCOPED_TRACE(name + ": " + problem.name);
      const Result result = solveAndCheck(solver, problem, setting);
      // ompl-smoothing keeps only valid changes of the start-goal polyline, which crosses the
      // obstacle here: its word is collision.
      EXPECT_TRUE(result.ok() ||
                  (name == "ompl-smoothing" && result.status == SolveStatus::kCollision))
          << statusName(result.status) << ": " << result.message;
    }
  }
  EXPECT_GE(solvers, 2);  // composite (split) and ompl-smoothing
}

// Coincident start and goal: the default speed (the chord) would be 0, so both speeds are
// required; the message names the missing one, whichever end it is.
TEST(CoincidentEnds, EachMissingSpeedIsNamedAndBothGivenIsValid) {
  Problem problem;
  problem.name = "loop";
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(1.0, 2.0);
  problem.goal.position = point(1.0, 2.0);
  problem.start.yaw_deg = 0.0;
  problem.goal.yaw_deg = 180.0;
  struct Case {
    Given given;
    const char* named;  // empty: valid
  };
  for (const Case& c :
       {Case{Given::kNeither, "'start.speed'"}, Case{Given::kStartOnly, "'goal.speed'"},
        Case{Given::kGoalOnly, "'start.speed'"}, Case{Given::kBoth, ""}}) {
    Problem p = problem;
    giveSpeeds(p, c.given);
    SCOPED_TRACE(caseName(c.given));
    const Status status = validateProblem(p);
    if (*c.named == '\0') {
      EXPECT_TRUE(status.ok()) << status.error();
      const auto solver = makeCompositeSolver();
      const Result result = solveAndCheck(*solver, p, {{"w1", 0.0}, {"w2", 1.0}});
      EXPECT_TRUE(result.ok()) << result.message;
    } else {
      ASSERT_FALSE(status.ok());
      EXPECT_NE(status.error().find(std::string("field ") + c.named + " = (missing)"),
                std::string::npos)
          << status.error();
    }
  }
}

// |P'| on both sides of waypoint `index` of a chain path (segments index and index + 1).
std::pair<double, double> joinSpeeds(const Path& path, int index) {
  const BezierCurve* in = bezierOf(path.segments.at(static_cast<std::size_t>(index)));
  const BezierCurve* out = bezierOf(path.segments.at(static_cast<std::size_t>(index) + 1));
  if (!in || !out) return {-1.0, -1.0};
  return {in->endDerivative(1).norm(), out->startDerivative(1).norm()};
}

// A waypoint's default speed is the mean of its two legs (Waypoint::speed), on both sides: with a
// given heading in both joinings; with a free heading in the sequential one (which fixes every
// join). The legs around waypoint 1 are 4.52 m and 2.92 m, around waypoint 0 1.70 m and 4.52 m.
TEST(WaypointSpeed, TheDefaultIsTheMeanOfTheTwoLegsOnBothSides) {
  const auto solver = makeCompositeSolver();
  for (const char* joining : {"joint", "sequential"}) {
    for (bool headed : {true, false}) {
      if (!headed && std::string(joining) == "joint") continue;  // the joint solve picks it
      Problem problem = chain(2, Given::kNeither);
      if (headed) {
        problem.waypoints[0].heading = Heading{10.0, 0.0};
        problem.waypoints[1].heading = Heading{30.0, 0.0};
      }
      SCOPED_TRACE(std::string(joining) + (headed ? ", given headings" : ", free headings"));
      const Result result = solveAndCheck(
          *solver, problem, {{"w1", 0.1}, {"w2", 0.9}, {"joining", std::string(joining)}});
      ASSERT_TRUE(result.ok()) << result.message;
      const Point& start = problem.start.position;
      const Point& a = problem.waypoints[0].position;
      const Point& b = problem.waypoints[1].position;
      const Point& goal = problem.goal.position;
      const double means[2] = {0.5 * ((a - start).norm() + (b - a).norm()),
                               0.5 * ((b - a).norm() + (goal - b).norm())};
      for (int w = 0; w < 2; ++w) {
        const auto [in, out] = joinSpeeds(result.path, w);
        EXPECT_NEAR(in, means[w], 1e-9 * means[w]) << "waypoint " << w << " incoming";
        EXPECT_NEAR(out, means[w], 1e-9 * means[w]) << "waypoint " << w << " outgoing";
      }
    }
  }
}

// ompl-smoothing's fixed stubs: a fraction end_stub of the first leg along the start heading, of
// the last leg along the goal heading (the legs differ here, 1.70 m and 2.92 m).
TEST(OmplSmoothing, EachEndStubFollowsItsOwnLegAndHeading) {
  const Solver& solver = *conformanceRegistry().find("ompl-smoothing");
  for (double stub : {0.1, 0.3}) {
    Problem problem = chain(2, Given::kNeither);
    SCOPED_TRACE("end_stub " + formatNumber(stub));
    const Result result = solveAndCheck(solver, problem, {{"end_stub", stub}});
    ASSERT_TRUE(result.ok()) << result.message;
    const auto& segments = result.path.segments;
    ASSERT_GE(segments.size(), 3u);
    const auto* first = std::get_if<LineSegment>(&segments.front());
    const auto* last = std::get_if<LineSegment>(&segments.back());
    ASSERT_TRUE(first && last);
    const double first_leg = (problem.waypoints.front().position - problem.start.position).norm();
    const double last_leg = (problem.goal.position - problem.waypoints.back().position).norm();
    const Point stub_start = problem.start.position + stub * first_leg * point(1.0, 0.0);
    const double yaw = problem.goal.yaw_deg * std::numbers::pi / 180.0;
    const Point stub_goal =
        problem.goal.position - stub * last_leg * point(std::cos(yaw), std::sin(yaw));
    EXPECT_LE((first->end - stub_start).norm(), 1e-12 * first_leg);
    EXPECT_LE((last->start - stub_goal).norm(), 1e-12 * last_leg);
  }
}

}  // namespace
}  // namespace smoothbench
