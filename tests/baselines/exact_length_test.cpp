// exact-length (Ipopt): its answer minimizes the arc length as the harness measures it (adaptive
// quadrature), no longer than the composite (w1=1, w2=0) curve, stationary by finite
// differences, fixed points untouched; the exact Hessian against finite differences of the
// gradient; the collinear case (length = chord); limits, both Hessian modes, both initial guesses
// and determinism.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/movable_coordinates.hpp"
#include "support/optimizing_baselines.hpp"

namespace smoothbench {
namespace {

using testing::adaptiveLength;
using testing::builtinSolver;
using testing::chord;
using testing::compositeCurve;
using testing::diagnosticNumber;
using testing::diagnosticText;
using testing::resultPoints;
using testing::solveWith;

const Solver& solver() {
  return builtinSolver("exact-length");
}

// |∇L| over the movable coordinates by central differences of the ADAPTIVE arc length
// (dimensionless already: metres per metre).
double fdGradientNorm(const Problem& problem, const ControlPoints& points) {
  const auto bezier = bezierTemplate(problem);
  return testing::norm(
      testing::movableGradientFd(points, bezier->movable, adaptiveLength, 1e-5 * chord(problem)));
}

void expectOptimal(const Problem& problem, const Result& result) {
  ASSERT_TRUE(result.ok()) << problem.name << ": " << result.message;
  const ControlPoints points = resultPoints(result);
  testing::expectFixedPointsExact(problem, points);
  const double length = adaptiveLength(points);
  const double composite_length = adaptiveLength(compositeCurve(problem, {1, 0, 0, 0}));
  EXPECT_LE(length, composite_length * (1 + 1e-12)) << problem.name;
  EXPECT_LT(fdGradientNorm(problem, points), 1e-5) << problem.name << ": " << result.message;
  // L is convex: at a minimizer no coordinate step decreases the adaptive length (this holds at
  // a non-smooth minimizer too, where a finite-difference gradient need not be small).
  const auto bezier = bezierTemplate(problem);
  for (double step : {1e-3, 1e-6}) {
    for (int i = 0; i < points.rows(); ++i) {
      if (!bezier->isMovable(i)) continue;
      for (int c = 0; c < points.cols(); ++c) {
        for (double sign : {-1.0, 1.0}) {
          ControlPoints moved = points;
          moved(i, c) += sign * step * chord(problem);
          EXPECT_GE(adaptiveLength(moved), length * (1 - 1e-13))
              << problem.name << " step " << step;
        }
      }
    }
  }
  EXPECT_NEAR(result.summary.objective.value(), length, 1e-11 * length) << problem.name;
}

TEST(BernsteinBasisDerivatives, MatchFiniteDifferencesAndSumToZero) {
  for (int n : {1, 3, 6, 20}) {
    for (double t : {0.0, 0.13, 0.5, 0.91, 1.0}) {
      const auto d = bernsteinBasisDerivatives(n, t);
      ASSERT_EQ(static_cast<int>(d.size()), n + 1);
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        // Closed form B_{i,n}(t) = C(n,i) t^i (1−t)^(n−i), central difference in t.
        auto basis = [&](double s) {
          return binomial(n, i) * std::pow(s, i) * std::pow(1.0 - s, n - i);
        };
        const double h = 1e-6;
        EXPECT_NEAR(d[static_cast<size_t>(i)], (basis(t + h) - basis(t - h)) / (2 * h),
                    1e-6 * binomial(n, n / 2) * n)
            << "n=" << n << " i=" << i << " t=" << t;
        sum += d[static_cast<size_t>(i)];
      }
      EXPECT_NEAR(sum, 0.0, 1e-9 * binomial(n, n / 2) * n);  // Σ B_i = 1
    }
  }
}

TEST(ArcLengthHessian, MatchesFiniteDifferencesOfTheGradient) {
  const QuadratureRule& rule = endGradedGaussLegendreRule();
  for (const Problem& problem : testing::testProblems()) {
    const auto bezier = bezierTemplate(problem);
    ASSERT_TRUE(bezier);
    const ControlPoints points = compositeCurve(problem, {0, 1, 0, 0});
    const MovableCoordinates layout(bezier->degree(), bezier->dim(), bezier->movable);
    const ArcLengthHessian hessian_of(bezier->degree(), rule);
    const Eigen::MatrixXd hessian = hessian_of.movableHessian(points, layout, 1e-9);
    const double h = 1e-5 * chord(problem);
    std::vector<double> x = layout.gather(points);
    for (int k = 0; k < layout.size(); ++k) {
      auto gradientAt = [&](double shift) {
        std::vector<double> y = x;
        y[static_cast<size_t>(k)] += shift;
        ControlPoints moved = points;
        layout.scatter(y.data(), moved);
        ControlPoints full(moved.rows(), moved.cols());
        arcLengthFixed(moved, rule, &full);
        std::vector<double> g(static_cast<size_t>(layout.size()));
        layout.gatherGradient(full, g.data());
        return g;
      };
      const auto plus = gradientAt(h);
      const auto minus = gradientAt(-h);
      for (int l = 0; l < layout.size(); ++l) {
        const double fd = (plus[static_cast<size_t>(l)] - minus[static_cast<size_t>(l)]) / (2 * h);
        EXPECT_NEAR(hessian(l, k), fd, 1e-6 * hessian.norm()) << problem.name;
      }
    }
    // Symmetric positive semi-definite (L is convex in the control points).
    EXPECT_LT((hessian - hessian.transpose()).norm(), 1e-14 * hessian.norm());
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hessian).eigenvalues();
    EXPECT_GT(eigenvalues.minCoeff(), -1e-12 * hessian.norm()) << problem.name;
  }
}

TEST(ArcLengthHessian, SmoothedLengthDerivativesMatchFiniteDifferences) {
  // L_ε, its gradient and its Hessian against central differences, at a curve with a slow
  // point (the composite E1 minimizer of degree 10) and ε from large to tiny.
  const QuadratureRule& rule = endGradedGaussLegendreRule();
  const Problem problem = testing::testProblems()[2];
  const auto bezier = bezierTemplate(problem);
  ASSERT_TRUE(bezier);
  const ControlPoints points = compositeCurve(problem, {1, 0, 0, 0});
  const MovableCoordinates layout(bezier->degree(), bezier->dim(), bezier->movable);
  const ArcLengthHessian length(bezier->degree(), rule);
  const std::vector<double> x = layout.gather(points);
  const double h = 1e-6 * chord(problem);
  for (double epsilon : {1e-1, 1e-4, 1e-8}) {
    std::vector<double> gradient(static_cast<size_t>(layout.size()));
    Eigen::MatrixXd hessian;
    const double value = length.smoothedLength(points, layout, epsilon, gradient.data(), &hessian);
    // L ≤ L_ε ≤ L + ε.
    const double unsmoothed = arcLengthFixed(points, rule, nullptr);
    EXPECT_GE(value, unsmoothed - 1e-13 * unsmoothed);
    EXPECT_LE(value, unsmoothed + epsilon + 1e-13 * unsmoothed);
    for (int k = 0; k < layout.size(); ++k) {
      auto at = [&](double shift, std::vector<double>* g) {
        std::vector<double> y = x;
        y[static_cast<size_t>(k)] += shift;
        ControlPoints moved = points;
        layout.scatter(y.data(), moved);
        return length.smoothedLength(moved, layout, epsilon, g ? g->data() : nullptr, nullptr);
      };
      std::vector<double> plus(gradient.size());
      std::vector<double> minus(gradient.size());
      const double fd = (at(h, &plus) - at(-h, &minus)) / (2 * h);
      EXPECT_NEAR(gradient[static_cast<size_t>(k)], fd, 1e-7) << "ε=" << epsilon << " k=" << k;
      for (int l = 0; l < layout.size(); ++l) {
        const double fd2 = (plus[static_cast<size_t>(l)] - minus[static_cast<size_t>(l)]) / (2 * h);
        EXPECT_NEAR(hessian(l, k), fd2, 1e-6 * hessian.norm()) << "ε=" << epsilon;
      }
    }
  }
}

TEST(CurveAdaptedRule, IntegratesAKinkAndAFastEnd) {
  // ∫0^1 |t − c| dt = (c² + (1−c)²)/2 with c irrational-ish (no breakpoint there): the
  // end-graded rule alone is off by far more, the adapted rule is exact to rounding.
  const double c = 0.3713;
  auto kink = [&](double t) { return std::abs(t - c); };
  const double exact = 0.5 * (c * c + (1 - c) * (1 - c));
  const QuadratureRule adapted = curveAdaptedGaussLegendreRule(kink, 1e-16, 4000);
  double value = 0.0;
  double weights = 0.0;
  for (size_t q = 0; q < adapted.nodes.size(); ++q) {
    value += adapted.weights[q] * kink(adapted.nodes[q]);
    weights += adapted.weights[q];
  }
  EXPECT_NEAR(weights, 1.0, 1e-14);
  EXPECT_NEAR(value, exact, 1e-14);
  const QuadratureRule& fixed = endGradedGaussLegendreRule();
  double fixed_value = 0.0;
  for (size_t q = 0; q < fixed.nodes.size(); ++q)
    fixed_value += fixed.weights[q] * kink(fixed.nodes[q]);
  EXPECT_GT(std::abs(fixed_value - exact), 1e-7);
  // A steep end: ∫0^1 1/√(t + 1e−6) dt = 2(√(1 + 1e−6) − √1e−6).
  auto steep = [](double t) { return 1.0 / std::sqrt(t + 1e-6); };
  const QuadratureRule steep_rule = curveAdaptedGaussLegendreRule(steep, 1e-15, 4000);
  double steep_value = 0.0;
  for (size_t q = 0; q < steep_rule.nodes.size(); ++q) {
    steep_value += steep_rule.weights[q] * steep(steep_rule.nodes[q]);
  }
  EXPECT_NEAR(steep_value, 2 * (std::sqrt(1 + 1e-6) - std::sqrt(1e-6)), 1e-12);
}

TEST(ExactLength, FixedRuleMatchesAdaptiveUpToDegree20) {
  const QuadratureRule& rule = endGradedGaussLegendreRule();
  for (int degree : {5, 8, 12, 16, 20}) {
    for (const Problem& base : testing::testProblems()) {
      Problem problem = base;
      problem.degree = degree;
      if (!bezierTemplate(problem)) continue;
      const ControlPoints points = compositeCurve(problem, {1, 0, 0, 0});
      const double adaptive = adaptiveLength(points);
      EXPECT_NEAR(arcLengthFixed(points, rule, nullptr), adaptive, 1e-10 * adaptive)
          << problem.name << " degree " << degree;
    }
  }
}

TEST(ExactLength, NoLongerThanCompositeAndStationaryOnBuiltProblems) {
  for (const Problem& problem : testing::testProblems()) {
    const Result result = solveWith(solver(), problem);
    expectOptimal(problem, result);
    EXPECT_EQ(diagnosticText(result, "ipopt_status"), "Solve_Succeeded") << result.message;
    EXPECT_GT(result.summary.iterations.value(), 0);
  }
}

TEST(ExactLength, NoLongerThanCompositeAndStationaryOnCorpus) {
  const auto problems = testing::corpusProblems();
  for (const Problem& problem : problems) expectOptimal(problem, solveWith(solver(), problem));
}

TEST(ExactLength, CollinearPosesGiveTheChord) {
  for (int dim : {2, 3}) {
    Problem problem = dim == 2 ? testing::poseProblem("collinear2", 7, testing::point(1, 1), 45, 0,
                                                      testing::point(4, 4), 45, 0)
                               : testing::poseProblem("collinear3", 6, testing::point(0, 0, 0), 0,
                                                      0, testing::point(5, 0, 0), 0, 0);
    const Result result = solveWith(solver(), problem);
    ASSERT_TRUE(result.ok()) << result.message;
    testing::expectFixedPointsExact(problem, resultPoints(result));
    EXPECT_NEAR(adaptiveLength(resultPoints(result)), chord(problem), 1e-9 * chord(problem));
  }
}

TEST(ExactLength, ExactAndLimitedMemoryHessiansAgree) {
  for (const Problem& problem : {testing::testProblems()[0], testing::testProblems()[3]}) {
    const Result exact = solveWith(solver(), problem);
    const Result quasi = solveWith(solver(), problem, {{"hessian", std::string("limited-memory")}});
    ASSERT_TRUE(exact.ok()) << exact.message;
    ASSERT_TRUE(quasi.ok()) << quasi.message;
    const double a = adaptiveLength(resultPoints(exact));
    const double b = adaptiveLength(resultPoints(quasi));
    EXPECT_NEAR(a, b, 1e-10 * a) << problem.name;
  }
}

TEST(ExactLength, LinearAndCompositeStartsReachTheSameOptimum) {
  for (const Problem& problem : {testing::testProblems()[0], testing::testProblems()[1]}) {
    const Result linear = solveWith(solver(), problem, {{"init", std::string("linear")}});
    const Result composite = solveWith(solver(), problem, {{"init", std::string("composite")}});
    ASSERT_TRUE(linear.ok()) << linear.message;
    ASSERT_TRUE(composite.ok()) << composite.message;
    EXPECT_EQ(diagnosticText(composite, "init"), "composite");
    const double a = adaptiveLength(resultPoints(linear));
    const double b = adaptiveLength(resultPoints(composite));
    EXPECT_NEAR(a, b, 1e-10 * a) << problem.name;
  }
}

TEST(ExactLength, MaxIterationsIsHonoured) {
  const Problem problem = testing::testProblems()[1];
  const Result result = solveWith(solver(), problem, {{"max_iterations", 1.0}});
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(diagnosticText(result, "ipopt_status"), "Maximum_Iterations_Exceeded");
  EXPECT_LE(result.summary.iterations.value(), 1);
  EXPECT_GT(result.summary.evaluations.value(), 0);
  EXPECT_EQ(result.summary.path_kind, PathKind::kLastIterate);
  ASSERT_FALSE(result.path.empty());
  testing::expectFixedPointsExact(problem, resultPoints(result));
  EXPECT_NE(result.message.find("last iterate"), std::string::npos) << result.message;
}

TEST(ExactLength, MaxTimeIsHonoured) {
  const Problem problem = testing::testProblems()[2];
  const Result result = solveWith(solver(), problem, {{"max_time_s", 1e-9}});
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
  // Stopped by the wall-clock deadline in the intermediate callback, not by Ipopt's CPU timer.
  EXPECT_EQ(diagnosticText(result, "ipopt_status"), "User_Requested_Stop");
  EXPECT_NE(result.message.find("wall clock"), std::string::npos) << result.message;
  EXPECT_EQ(result.summary.path_kind, PathKind::kLastIterate);
}

TEST(ExactLength, Deterministic) {
  for (const Problem& problem : testing::testProblems()) {
    testing::expectIdenticalResults(solveWith(solver(), problem), solveWith(solver(), problem));
  }
}

TEST(ExactLength, InvalidProblemIsAnErrorNotACrash) {
  Problem problem = testing::testProblems()[0];
  problem.degree = 21;
  const Result result = solveWith(solver(), problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("degree"), std::string::npos) << result.message;
}

TEST(ExactLength, NonFiniteInputBecomesAStatus) {
  Problem problem = testing::testProblems()[1];
  problem.start.position(2) = std::numeric_limits<double>::infinity();
  const Result result = solveWith(solver(), problem);
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.status, SolveStatus::kInternalError) << result.message;
}

}  // namespace
}  // namespace smoothbench
