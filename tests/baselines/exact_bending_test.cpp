// exact-bending (NLopt): its answer is a true minimizer of ∫κ² ds as the harness measures it
// (adaptive quadrature, independent of the fixed rule the optimizer uses), no worse than the
// composite (w1=0, w2=1) curve, stationary by finite differences, with fixed points untouched;
// limits, derivative-free algorithms, both initial guesses and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "baselines/graded_rule.hpp"
#include "support/optimizing_baselines.hpp"

namespace smoothbench {
namespace {

using testing::adaptiveBending;
using testing::builtinSolver;
using testing::chord;
using testing::compositeCurve;
using testing::diagnosticNumber;
using testing::diagnosticText;
using testing::resultPoints;
using testing::solveWith;

const Solver& solver() {
  return builtinSolver("exact-bending");
}

// |∇(∫κ²ds)| over the movable coordinates by central differences of the ADAPTIVE functional,
// made dimensionless: |g| · chord / ∫κ²ds.
double relativeFdGradient(const Problem& problem, const ControlPoints& points) {
  const auto bezier = bezierTemplate(problem);
  const double scale = chord(problem);
  const auto gradient =
      testing::movableGradientFd(points, bezier->movable, adaptiveBending, 1e-5 * scale);
  return testing::norm(gradient) * scale / adaptiveBending(points);
}

void expectOptimal(const Problem& problem, const Result& result) {
  ASSERT_TRUE(result.ok()) << problem.name << ": " << result.message;
  const ControlPoints points = resultPoints(result);
  testing::expectFixedPointsExact(problem, points);
  const double energy = adaptiveBending(points);
  const double composite_energy = adaptiveBending(compositeCurve(problem, {0, 1, 0, 0}));
  EXPECT_LE(energy, composite_energy * (1 + 1e-12)) << problem.name;
  EXPECT_LT(relativeFdGradient(problem, points), 1e-5) << problem.name << ": " << result.message;
  // The objective it reports (fixed rule) is the harness's value to far below the tolerance.
  EXPECT_NEAR(result.summary.objective.value(), energy, 1e-11 * energy) << problem.name;
}

TEST(ExactBending, FixedRuleMatchesAdaptiveUpToDegree20) {
  // The optimizer's graded rule against the adaptive Gauss–Kronrod metric, on curves of degrees
  // 5..20: near the optimum (the E2 minimizer, smooth) it must be far below the optimizer
  // tolerance; on rough curves (the E1 minimizer, curvature peaks at the ends) still accurate
  // enough not to create spurious minima.
  const QuadratureRule& rule = endGradedGaussLegendreRule();
  for (int degree : {5, 8, 12, 16, 20}) {
    for (const Problem& base : testing::testProblems()) {
      Problem problem = base;
      problem.degree = degree;
      if (!bezierTemplate(problem)) continue;
      const ControlPoints smooth = compositeCurve(problem, {0, 1, 0, 0});
      EXPECT_NEAR(bendingEnergyFixed(smooth, rule, nullptr), adaptiveBending(smooth),
                  1e-12 * adaptiveBending(smooth))
          << problem.name << " degree " << degree;
      const ControlPoints rough = compositeCurve(problem, {1, 0, 0, 0});
      EXPECT_NEAR(bendingEnergyFixed(rough, rule, nullptr), adaptiveBending(rough),
                  1e-7 * adaptiveBending(rough))
          << problem.name << " degree " << degree;
    }
  }
}

TEST(ExactBending, NoWorseThanCompositeAndStationaryOnBuiltProblems) {
  for (const Problem& problem : testing::testProblems()) {
    const Result result = solveWith(solver(), problem);
    expectOptimal(problem, result);
    EXPECT_NE(diagnosticText(result, "nlopt_result"), "");
    EXPECT_GT(result.summary.evaluations.value(), 0);
  }
}

// The U-turn of corpus-3d-descent-deg8 has no minimizer: ∫κ²ds scales like 1/size and
// decreases towards 0 as the interior control points run away. The solver must say so (never
// "ok"), and the curve it returns must show it: far lower true energy than the composite
// (w1=0, w2=1) curve, and far larger.
void expectRunaway(const Problem& problem, const Result& result) {
  EXPECT_EQ(result.status, SolveStatus::kNotConverged) << problem.name << ": " << result.message;
  EXPECT_NE(result.message.find("no minimizer"), std::string::npos) << result.message;
  EXPECT_EQ(diagnosticText(result, "runaway"), "yes");
  const ControlPoints points = resultPoints(result);
  testing::expectFixedPointsExact(problem, points);
  const ControlPoints composite = compositeCurve(problem, {0, 1, 0, 0});
  EXPECT_LT(adaptiveBending(points), 0.1 * adaptiveBending(composite)) << problem.name;
  EXPECT_GT(testing::adaptiveLength(points), 100 * testing::adaptiveLength(composite));
}

TEST(ExactBending, NoWorseThanCompositeAndStationaryOnCorpus) {
  const auto problems = testing::corpusProblems();
  for (const Problem& problem : problems) {
    const Result result = solveWith(solver(), problem, {{"init", std::string("composite")}});
    if (problem.name == "corpus-3d-descent-deg8") {
      expectRunaway(problem, result);
    } else {
      expectOptimal(problem, result);
    }
  }
}

TEST(ExactBending, LinearStartOnCorpus) {
  for (const Problem& problem : testing::corpusProblems()) {
    const Result result = solveWith(solver(), problem, {{"init", std::string("linear")}});
    if (problem.name == "corpus-3d-descent-deg8") {
      expectRunaway(problem, result);
    } else {
      expectOptimal(problem, result);
    }
  }
}

TEST(ExactBending, StrictlyBetterThanCompositeWhenTheCurveIsNotArcLengthParametrized) {
  // E_2 and ∫κ²ds differ for a curve of varying speed, so the composite curve is not optimal
  // for ∫κ²ds: the exact minimizer must beat it by a visible margin on a turning problem.
  const Problem problem = testing::testProblems()[2];
  const Result result = solveWith(solver(), problem);
  ASSERT_TRUE(result.ok()) << result.message;
  const double energy = adaptiveBending(resultPoints(result));
  const double composite_energy = adaptiveBending(compositeCurve(problem, {0, 1, 0, 0}));
  EXPECT_LT(energy, composite_energy * (1 - 1e-3));
}

TEST(ExactBending, StraightLineHasZeroEnergy) {
  const Problem problem =
      testing::poseProblem("collinear", 6, testing::point(0, 0), 0, 0, testing::point(10, 0), 0, 0);
  const Result result = solveWith(solver(), problem);
  ASSERT_TRUE(result.ok()) << result.message;
  const ControlPoints points = resultPoints(result);
  testing::expectFixedPointsExact(problem, points);
  EXPECT_LT(adaptiveBending(points), 1e-20);
  for (int i = 0; i < points.rows(); ++i) EXPECT_EQ(points(i, 1), 0.0);
}

TEST(ExactBending, MaxEvaluationsIsHonoured) {
  const Problem problem = testing::testProblems()[1];
  const Result result = solveWith(solver(), problem, {{"max_evaluations", 5.0}});
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(diagnosticText(result, "nlopt_result"), "MAXEVAL_REACHED");
  EXPECT_LE(result.summary.evaluations.value(), 5);
  EXPECT_FALSE(result.summary.iterations.has_value()) << "NLopt counts evaluations only";
  EXPECT_EQ(result.summary.path_kind, PathKind::kLastIterate);
  ASSERT_FALSE(result.path.empty());  // the best iterate
  testing::expectFixedPointsExact(problem, resultPoints(result));
  EXPECT_NE(result.message.find("best iterate"), std::string::npos) << result.message;
}

TEST(ExactBending, MaxTimeIsHonoured) {
  const Problem problem = testing::testProblems()[2];
  const Result result = solveWith(solver(), problem, {{"max_time_s", 1e-9}});
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
  EXPECT_EQ(diagnosticText(result, "nlopt_result"), "MAXTIME_REACHED");
  EXPECT_LT(result.summary.evaluations.value(), 10);
}

TEST(ExactBending, LinearAndCompositeStartsReachTheSameOptimum) {
  for (const Problem& problem : {testing::testProblems()[0], testing::testProblems()[1]}) {
    const Result linear = solveWith(solver(), problem, {{"init", std::string("linear")}});
    const Result composite = solveWith(solver(), problem, {{"init", std::string("composite")}});
    ASSERT_TRUE(linear.ok()) << linear.message;
    ASSERT_TRUE(composite.ok()) << composite.message;
    EXPECT_EQ(diagnosticText(composite, "init"), "composite");
    const double a = adaptiveBending(resultPoints(linear));
    const double b = adaptiveBending(resultPoints(composite));
    EXPECT_NEAR(a, b, 1e-9 * a) << problem.name;
    // The minimizer itself, less sharply determined than its value (f − f* ~ |x − x*|²).
    EXPECT_LT((resultPoints(linear) - resultPoints(composite)).norm(), 1e-4 * chord(problem))
        << problem.name;
  }
}

TEST(ExactBending, DerivativeFreeAlgorithmsReachTheOptimum) {
  const Problem problem = testing::testProblems()[0];
  const Result gradient_based = solveWith(solver(), problem);
  ASSERT_TRUE(gradient_based.ok()) << gradient_based.message;
  const double best = adaptiveBending(resultPoints(gradient_based));
  // LN_SBPLX is offered too but needs > 20000 evaluations to reach gradient_tolerance here.
  for (const char* algorithm : {"LN_BOBYQA"}) {
    const Result result = solveWith(solver(), problem, {{"algorithm", std::string(algorithm)}});
    ASSERT_TRUE(result.ok()) << algorithm << ": " << result.message;
    testing::expectFixedPointsExact(problem, resultPoints(result));
    EXPECT_NEAR(adaptiveBending(resultPoints(result)), best, 1e-7 * best) << algorithm;
  }
}

TEST(ExactBending, SlsqpReachesTheOptimum) {
  const Problem problem = testing::testProblems()[1];
  const Result lbfgs = solveWith(solver(), problem);
  const Result slsqp = solveWith(solver(), problem, {{"algorithm", std::string("LD_SLSQP")}});
  ASSERT_TRUE(lbfgs.ok()) << lbfgs.message;
  ASSERT_TRUE(slsqp.ok()) << slsqp.message;
  const double best = adaptiveBending(resultPoints(lbfgs));
  EXPECT_NEAR(adaptiveBending(resultPoints(slsqp)), best, 1e-9 * best);
}

TEST(ExactBending, Deterministic) {
  for (const Problem& problem : testing::testProblems()) {
    testing::expectIdenticalResults(solveWith(solver(), problem), solveWith(solver(), problem));
  }
}

TEST(ExactBending, InvalidProblemIsAnErrorNotACrash) {
  Problem problem = testing::testProblems()[0];
  problem.degree = 2;
  const Result result = solveWith(solver(), problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("degree"), std::string::npos) << result.message;
}

TEST(ExactBending, NonFiniteInputBecomesAStatus) {
  Problem problem = testing::testProblems()[0];
  problem.goal.position(0) = std::nan("");
  const Result result = solveWith(solver(), problem);
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.status, SolveStatus::kInternalError) << result.message;
}

}  // namespace
}  // namespace smoothbench
