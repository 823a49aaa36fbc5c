#include "solvers/bezier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace smoothbench {
namespace {

ControlPoints randomPoints(std::mt19937& rng, int degree, int dim) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  ControlPoints p(degree + 1, dim);
  for (int i = 0; i <= degree; ++i)
    for (int c = 0; c < dim; ++c) p(i, c) = u(rng);
  return p;
}

double choose(int n, int k) {  // independent of bezier.cpp's binomial()
  return std::tgamma(n + 1.0) / (std::tgamma(k + 1.0) * std::tgamma(n - k + 1.0));
}

// d^k/dt^k of B_{i,n}(t) = C(n,i) t^i (1−t)^(n−i), by the Leibniz rule on the two factors.
double basisDerivative(int n, int i, int k, double t) {
  double sum = 0.0;
  for (int j = 0; j <= k; ++j) {
    // d^j t^i and d^(k−j) (1−t)^(n−i)
    if (j > i || k - j > n - i) continue;
    const double a = std::tgamma(i + 1.0) / std::tgamma(i - j + 1.0) * std::pow(t, i - j);
    const double b = std::tgamma(n - i + 1.0) / std::tgamma(n - i - (k - j) + 1.0) *
                     std::pow(1.0 - t, n - i - (k - j)) * ((k - j) % 2 == 0 ? 1.0 : -1.0);
    sum += choose(k, j) * a * b;
  }
  return choose(n, i) * sum;
}

Point explicitDerivative(const ControlPoints& p, double t, int k) {
  const int n = static_cast<int>(p.rows()) - 1;
  Point sum = Point::Zero(p.cols());
  for (int i = 0; i <= n; ++i) sum += basisDerivative(n, i, k, t) * p.row(i).transpose();
  return sum;
}

TEST(Bezier, EvaluationMatchesExplicitBernsteinSum) {
  std::mt19937 rng(1);
  for (int dim : {2, 3}) {
    for (int degree : {0, 1, 3, 6, 12, 20}) {
      const ControlPoints p = randomPoints(rng, degree, dim);
      const BezierCurve curve(p);
      EXPECT_EQ(curve.degree(), degree);
      EXPECT_EQ(curve.dim(), dim);
      for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        EXPECT_LT((curve.evaluate(t) - explicitDerivative(p, t, 0)).norm(), 1e-13)
            << degree << " " << t;
      }
    }
  }
}

TEST(Bezier, DerivativesOfAnyOrderMatchExplicitFormula) {
  std::mt19937 rng(2);
  for (int dim : {2, 3}) {
    for (int degree : {1, 3, 6, 10}) {
      const ControlPoints p = randomPoints(rng, degree, dim);
      const BezierCurve curve(p);
      for (int k = 1; k <= degree + 1; ++k) {
        for (double t : {0.0, 0.3, 0.8, 1.0}) {
          const Point expected = explicitDerivative(p, t, k);
          const double scale = std::max(1.0, expected.norm());
          EXPECT_LT((curve.derivative(t, k) - expected).norm(), 1e-11 * scale)
              << "degree " << degree << " order " << k << " t " << t;
          EXPECT_LT((curve.hodograph(k).evaluate(t) - expected).norm(), 1e-11 * scale);
        }
      }
      EXPECT_EQ(curve.hodograph(1).degree(), degree - 1);
      EXPECT_EQ(curve.derivative(0.4, degree + 1).norm(), 0.0);
    }
  }
}

TEST(Bezier, FirstDerivativeMatchesCentralDifferences) {
  std::mt19937 rng(3);
  const BezierCurve curve(randomPoints(rng, 7, 3));
  for (double t : {0.1, 0.45, 0.9}) {
    const double h = 1e-6;
    const Point numeric = (curve.evaluate(t + h) - curve.evaluate(t - h)) / (2 * h);
    EXPECT_LT((curve.derivative(t, 1) - numeric).norm(), 1e-7 * std::max(1.0, numeric.norm()));
    const Point numeric2 =
        (curve.evaluate(t + 1e-4) - 2 * curve.evaluate(t) + curve.evaluate(t - 1e-4)) / 1e-8;
    EXPECT_LT((curve.derivative(t, 2) - numeric2).norm(), 1e-4 * std::max(1.0, numeric2.norm()));
  }
}

TEST(Bezier, EndProperties) {
  std::mt19937 rng(4);
  for (int degree : {2, 3, 5, 9}) {
    const ControlPoints p = randomPoints(rng, degree, 2);
    const BezierCurve curve(p);
    const int n = degree;
    const Point p0 = p.row(0).transpose(), p1 = p.row(1).transpose(), p2 = p.row(2).transpose();
    const Point pn = p.row(n).transpose(), pn1 = p.row(n - 1).transpose(),
                pn2 = p.row(n - 2).transpose();
    EXPECT_LT((curve.evaluate(0) - p0).norm(), 1e-15);
    EXPECT_LT((curve.evaluate(1) - pn).norm(), 1e-15);
    EXPECT_LT((curve.startDerivative(1) - n * (p1 - p0)).norm(), 1e-13);
    EXPECT_LT((curve.endDerivative(1) - n * (pn - pn1)).norm(), 1e-13);
    EXPECT_LT((curve.startDerivative(2) - n * (n - 1) * (p2 - 2 * p1 + p0)).norm(), 1e-12);
    EXPECT_LT((curve.endDerivative(2) - n * (n - 1) * (pn - 2 * pn1 + pn2)).norm(), 1e-12);
    for (int k = 0; k <= n + 1; ++k) {
      const double scale = std::max(1.0, curve.derivative(0.0, k).norm());
      EXPECT_LT((curve.startDerivative(k) - curve.derivative(0.0, k)).norm(), 1e-11 * scale);
      EXPECT_LT((curve.endDerivative(k) - curve.derivative(1.0, k)).norm(), 1e-11 * scale);
    }
  }
}

TEST(Bezier, SplitReproducesBothHalves) {
  std::mt19937 rng(5);
  for (int dim : {2, 3}) {
    for (int degree : {1, 4, 11, 20}) {
      const BezierCurve curve(randomPoints(rng, degree, dim));
      for (double cut : {0.3, 0.5, 0.91}) {
        const auto [left, right] = curve.split(cut);
        EXPECT_EQ(left.degree(), degree);
        EXPECT_EQ(right.degree(), degree);
        for (double u : {0.0, 0.2, 0.6, 1.0}) {
          EXPECT_LT((left.evaluate(u) - curve.evaluate(cut * u)).norm(), 1e-13);
          EXPECT_LT((right.evaluate(u) - curve.evaluate(cut + (1 - cut) * u)).norm(), 1e-13);
          // Derivatives scale by the piece lengths (chain rule).
          EXPECT_LT((left.derivative(u, 1) - cut * curve.derivative(cut * u, 1)).norm(), 1e-11);
        }
      }
    }
  }
}

TEST(Bezier, ElevationKeepsTheCurve) {
  std::mt19937 rng(6);
  for (int degree : {0, 1, 5, 19}) {
    const BezierCurve curve(randomPoints(rng, degree, 3));
    const BezierCurve up = curve.elevated();
    EXPECT_EQ(up.degree(), degree + 1);
    for (double t : {0.0, 0.25, 0.6, 1.0}) {
      EXPECT_LT((up.evaluate(t) - curve.evaluate(t)).norm(), 1e-13);
      EXPECT_LT((up.derivative(t, 1) - curve.derivative(t, 1)).norm(), 1e-11);
    }
  }
}

TEST(Bezier, BinomialAndFallingFactorial) {
  EXPECT_EQ(binomial(20, 10), 184756.0);
  EXPECT_EQ(binomial(60, 30), 118264581564861424.0);
  EXPECT_EQ(binomial(5, 7), 0.0);
  EXPECT_EQ(binomial(5, -1), 0.0);
  EXPECT_EQ(fallingFactorial(6, 3), 120.0);
  EXPECT_EQ(fallingFactorial(6, 0), 1.0);
}

}  // namespace
}  // namespace smoothbench
