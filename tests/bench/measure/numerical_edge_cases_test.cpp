// Numerical edge cases through the harness's own measuring path (Solver::solve, then
// measureResult as in `run` and `solve`), each with its stated expected behaviour. The invariant
// behind all of them: a row is either ok with finite, right numbers (κmax = +∞ is a right number
// for a curve that stops), flagged (a not-ok status and a message), or a failure with a message —
// never NaN, never a wrong number with status ok.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "bench/run/measure_result.hpp"
#include "solvers/solver_registry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

Problem planar(Point start, double start_yaw, Point goal, double goal_yaw, int degree = 6) {
  Problem problem;
  problem.name = "edge";
  problem.dim = 2;
  problem.degree = degree;
  problem.start = Pose{std::move(start), start_yaw, 0.0, std::nullopt};
  problem.goal = Pose{std::move(goal), goal_yaw, 0.0, std::nullopt};
  return problem;
}

ResultRow measured(const std::string& solver_name, const Problem& problem,
                   const ParamSettings& settings = {}) {
  const Solver& solver = testing::builtinSolver(solver_name);
  ParamSettings effective = settings;
  if (effective.empty() && !solver.scenarioSettings(problem).empty()) {
    effective = solver.scenarioSettings(problem).front();
  }
  auto params = resolveParams(solver.parameters(), testing::withoutTimeLimit(solver, effective));
  if (!params) throw std::runtime_error(params.error());
  // As `run` measures it: with the solver's capabilities (which constraints it honours).
  return measureResult(problem, solver.capabilities(), solver.solve(problem, *params),
                       identityRow(solver, problem, "", ""));
}

// The invariant: no NaN anywhere in a measured row, a message for every failure. A row whose
// path was measured (ok, inaccurate_metric, constraint_violation) keeps its metrics.
void expectNeverSilentlyWrong(const ResultRow& row) {
  if (row.status != "ok" && row.status != "inaccurate_metric" &&
      row.status != "constraint_violation") {
    EXPECT_FALSE(row.message.empty()) << row.status;
    EXPECT_FALSE(row.metrics.has_value());
    return;
  }
  ASSERT_TRUE(row.metrics.has_value());
  const PathMetrics& m = *row.metrics;
  for (const double value : {m.length, m.max_curvature, m.max_curvature_t, m.bending_energy,
                             m.total_curvature, m.max_curvature_jump, m.max_tangent_jump_deg,
                             m.max_join_gap, m.start_position_error, m.goal_position_error}) {
    EXPECT_FALSE(std::isnan(value)) << row.solver << ": a NaN metric with status " << row.status;
  }
  for (const auto& energy : {m.e1, m.e2, m.e3, m.min_speed}) {
    if (energy) {
      EXPECT_FALSE(std::isnan(*energy)) << row.solver;
    }
  }
}

const char* const kSolversToProbe[] = {"composite", "dubins", "ph-quintic", "exact-length"};

TEST(NumericalEdgeCases, CoincidentStartAndGoalMakeALoopOrAClearRefusal) {
  // Expected: with both speeds given (the rule when start = goal) the Bézier solvers make a loop;
  // Dubins makes a loop when the headings differ and refuses identical poses by name; the PH
  // Hermite construction needs a chord and refuses by name.
  Problem problem = planar(point(1, 1), 0.0, point(1, 1), 180.0);
  problem.start.speed = 3.0;
  problem.goal.speed = 3.0;
  const ResultRow ph = measured("ph-quintic", problem);
  EXPECT_EQ(ph.status, "invalid_input");
  EXPECT_NE(ph.message.find("chord length = 0"), std::string::npos) << ph.message;
  for (const char* solver : {"composite", "exact-length", "dubins"}) {
    SCOPED_TRACE(solver);
    const ResultRow row = measured(solver, problem);
    expectNeverSilentlyWrong(row);
    ASSERT_EQ(row.status, "ok") << row.message;
    EXPECT_GT(row.metrics->length, 0.1);  // out along the start heading and back
    EXPECT_LT(row.metrics->goal_position_error, 1e-12);
  }
  problem.goal.yaw_deg = 0.0;
  const ResultRow same = measured("dubins", problem);
  EXPECT_EQ(same.status, "invalid_input");
  EXPECT_NE(same.message.find("coincide"), std::string::npos) << same.message;
}

TEST(NumericalEdgeCases, GoalStraightBehindTheStartIsReached) {
  // Expected: ok for every solver, longer than the chord (the path must turn around).
  const Problem problem = planar(point(0, 0), 0.0, point(-5, 0), 0.0);
  for (const char* solver : kSolversToProbe) {
    SCOPED_TRACE(solver);
    const ResultRow row = measured(solver, problem);
    expectNeverSilentlyWrong(row);
    ASSERT_EQ(row.status, "ok") << row.message;
    EXPECT_GT(row.metrics->length, 5.0 + 1e-3);
  }
}

TEST(NumericalEdgeCases, ZeroSpeedIsRefusedTinySpeedIsMeasuredOrFlagged) {
  // Expected: speed 0 breaks the rule "a given speed is > 0" (invalid_input naming start.speed);
  // a tiny speed gives a curve that nearly stops at the start: its κmax is huge or +∞, the row is
  // ok or flagged, never NaN.
  Problem problem = planar(point(0, 0), 0.0, point(5, 3), 60.0);
  problem.start.speed = 0.0;
  for (const char* solver : kSolversToProbe) {
    const ResultRow row = measured(solver, problem);
    EXPECT_EQ(row.status, "invalid_input") << solver;
    EXPECT_NE(row.message.find("start.speed"), std::string::npos) << row.message;
  }
  problem.start.speed = 1e-12;
  const ResultRow row = measured("composite", problem);
  expectNeverSilentlyWrong(row);
  ASSERT_TRUE(row.status == "ok" || row.status == "inaccurate_metric") << row.message;
  EXPECT_GT(row.metrics->max_curvature, 1e3);
}

TEST(NumericalEdgeCases, CollinearEverythingGivesTheStraightLine) {
  // Expected: start, goal and both headings on one line: every solver returns the segment itself,
  // length 10 and κmax 0 (to rounding).
  const Problem problem = planar(point(0, 0), 0.0, point(10, 0), 0.0);
  for (const char* solver : kSolversToProbe) {
    SCOPED_TRACE(solver);
    const ResultRow row = measured(solver, problem);
    expectNeverSilentlyWrong(row);
    ASSERT_EQ(row.status, "ok") << row.message;
    EXPECT_NEAR(row.metrics->length, 10.0, 1e-9);
    EXPECT_LT(row.metrics->max_curvature, 1e-9);
  }
}

TEST(NumericalEdgeCases, MaximumDegreeSolvesAndOneAboveIsRefusedByName) {
  // Expected: degree 20 (kMaxDegree) is solved; 21 is invalid_input naming the field degree.
  Problem problem = planar(point(0, 0), 0.0, point(8, 3), 45.0, kMaxDegree);
  const ResultRow row = measured("composite", problem);
  expectNeverSilentlyWrong(row);
  EXPECT_EQ(row.status, "ok") << row.message;
  problem.degree = kMaxDegree + 1;
  const ResultRow above = measured("composite", problem);
  EXPECT_EQ(above.status, "invalid_input");
  EXPECT_NE(above.message.find("degree"), std::string::npos) << above.message;
}

TEST(NumericalEdgeCases, ScaleOfTheCoordinatesDoesNotChangeTheShape) {
  // Expected: the same problem at 1e-9 and 1e9 times the size gives the same curve scaled: length
  // × s and κmax / s, to 1e-9 relative.
  const ResultRow unit = measured("composite", planar(point(0, 0), 0.0, point(5, 3), 60.0));
  ASSERT_EQ(unit.status, "ok");
  for (const double s : {1e-9, 1e9}) {
    SCOPED_TRACE(s);
    const ResultRow row =
        measured("composite", planar(point(0, 0), 0.0, point(5 * s, 3 * s), 60.0));
    expectNeverSilentlyWrong(row);
    ASSERT_EQ(row.status, "ok") << row.message;
    EXPECT_NEAR(row.metrics->length / s, unit.metrics->length, 1e-9 * unit.metrics->length);
    EXPECT_NEAR(row.metrics->max_curvature * s, unit.metrics->max_curvature,
                1e-9 * unit.metrics->max_curvature);
  }
}

TEST(NumericalEdgeCases, WeightsTwelveOrdersApartAreSolvedStably) {
  // Expected: w = (1, 1e-12) is, to 1e-9 relative, the E1-only curve (1, 0); (1e-12, 1) the
  // E2-only curve: the tiny weight neither breaks the solve nor moves the curve visibly.
  const Problem problem = planar(point(0, 0), 0.0, point(5, 3), 60.0);
  const auto length = [&](double w1, double w2) {
    const ResultRow row = measured("composite", problem, {{"w1", w1}, {"w2", w2}});
    expectNeverSilentlyWrong(row);
    EXPECT_EQ(row.status, "ok") << row.message;
    return row.metrics ? row.metrics->length : 0.0;
  };
  EXPECT_NEAR(length(1.0, 1e-12), length(1.0, 0.0), 1e-9 * length(1.0, 0.0));
  EXPECT_NEAR(length(1e-12, 1.0), length(0.0, 1.0), 1e-9 * length(0.0, 1.0));
}

TEST(NumericalEdgeCases, DubinsWithAVanishingRadiusTendsToThePolyline) {
  // Expected: ρ = 1e-9 turns on the spot: the length is the chord plus O(ρ), κmax = 1/ρ, ok.
  const Problem problem = planar(point(0, 0), 0.0, point(10, 0), 90.0);
  const ResultRow row = measured("dubins", problem, {{"radius", 1e-9}});
  expectNeverSilentlyWrong(row);
  ASSERT_EQ(row.status, "ok") << row.message;
  EXPECT_NEAR(row.metrics->length, 10.0, 1e-7);
  EXPECT_NEAR(row.metrics->max_curvature, 1e9, 1e-3 * 1e9);
}

TEST(NumericalEdgeCases, PhQuinticWithADegenerateSquareRootIsTheLine) {
  // Expected: the planar PH Hermite construction takes a complex square root of a combination of
  // the end derivatives that vanishes for a straight configuration: ok, and the segment itself.
  const Problem problem = planar(point(0, 0), 0.0, point(4, 0), 0.0);
  for (const char* mode : {"hermite", "optimized"}) {
    const ResultRow row = measured("ph-quintic", problem, {{"mode", std::string(mode)}});
    expectNeverSilentlyWrong(row);
    ASSERT_EQ(row.status, "ok") << mode << ": " << row.message;
    EXPECT_NEAR(row.metrics->length, 4.0, 1e-9) << mode;
  }
}

TEST(NumericalEdgeCases, ACurveThatStopsHasInfiniteCurvatureNeverNaN) {
  // Expected: all control points fixed with P'(1/2) = 0 (a cusp): κmax = +∞ at t = 1/2 and
  // ∫κ² ds = +∞; the row is not a silent finite number: ok with +∞, or flagged.
  Problem problem = planar(point(0, 0), 45.0, point(1, 0), -45.0, 3);
  problem.control_points = {point(0, 0), point(1, 1), point(0, 1), point(1, 0)};
  const ResultRow row = measured("composite", problem);
  expectNeverSilentlyWrong(row);
  ASSERT_TRUE(row.metrics.has_value()) << row.status << ": " << row.message;
  EXPECT_TRUE(std::isinf(row.metrics->max_curvature)) << row.metrics->max_curvature;
  EXPECT_NEAR(row.metrics->max_curvature_t, 0.5, 1e-12);
  EXPECT_TRUE(std::isinf(row.metrics->bending_energy)) << row.metrics->bending_energy;
}

}  // namespace
}  // namespace smoothbench
