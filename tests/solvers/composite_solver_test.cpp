// The "composite" Solver: problems built in code (2D, 3D, zero end curvature, explicit control
// points), results against the exact minimizer, scenario settings and parameter errors.
#include "solvers/composite_solver.hpp"
#include "baselines/builtin_solvers.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "solvers/solver_registry.hpp"
#include "support/exact_composite.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;
using testing::relativeError;

Problem planarProblem() {
  Problem problem;
  problem.name = "test-2d";
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(0.0, 0.0);
  problem.start.yaw_deg = 0.0;
  problem.goal.position = point(10.0, 5.0);
  problem.goal.yaw_deg = 45.0;
  problem.weights = {{0.2, 0.8}};
  return problem;
}

ParamValues resolved(const Solver& solver, const ParamSettings& settings) {
  auto values = resolveParams(solver.parameters(), settings);
  EXPECT_TRUE(values.ok()) << values.error();
  return values.ok() ? *values : ParamValues();
}

const ControlPoints& bezierPoints(const Result& result) {
  EXPECT_EQ(result.path.segments.size(), 1u);
  return std::get<BezierSegment>(result.path.segments.front()).curve.controlPoints();
}

std::int64_t integerDiagnostic(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value || !std::holds_alternative<std::int64_t>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not an integer";
    return -1;
  }
  return std::get<std::int64_t>(*value);
}

/// The fixed points by the scenario semantics, written out here independently of bezierTemplate:
/// p1 = p0 + (v/n)u_s, p_{n−1} = p_n − (v/n)u_f, v the chord length; zero curvature p2, p_{n−2}.
ControlPoints expectedFixedPoints(const Problem& problem) {
  const int n = problem.degree;
  const double chord = (problem.goal.position - problem.start.position).norm();
  auto heading = [&](const Pose& pose) {
    const double yaw = pose.yaw_deg * std::numbers::pi / 180.0;
    const double pitch = pose.pitch_deg * std::numbers::pi / 180.0;
    Point u(problem.dim);
    if (problem.dim == 2) {
      u << std::cos(yaw), std::sin(yaw);
    } else {
      u << std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch);
    }
    return u;
  };
  ControlPoints points = ControlPoints::Zero(n + 1, problem.dim);
  points.row(0) = problem.start.position.transpose();
  points.row(1) = (problem.start.position + chord / n * heading(problem.start)).transpose();
  points.row(n) = problem.goal.position.transpose();
  points.row(n - 1) = (problem.goal.position - chord / n * heading(problem.goal)).transpose();
  if (problem.end_curvature_zero) {
    points.row(2) = 2.0 * points.row(1) - points.row(0);
    points.row(n - 2) = 2.0 * points.row(n - 1) - points.row(n);
  }
  return points;
}

MovableMask maskWithout(int n, std::initializer_list<int> fixed) {
  MovableMask mask = lowBits(n + 1);
  for (int f : fixed) mask &= ~(MovableMask{1} << f);
  return mask;
}

TEST(CompositeSolverTest, DeclaresItsNameAndWeightParameters) {
  const auto solver = makeCompositeSolver();
  EXPECT_EQ(solver->name(), "composite");
  EXPECT_FALSE(solver->description().empty());
  const auto& specs = solver->parameters();
  ASSERT_EQ(specs.size(), 8u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(specs[k].name, "w" + std::to_string(k + 1));
    EXPECT_EQ(specs[k].type, ParamType::kReal);
    EXPECT_EQ(specs[k].default_number, 0.0);
    EXPECT_EQ(specs[k].range.text(), "[0, 1e+06]");  // a weight may be 0
    EXPECT_NE(specs[k].description.find("E" + std::to_string(k + 1)), std::string::npos);
  }
  EXPECT_EQ(specs[4].name, "joining");
  EXPECT_EQ(specs[4].type, ParamType::kChoice);
  EXPECT_EQ(specs[4].choices, (std::vector<std::string>{"joint", "sequential"}));
  EXPECT_EQ(specs[4].default_choice, "joint");
  // Obstacle avoidance (obstacle_avoidance_test.cpp).
  EXPECT_EQ(specs[5].name, "avoid");
  EXPECT_EQ(specs[5].choices, (std::vector<std::string>{"split", "off"}));
  EXPECT_EQ(specs[5].default_choice, "split");
  EXPECT_EQ(specs[6].name, "clearance_margin");
  EXPECT_EQ(specs[6].default_number, 0.1);
  EXPECT_EQ(specs[6].range.lower, 0.0);
  EXPECT_EQ(specs[6].range.lower_end, ParamRange::End::kOpen);
  EXPECT_EQ(specs[7].name, "max_splits");
  EXPECT_EQ(specs[7].type, ParamType::kInteger);
  EXPECT_EQ(specs[7].default_number, 8.0);
  const Solver* registered = builtinSolvers().find("composite");
  ASSERT_NE(registered, nullptr);
  EXPECT_EQ(registered->name(), "composite");
}

TEST(CompositeSolverTest, SolvesAPlanarProblemToTheExactMinimizer) {
  const auto solver = makeCompositeSolver();
  const Problem problem = planarProblem();
  const Result result = solver->solve(problem, resolved(*solver, {{"w1", 0.2}, {"w2", 0.8}}));
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.path.dim, 2);
  const ControlPoints& points = bezierPoints(result);
  ASSERT_EQ(points.rows(), 7);
  ASSERT_EQ(points.cols(), 2);
  const ControlPoints fixed = expectedFixedPoints(problem);
  for (int i : {0, 1, 5, 6}) {
    EXPECT_NEAR((points.row(i) - fixed.row(i)).norm(), 0.0, 1e-12) << "fixed p" << i;
  }
  const MovableMask movable = maskWithout(6, {0, 1, 5, 6});
  EXPECT_LE(relativeError(points, testing::exactMinimizer(fixed, movable, {0.2, 0.8, 0, 0})),
            1e-12);
  EXPECT_EQ(integerDiagnostic(result, "degree"), 6);
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 3);
  EXPECT_FALSE(result.summary.iterations.has_value()) << "a direct solve has no iterations";
  EXPECT_FALSE(result.summary.evaluations.has_value());
  EXPECT_EQ(result.summary.path_kind, PathKind::kAnswer);
  EXPECT_EQ(result.diagnostics.find("iterations"), nullptr) << "counts are summary fields";
  EXPECT_NE(result.diagnostics.find("min_pivot_ratio"), nullptr);
}

double realDiagnostic(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value || !std::holds_alternative<double>(*value)) {
    ADD_FAILURE() << "diagnostic '" << key << "' missing or not a number";
    return std::nan("");
  }
  return std::get<double>(*value);
}

// rcond = 1 / (‖Q_MM‖₁ ‖Q_MM⁻¹‖₁) of the interior points p2..p_{n−2}, from the exact integer
// energy matrices of tests/support/exact_composite.hpp (not solvers/energy_matrices.cpp), the
// weighted sum and the inverse taken in long double (rcond does not depend on the common scale).
struct IndependentCondition {
  using Wide = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  explicit IndependentCondition(int n) : q1(interior(n, 1)), q2(interior(n, 2)) {}
  static Wide interior(int n, int k) {
    const testing::BigMatrix q = testing::scaledEnergyMatrix(n, k);
    Wide a(n - 3, n - 3);
    for (int r = 0; r < n - 3; ++r) {
      for (int c = 0; c < n - 3; ++c) a(r, c) = testing::Rational{q[r + 2][c + 2]}.toLongDouble();
    }
    return a;
  }
  double rcond(double w1, double w2) const {
    const Wide a = w1 * q1 + w2 * q2;
    const Wide inverse = a.fullPivLu().inverse();
    return static_cast<double>(1.0L / (a.cwiseAbs().colwise().sum().maxCoeff() *
                                       inverse.cwiseAbs().colwise().sum().maxCoeff()));
  }
  Wide q1, q2;
};

// The diagnostic behind claim (5) (data/claims.json, well-conditioned): the reciprocal condition
// of Q_MM, for every degree and three weightings, against the independent computation; it
// falls with the degree (the claim's "where it stops"), and it is the same for a solve of the
// same system whichever system was solved before (the per-thread memo is keyed correctly).
TEST(CompositeSolverTest, ReportsTheReciprocalConditionOfQmmByDegree) {
  const auto solver = makeCompositeSolver();
  const std::pair<double, double> weightings[] = {{1.0, 0.0}, {0.0, 1.0}, {0.2, 0.8}};
  double previous[3] = {2.0, 2.0, 2.0};
  for (int n = 5; n <= kMaxDegree; ++n) {
    const IndependentCondition exact(n);
    for (int k = 0; k < 3; ++k) {
      const auto [w1, w2] = weightings[k];
      Problem problem = planarProblem();
      problem.degree = n;
      const Result result = solver->solve(problem, resolved(*solver, {{"w1", w1}, {"w2", w2}}));
      ASSERT_TRUE(result.ok()) << result.message;
      const double rcond = realDiagnostic(result, "rcond");
      const double expected = exact.rcond(w1, w2);
      EXPECT_NEAR(rcond, expected, (n <= 12 ? 1e-9 : 1e-5) * expected)
          << "n = " << n << ", w = " << w1 << ", " << w2;
      EXPECT_LT(rcond, previous[k]) << "n = " << n << ", w = " << w1 << ", " << w2;
      previous[k] = rcond;
    }
  }
  // Alternate two systems, and move the fixed points: each solve reports its own system's value.
  Problem problem = planarProblem();
  problem.degree = 9;
  const auto e1 = resolved(*solver, {{"w1", 1.0}, {"w2", 0.0}});
  const auto e2 = resolved(*solver, {{"w1", 0.0}, {"w2", 1.0}});
  const IndependentCondition exact(9);
  const double rcond_e1 = exact.rcond(1.0, 0.0), rcond_e2 = exact.rcond(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    problem.goal.position = point(10.0 + trial, 5.0 - trial);
    EXPECT_NEAR(realDiagnostic(solver->solve(problem, e1), "rcond"), rcond_e1, 1e-9 * rcond_e1);
    EXPECT_NEAR(realDiagnostic(solver->solve(problem, e2), "rcond"), rcond_e2, 1e-9 * rcond_e2);
  }
}

TEST(CompositeSolverTest, SolvesASpatialProblemWithPitch) {
  const auto solver = makeCompositeSolver();
  Problem problem;
  problem.dim = 3;
  problem.degree = 8;
  problem.start.position = point(0.0, 0.0, 1.0);
  problem.start.yaw_deg = 30.0;
  problem.start.pitch_deg = 10.0;
  problem.goal.position = point(12.0, -4.0, 6.0);
  problem.goal.yaw_deg = -60.0;
  problem.goal.pitch_deg = -5.0;
  const Result result =
      solver->solve(problem, resolved(*solver, {{"w1", 0.1}, {"w2", 0.9}, {"w3", 0.05}}));
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.path.dim, 3);
  const ControlPoints& points = bezierPoints(result);
  ASSERT_EQ(points.cols(), 3);
  const ControlPoints fixed = expectedFixedPoints(problem);
  const MovableMask movable = maskWithout(8, {0, 1, 7, 8});
  EXPECT_LE(relativeError(points, testing::exactMinimizer(fixed, movable, {0.1, 0.9, 0.05, 0})),
            1e-11);
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 5);
}

TEST(CompositeSolverTest, ZeroEndCurvatureFixesP2AndPnMinus2) {
  const auto solver = makeCompositeSolver();
  Problem problem = planarProblem();
  problem.degree = 7;
  problem.end_curvature_zero = true;
  const Result result = solver->solve(problem, resolved(*solver, {{"w2", 1.0}}));
  ASSERT_TRUE(result.ok()) << result.message;
  const ControlPoints& points = bezierPoints(result);
  const ControlPoints fixed = expectedFixedPoints(problem);
  for (int i : {0, 1, 2, 5, 6, 7}) {
    EXPECT_NEAR((points.row(i) - fixed.row(i)).norm(), 0.0, 1e-12) << "fixed p" << i;
  }
  // Zero curvature at the ends: p0, p1, p2 collinear (P''(0) ∥ P'(0)).
  const Eigen::RowVector2d d1 = points.row(1) - points.row(0);
  const Eigen::RowVector2d d2 = points.row(2) - points.row(1);
  EXPECT_NEAR(d1.x() * d2.y() - d1.y() * d2.x(), 0.0, 1e-12);
  const MovableMask movable = maskWithout(7, {0, 1, 2, 5, 6, 7});
  EXPECT_LE(relativeError(points, testing::exactMinimizer(fixed, movable, {0, 1, 0, 0})), 1e-12);
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 2);
}

TEST(CompositeSolverTest, ExplicitControlPointsWithNullsAreTheMovableOnes) {
  const auto solver = makeCompositeSolver();
  Problem problem;
  problem.dim = 2;
  problem.degree = 5;
  problem.control_points = {point(0, 0), point(1, 0),  std::nullopt,
                            point(3, 2), std::nullopt, point(5, 1)};
  // start/goal are ignored when control_points are present.
  problem.start.position = point(100, 100);
  problem.goal.position = point(-100, 7);
  const Result result = solver->solve(problem, resolved(*solver, {{"w1", 1.0}, {"w2", 2.0}}));
  ASSERT_TRUE(result.ok()) << result.message;
  const ControlPoints& points = bezierPoints(result);
  ControlPoints fixed = ControlPoints::Zero(6, 2);
  for (int i : {0, 1, 3, 5}) fixed.row(i) = problem.control_points[i]->transpose();
  EXPECT_LE(relativeError(points, testing::exactMinimizer(fixed, 0b010100, {1, 2, 0, 0})), 1e-12);
  EXPECT_EQ(integerDiagnostic(result, "movable_points"), 2);
}

TEST(CompositeSolverTest, ScenarioSettingsHoldExactlyTheScenarioWeights) {
  const auto solver = makeCompositeSolver();
  Problem problem = planarProblem();
  problem.weights = {{0.0, 1.0}, {0.2, 0.8, 0.1}, {1.0, 0.0, 0.0, 2.0}};
  const auto settings = solver->scenarioSettings(problem);
  ASSERT_EQ(settings.size(), 3u);
  EXPECT_EQ(settings[0], (ParamSettings{{"w1", 0.0}, {"w2", 1.0}}));
  EXPECT_EQ(settings[1], (ParamSettings{{"w1", 0.2}, {"w2", 0.8}, {"w3", 0.1}}));
  EXPECT_EQ(settings[2], (ParamSettings{{"w1", 1.0}, {"w2", 0.0}, {"w3", 0.0}, {"w4", 2.0}}));
  EXPECT_EQ(formatParams(settings[1]), "w1=0.2;w2=0.8;w3=0.1");
  for (const auto& setting : settings) {
    EXPECT_TRUE(solver->solve(problem, resolved(*solver, setting)).ok());
  }
  problem.weights.clear();  // the format's default, [[0, 1]]
  EXPECT_EQ(solver->scenarioSettings(problem),
            (std::vector<ParamSettings>{{{"w1", 0.0}, {"w2", 1.0}}}));
}

TEST(CompositeSolverTest, ParameterErrorsNameTheParameterValueAndRule) {
  const auto solver = makeCompositeSolver();
  const auto negative = resolveParams(solver->parameters(), {{"w1", -1.0}});
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().find("'w1' = -1"), std::string::npos) << negative.error();
  EXPECT_NE(negative.error().find("[0, 1e+06]"), std::string::npos) << negative.error();
  const auto too_big = resolveParams(solver->parameters(), {{"w3", 2e6}});
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.error().find("'w3'"), std::string::npos) << too_big.error();
  const auto unknown = resolveParams(solver->parameters(), {{"w5", 1.0}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("'w5'"), std::string::npos) << unknown.error();
  EXPECT_NE(unknown.error().find("w1, w2, w3, w4"), std::string::npos) << unknown.error();
  const auto text = resolveParams(solver->parameters(), {{"w2", std::string("abc")}});
  EXPECT_FALSE(text.ok());
}

TEST(CompositeSolverTest, BadProblemsGiveClearFailuresNotCrashes) {
  const auto solver = makeCompositeSolver();
  // All weights zero (every parameter at its default).
  const Result zero = solver->solve(planarProblem(), resolved(*solver, {}));
  EXPECT_EQ(zero.status, SolveStatus::kInvalidInput);
  EXPECT_NE(zero.message.find("at least one weight must be > 0"), std::string::npos)
      << zero.message;

  // Every control point movable: singular.
  Problem all_movable;
  all_movable.dim = 2;
  all_movable.degree = 5;
  all_movable.start.position = point(0, 0);
  all_movable.goal.position = point(5, 1);
  all_movable.control_points.assign(6, std::nullopt);
  const Result singular = solver->solve(all_movable, resolved(*solver, {{"w2", 1.0}}));
  EXPECT_EQ(singular.status, SolveStatus::kSingular);
  EXPECT_NE(singular.message.find("singular"), std::string::npos) << singular.message;
  EXPECT_TRUE(singular.path.empty());

  // Degree beyond the supported range.
  Problem high = planarProblem();
  high.degree = kMaxDegree + 5;
  const Result too_high = solver->solve(high, resolved(*solver, {{"w2", 1.0}}));
  EXPECT_EQ(too_high.status, SolveStatus::kInvalidInput);
  EXPECT_NE(too_high.message.find("degree"), std::string::npos) << too_high.message;

  // Zero-curvature ends on a quartic cannot fix p2 and p_{n−2} separately.
  Problem quartic = planarProblem();
  quartic.degree = 4;
  quartic.end_curvature_zero = true;
  EXPECT_EQ(solver->solve(quartic, resolved(*solver, {{"w2", 1.0}})).status,
            SolveStatus::kInvalidInput);

  // Wrong number of explicit control points.
  Problem wrong_count = all_movable;
  wrong_count.control_points.pop_back();
  EXPECT_EQ(solver->solve(wrong_count, resolved(*solver, {{"w2", 1.0}})).status,
            SolveStatus::kInvalidInput);

  // Non-finite fixed point.
  Problem not_finite = planarProblem();
  not_finite.goal.position = point(std::numeric_limits<double>::infinity(), 1.0);
  const Result infinite = solver->solve(not_finite, resolved(*solver, {{"w2", 1.0}}));
  EXPECT_FALSE(infinite.ok());
  EXPECT_NE(infinite.status, SolveStatus::kInternalError) << infinite.message;
}

}  // namespace
}  // namespace smoothbench
