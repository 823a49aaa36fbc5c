// bounded-curvature (Ipopt + exchange): the constraint's derivatives against finite differences;
// on a degree-4 curve with one free point p2, the answer against a brute-force search over p2
// with the test's own curve evaluation (κmax by dense sampling and golden-section refinement,
// arc length by Simpson's rule): grids for the unconstrained length minimum and for the family's
// least κmax; for an active bound, the first feasible point on rays from the unconstrained
// minimum (L is convex, so it increases along every ray) over a sweep of ray angles. The bound
// active and inactive (then also against exact-length), and the least κmax deciding
// infeasibility. Then: the bound met by the harness's root-found κmax on 2D and 3D problems of
// degrees 5–8, never shorter than the Dubins path of radius 1/K; the length monotone along a
// sweep of K; infeasible bounds reported as such; no longer than the composite E1 curve when that
// curve meets the bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <string>
#include <vector>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/curvature_bound_constraint.hpp"
#include "baselines/movable_coordinates.hpp"
#include "bench/measure/metrics.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/curve_geometry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"
#include "support/quartic_frontier.hpp"

namespace smoothbench {
namespace {

using testing::adaptiveLength;
using testing::BoundaryOptimum;
using testing::builtinSolver;
using testing::compositeCurve;
using testing::diagnosticNumber;
using testing::leastKappaMax;
using testing::point;
using testing::quarticProblem;
using testing::resultPoints;
using testing::shortestWithBound;
using testing::solveWith;

const Solver& solver() {
  return builtinSolver("bounded-curvature");
}

Result solveBounded(const Problem& problem, double kappa, ParamSettings extra = {}) {
  extra["kappa_max"] = kappa;
  return solveWith(solver(), problem, extra);
}

double trueKappaMax(const Result& result) {
  return maxCurvature(BezierCurve(resultPoints(result))).value;
}

// ---------------------------------------------------------------------------------------------
// The constraint h = κ(t)²/K² − 1 and its derivatives.

TEST(BernsteinBasisSecondDerivatives, MatchFiniteDifferencesOfTheFirst) {
  for (int n : {2, 4, 7, 20}) {
    for (double t : {0.0, 0.17, 0.5, 0.83, 1.0}) {
      const auto second = bernsteinBasisSecondDerivatives(n, t);
      ASSERT_EQ(static_cast<int>(second.size()), n + 1);
      const double h = 1e-6;
      const double lo = std::max(0.0, t - h);
      const double hi = std::min(1.0, t + h);
      const auto plus = bernsteinBasisDerivatives(n, hi);
      const auto minus = bernsteinBasisDerivatives(n, lo);
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double fd =
            (plus[static_cast<size_t>(i)] - minus[static_cast<size_t>(i)]) / (hi - lo);
        // One-sided at the ends: error ~ h · B'''.
        EXPECT_NEAR(second[static_cast<size_t>(i)], fd, 1e-4 * binomial(n, n / 2) * n * n * n)
            << "n=" << n << " i=" << i << " t=" << t;
        sum += second[static_cast<size_t>(i)];
      }
      EXPECT_NEAR(sum, 0.0, 1e-9 * binomial(n, n / 2) * n * n);  // Σ B_i = 1
    }
  }
  // Structural zeros at the ends: B''_{i,n}(0) = 0 for i ≥ 3.
  const auto at_zero = bernsteinBasisSecondDerivatives(6, 0.0);
  for (int i = 3; i <= 6; ++i) EXPECT_EQ(at_zero[static_cast<size_t>(i)], 0.0);
}

TEST(CurvatureBoundConstraint, ValueIsKappaSquaredOverBoundMinusOne) {
  for (const Problem& problem : testing::testProblems()) {
    const ControlPoints points = compositeCurve(problem, {0, 1, 0, 0});
    const auto bezier = bezierTemplate(problem);
    const MovableCoordinates layout(bezier->degree(), bezier->dim(), bezier->movable);
    const BezierCurve curve(points);
    for (double t : {0.0, 0.3, 0.71, 1.0}) {
      const CurvatureBoundConstraint constraint(bezier->degree(), t);
      const double kappa = curvatureAt(curve, t);
      const double bound = 0.7;
      const double h = constraint.evaluate(points, layout, bound * bound, nullptr, nullptr);
      EXPECT_NEAR(h, kappa * kappa / (bound * bound) - 1.0, 1e-12 * (1 + kappa * kappa))
          << problem.name << " t=" << t;
    }
  }
}

TEST(CurvatureBoundConstraint, GradientAndHessianMatchFiniteDifferences) {
  for (const Problem& problem : testing::testProblems()) {
    const ControlPoints points = compositeCurve(problem, {0.3, 0.7, 0, 0});
    const auto bezier = bezierTemplate(problem);
    const MovableCoordinates layout(bezier->degree(), bezier->dim(), bezier->movable);
    const std::vector<double> x = layout.gather(points);
    const double kappa_squared = 0.25;
    const double h = 1e-6 * fixedPointScale(*bezier);
    for (double t : {0.05, 0.4, 0.93}) {
      const CurvatureBoundConstraint constraint(bezier->degree(), t);
      std::vector<double> gradient(static_cast<size_t>(layout.size()));
      Eigen::MatrixXd hessian;
      constraint.evaluate(points, layout, kappa_squared, gradient.data(), &hessian);
      EXPECT_LT((hessian - hessian.transpose()).norm(), 1e-12 * hessian.norm());
      for (int k = 0; k < layout.size(); ++k) {
        auto at = [&](double shift, std::vector<double>* g) {
          std::vector<double> y = x;
          y[static_cast<size_t>(k)] += shift;
          ControlPoints moved = points;
          layout.scatter(y.data(), moved);
          return constraint.evaluate(moved, layout, kappa_squared, g ? g->data() : nullptr,
                                     nullptr);
        };
        std::vector<double> plus(gradient.size());
        std::vector<double> minus(gradient.size());
        const double fd = (at(h, &plus) - at(-h, &minus)) / (2 * h);
        const double gradient_scale = 1.0 + testing::norm(gradient);
        EXPECT_NEAR(gradient[static_cast<size_t>(k)], fd, 1e-6 * gradient_scale)
            << problem.name << " t=" << t << " k=" << k;
        for (int l = 0; l < layout.size(); ++l) {
          const double fd2 =
              (plus[static_cast<size_t>(l)] - minus[static_cast<size_t>(l)]) / (2 * h);
          EXPECT_NEAR(hessian(l, k), fd2, 1e-5 * (1.0 + hessian.norm()))
              << problem.name << " t=" << t;
        }
      }
    }
  }
}

TEST(CurvatureBoundConstraint, EndsWithFixedNeighboursAreConstant) {
  Problem problem = testing::testProblems()[0];  // degree 6: p2..p4 movable
  const auto bezier = bezierTemplate(problem);
  const MovableCoordinates layout(bezier->degree(), bezier->dim(), bezier->movable);
  EXPECT_FALSE(CurvatureBoundConstraint(6, 0.0).isConstant(layout));  // κ(0) depends on p2
  problem.end_curvature_zero = true;                                  // p2 and p4 fixed too
  const auto fixed = bezierTemplate(problem);
  const MovableCoordinates fixed_layout(fixed->degree(), fixed->dim(), fixed->movable);
  EXPECT_TRUE(CurvatureBoundConstraint(6, 0.0).isConstant(fixed_layout));
  EXPECT_TRUE(CurvatureBoundConstraint(6, 1.0).isConstant(fixed_layout));
  EXPECT_FALSE(CurvatureBoundConstraint(6, 0.5).isConstant(fixed_layout));
}

// ---------------------------------------------------------------------------------------------
// (a), (d): degree 4, p0 p1 p3 p4 fixed by the poses, p2 free: brute force over p2.

TEST(BoundedCurvatureQuartic, TemplateHasOneFreePoint) {
  const auto bezier = bezierTemplate(quarticProblem());
  ASSERT_TRUE(bezier) << bezier.error();
  EXPECT_EQ(bezier->movable, MovableMask{1} << 2);
  EXPECT_NEAR(bezier->points(1, 0), 1.25, 1e-15);
  EXPECT_NEAR(bezier->points(3, 1), 1.75, 1e-15);
}

TEST(BoundedCurvatureQuartic, ActiveBoundMatchesBruteForce) {
  const Problem problem = quarticProblem();
  for (double kappa : {0.5, 1.0}) {
    SCOPED_TRACE("K = " + std::to_string(kappa));
    const BoundaryOptimum brute = shortestWithBound(kappa);
    // The solver's curve meets K(1 + 1e-6), so it may be shorter than the optimum at K, but
    // never shorter than the optimum at K(1 + 1e-6).
    const BoundaryOptimum brute_slack = shortestWithBound(kappa * (1 + 1e-6));
    const Result result = solveBounded(problem, kappa);
    ASSERT_TRUE(result.ok()) << result.message;
    testing::expectFixedPointsExact(problem, resultPoints(result));
    const double length = adaptiveLength(resultPoints(result));
    EXPECT_LE(trueKappaMax(result), kappa * (1 + 1e-6));
    EXPECT_GE(trueKappaMax(result), kappa * (1 - 1e-4)) << "the bound must be active here";
    EXPECT_NEAR(length, brute.length, 1e-6 * brute.length);
    EXPECT_GE(length, brute_slack.length * (1 - 1e-10))
        << std::setprecision(15) << length << " brute force " << brute.length << " at (" << brute.x
        << ", " << brute.y << "); at K(1 + 1e-6) " << brute_slack.length;
    const ControlPoints points = resultPoints(result);
    EXPECT_NEAR(points(2, 0), brute.x, 1e-3);
    EXPECT_NEAR(points(2, 1), brute.y, 1e-3);
  }
}

TEST(BoundedCurvatureQuartic, InactiveBoundGivesTheExactLengthOptimum) {
  const Problem problem = quarticProblem();
  const double kappa = 2.5;  // above the unconstrained optimum's κmax (~1.87)
  const BoundaryOptimum brute = shortestWithBound(kappa);
  const Result bounded = solveBounded(problem, kappa);
  const Result exact = solveWith(builtinSolver("exact-length"), problem);
  ASSERT_TRUE(bounded.ok()) << bounded.message;
  ASSERT_TRUE(exact.ok()) << exact.message;
  const double length = adaptiveLength(resultPoints(bounded));
  const double exact_length = adaptiveLength(resultPoints(exact));
  EXPECT_LT(trueKappaMax(exact), kappa);
  EXPECT_LT(trueKappaMax(bounded), kappa * (1 - 1e-3)) << "the bound must be inactive here";
  EXPECT_NEAR(length, exact_length, 1e-9 * exact_length);
  EXPECT_NEAR(length, brute.length, 1e-9 * brute.length);
  EXPECT_GE(length, brute.length * (1 - 1e-12));
}

TEST(BoundedCurvatureQuartic, BoundBelowTheFamilysLeastKappaIsInfeasible) {
  const Problem problem = quarticProblem();
  const double least = leastKappaMax();
  ASSERT_GT(least, 0.3);
  ASSERT_LT(least, 0.45);
  for (double fraction : {0.5, 0.97}) {
    const double kappa = fraction * least;
    SCOPED_TRACE("K = " + std::to_string(kappa));
    const Result result = solveBounded(problem, kappa);
    EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
    EXPECT_NE(result.message.find("smallest κmax reached"), std::string::npos) << result.message;
    // The solver cannot get below the family's least κmax, and reaches it here.
    const double smallest = diagnosticNumber(result, "smallest_kappa_max");
    EXPECT_GE(smallest, least * (1 - 1e-6));
    EXPECT_LE(smallest, least * (1 + 1e-3));
  }
  // Just above the least κmax the bound is feasible.
  const Result feasible = solveBounded(problem, least * 1.02);
  ASSERT_TRUE(feasible.ok()) << feasible.message;
  EXPECT_LE(trueKappaMax(feasible), least * 1.02 * (1 + 1e-6));
}

// ---------------------------------------------------------------------------------------------
// (b), (c), (e): the bound met by the root-found κmax; frontier monotone; vs composite E1.

std::vector<Problem> boundProblems() {
  std::vector<Problem> problems;
  problems.push_back(testing::poseProblem("2d_deg5", 5, point(0, 0), -20, 0, point(6, 3), 60, 0));
  problems.push_back(testing::poseProblem("2d_deg6", 6, point(0, 0), 0, 0, point(10, 5), 30, 0));
  problems.push_back(
      testing::poseProblem("2d_deg8_turn", 8, point(0, 0), 90, 0, point(8, -2), -45, 0));
  problems.push_back(
      testing::poseProblem("3d_deg5", 5, point(0, 0, 0), 0, 5, point(6, 4, 1), 70, 0));
  problems.push_back(
      testing::poseProblem("3d_deg7", 7, point(0, 0, 0), 0, 0, point(10, 5, 3), 30, 10));
  Problem zero_curvature = testing::poseProblem("3d_deg8_zero_curvature", 8, point(1, 2, 0), 45, 5,
                                                point(-6, 9, 4), 150, -10);
  zero_curvature.end_curvature_zero = true;
  problems.push_back(zero_curvature);
  return problems;
}

double dubinsLength(const Problem& problem, double radius) {
  const Solver& dubins = builtinSolver("dubins");
  ParamSettings settings = dubins.scenarioSettings(problem).front();
  settings["radius"] = radius;
  const Result result = solveWith(dubins, problem, settings);
  if (!result.ok()) throw std::runtime_error(result.message);
  return computeMetrics(result.path, problem).length;
}

TEST(BoundedCurvature, BoundMetByRootFoundMaximumIn2DAnd3D) {
  for (const Problem& problem : boundProblems()) {
    const double bending_peak =
        maxCurvature(BezierCurve(compositeCurve(problem, {0, 1, 0, 0}))).value;
    for (double factor : {0.9, 1.3}) {
      const double kappa = factor * bending_peak;
      SCOPED_TRACE(problem.name + " K = " + std::to_string(kappa));
      const Result result = solveBounded(problem, kappa);
      ASSERT_TRUE(result.ok()) << result.message;
      const ControlPoints points = resultPoints(result);
      testing::expectFixedPointsExact(problem, points);
      const PathMetrics metrics = computeMetrics(result.path, problem);
      EXPECT_LE(metrics.max_curvature, kappa * (1 + 1e-6));
      EXPECT_LE(metrics.start_position_error, 1e-12);
      EXPECT_LE(metrics.goal_position_error, 1e-12);
      EXPECT_LE(metrics.start_heading_error_deg, 1e-9);
      EXPECT_LE(metrics.goal_heading_error_deg, 1e-9);
      EXPECT_NEAR(diagnosticNumber(result, "final_kappa_max"), metrics.max_curvature,
                  1e-12 * kappa);
      ASSERT_TRUE(result.summary.objective.has_value());
      EXPECT_NEAR(*result.summary.objective, metrics.length, 1e-10 * metrics.length);
      EXPECT_GE(diagnosticNumber(result, "exchange_rounds"), 1);
      EXPECT_GE(diagnosticNumber(result, "constraint_count"), 50);
      // Shorter than the E2 minimizer it starts from, yet no curve with κ ≤ K beats Dubins.
      EXPECT_LT(metrics.length, adaptiveLength(compositeCurve(problem, {0, 1, 0, 0})));
      if (problem.dim == 2) {
        EXPECT_GE(metrics.length, dubinsLength(problem, 1.0 / (kappa * (1 + 1e-6))) * (1 - 1e-9));
      }
    }
  }
}

TEST(BoundedCurvature, LengthIsMonotoneAlongTheFrontier) {
  for (const Problem& problem : {boundProblems()[1], boundProblems()[4]}) {
    const double bending_peak =
        maxCurvature(BezierCurve(compositeCurve(problem, {0, 1, 0, 0}))).value;
    double previous = std::numeric_limits<double>::infinity();
    for (double factor : {0.8, 1.0, 1.25, 1.6, 2.0, 3.0, 5.0}) {
      const double kappa = factor * bending_peak;
      SCOPED_TRACE(problem.name + " K = " + std::to_string(kappa));
      const Result result = solveBounded(problem, kappa);
      ASSERT_TRUE(result.ok()) << result.message;
      const double length = adaptiveLength(resultPoints(result));
      EXPECT_LE(length, previous * (1 + 1e-9));
      EXPECT_LE(trueKappaMax(result), kappa * (1 + 1e-6));
      previous = length;
    }
  }
}

TEST(BoundedCurvature, NoLongerThanTheCompositeStretchCurveThatMeetsTheBound) {
  for (const Problem& problem : boundProblems()) {
    const ControlPoints stretch = compositeCurve(problem, {1, 0, 0, 0});
    const double kappa = maxCurvature(BezierCurve(stretch)).value * 1.01;
    SCOPED_TRACE(problem.name + " K = " + std::to_string(kappa));
    const Result result = solveBounded(problem, kappa);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LE(adaptiveLength(resultPoints(result)), adaptiveLength(stretch) * (1 + 1e-12));
    EXPECT_LE(trueKappaMax(result), kappa * (1 + 1e-6));
  }
}

// ---------------------------------------------------------------------------------------------
// (d) and the rest: infeasible, invalid and fixed cases; robustness; determinism.

TEST(BoundedCurvature, FixedEndCurvatureAboveTheBoundIsInfeasible) {
  // Explicit polygon with p0, p1, p2 fixed: κ(0) = (n−1)/n · |Δp0 × Δp1| / |Δp0|³, here
  // (5/6) · |(1,0) × (1,1)| / 1 = 5/6, whatever the movable points do.
  Problem problem = testing::poseProblem("fixed-start", 6, point(0, 0), 0, 0, point(6, 2), 0, 0);
  problem.control_points = {point(0, 0), point(1, 0), point(2, 1), std::nullopt,
                            std::nullopt, point(5, 2), point(6, 2)};
  const Result infeasible = solveBounded(problem, 0.8);
  EXPECT_EQ(infeasible.status, SolveStatus::kInfeasible) << infeasible.message;
  EXPECT_NE(infeasible.message.find("fixed control points"), std::string::npos);
  EXPECT_NE(infeasible.message.find("0.8333333333333"), std::string::npos) << infeasible.message;
  EXPECT_EQ(statusName(infeasible.status), "infeasible");
  const Result feasible = solveBounded(problem, 0.9);
  ASSERT_TRUE(feasible.ok()) << feasible.message;
  EXPECT_LE(trueKappaMax(feasible), 0.9 * (1 + 1e-6));
}

TEST(BoundedCurvature, NoMovablePointIsOkOrInfeasibleByTheFixedCurve) {
  Problem problem = testing::poseProblem("fixed", 3, point(0, 0), 0, 0, point(4, 2), 0, 0);
  const double peak = maxCurvature(BezierCurve(bezierTemplate(problem)->points)).value;
  EXPECT_TRUE(solveBounded(problem, peak * 1.001).ok());
  EXPECT_EQ(solveBounded(problem, peak * 0.999).status, SolveStatus::kInfeasible);
}

TEST(BoundedCurvature, BadBoundIsRefusedByTheParameterRange) {
  // The range (0, 1e9] is checked once, by resolveParams, before the solver sees the value.
  for (const double bad : {0.0, -1.0, 2e9}) {
    const auto resolved = resolveParams(solver().parameters(), {{"kappa_max", bad}});
    ASSERT_FALSE(resolved.ok()) << bad;
    EXPECT_NE(resolved.error().find("parameter 'kappa_max'"), std::string::npos)
        << resolved.error();
    EXPECT_NE(resolved.error().find("(0, 1e+09]"), std::string::npos) << resolved.error();
  }
}

TEST(BoundedCurvature, DefaultBoundComesFromTheTurningRadius) {
  Problem problem = boundProblems()[1];
  problem.turning_radius = 4.0;
  const auto settings = solver().scenarioSettings(problem);
  ASSERT_EQ(settings.size(), 1u);
  EXPECT_EQ(std::get<double>(settings.front().at("kappa_max")), 0.25);
}

TEST(BoundedCurvature, GeneratedScenariosThatHideSharpTurnsBetweenSamples) {
  // random-2d seed 1, scenarios 2 and 14 (degree 10, nearly straight) and 13 (degree 8): without
  // the trust box the length rounds ran into near cusps between the enforced parameters.
  for (int index : {2, 13, 14}) {
    const auto scenario = generateScenario("random-2d", 1, index);
    ASSERT_TRUE(scenario) << scenario.error();
    auto problem = parseScenario(scenario->json_text, scenario->name);
    ASSERT_TRUE(problem) << problem.error();
    SCOPED_TRACE(problem->name);
    const Result result = solveBounded(*problem, 1.0 / problem->turning_radius);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LE(trueKappaMax(result), (1.0 / problem->turning_radius) * (1 + 1e-6));
    EXPECT_GE(adaptiveLength(resultPoints(result)),
              dubinsLength(*problem, problem->turning_radius / (1 + 1e-6)) * (1 - 1e-9));
  }
}

TEST(BoundedCurvature, SameInputGivesIdenticalResults) {
  const Problem problem = boundProblems()[4];
  testing::expectIdenticalResults(solveBounded(problem, 0.3), solveBounded(problem, 0.3));
}

}  // namespace
}  // namespace smoothbench
