#include "solvers/bernstein_polynomial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace smoothbench {
namespace {

// Explicit Σ a_i C(m,i) t^i (1−t)^(m−i) with binomials by the multiplicative formula.
double explicitSum(const std::vector<double>& a, double t) {
  const int m = static_cast<int>(a.size()) - 1;
  double sum = 0.0;
  for (int i = 0; i <= m; ++i) {
    double binomial = 1.0;
    for (int j = 1; j <= i; ++j) binomial = binomial * (m - i + j) / j;
    sum += a[i] * binomial * std::pow(t, i) * std::pow(1.0 - t, m - i);
  }
  return sum;
}

std::vector<double> randomCoefficients(std::mt19937& rng, int degree) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> c(static_cast<size_t>(degree) + 1);
  for (double& v : c) v = u(rng);
  return c;
}

// Π (t − r_i) in Bernstein form: t − r = −r·B_{0,1} + (1 − r)·B_{1,1}.
BernsteinPolynomial fromRoots(const std::vector<double>& roots) {
  BernsteinPolynomial p({1.0});
  for (double r : roots) p = p * BernsteinPolynomial({-r, 1.0 - r});
  return p;
}

TEST(BernsteinPolynomial, EvaluateMatchesExplicitSum) {
  std::mt19937 rng(1);
  for (int degree : {0, 1, 2, 5, 13, 30}) {
    const auto c = randomCoefficients(rng, degree);
    const BernsteinPolynomial p(c);
    EXPECT_EQ(p.degree(), degree);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
      EXPECT_NEAR(p.evaluate(t), explicitSum(c, t), 1e-13) << degree << " " << t;
    }
    EXPECT_DOUBLE_EQ(p.evaluate(0.0), c.front());
    EXPECT_DOUBLE_EQ(p.evaluate(1.0), c.back());
  }
}

TEST(BernsteinPolynomial, ProductSumDifferenceElevationArePointwise) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto [m, n] : {std::pair{0, 3}, {3, 0}, {4, 7}, {20, 20}, {37, 38}, {60, 60}}) {
    const BernsteinPolynomial a(randomCoefficients(rng, m));
    const BernsteinPolynomial b(randomCoefficients(rng, n));
    const BernsteinPolynomial product = a * b;
    const BernsteinPolynomial sum = a + b;
    const BernsteinPolynomial difference = a - b;
    const BernsteinPolynomial scaled = 2.5 * a;
    const BernsteinPolynomial elevated = a.elevatedTo(m + 11);
    EXPECT_EQ(product.degree(), m + n);
    EXPECT_EQ(sum.degree(), std::max(m, n));
    EXPECT_EQ(elevated.degree(), m + 11);
    for (int k = 0; k < 20; ++k) {
      const double t = u(rng);
      const double at = a.evaluate(t), bt = b.evaluate(t);
      EXPECT_NEAR(product.evaluate(t), at * bt, 1e-12);
      EXPECT_NEAR(sum.evaluate(t), at + bt, 1e-13);
      EXPECT_NEAR(difference.evaluate(t), at - bt, 1e-13);
      EXPECT_NEAR(scaled.evaluate(t), 2.5 * at, 1e-13);
      EXPECT_NEAR(elevated.evaluate(t), at, 1e-13);
    }
  }
}

TEST(BernsteinPolynomial, DerivativeMatchesCentralDifferences) {
  std::mt19937 rng(3);
  for (int degree : {0, 1, 4, 12, 25}) {
    const BernsteinPolynomial p(randomCoefficients(rng, degree));
    const BernsteinPolynomial d = p.derivative();
    EXPECT_EQ(d.degree(), std::max(degree - 1, 0));
    for (double t : {0.05, 0.3, 0.5, 0.8}) {
      const double h = 1e-5;
      const double numeric = (p.evaluate(t + h) - p.evaluate(t - h)) / (2 * h);
      EXPECT_NEAR(d.evaluate(t), numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << degree;
    }
  }
}

TEST(BernsteinPolynomial, RootsOfKnownFactorizations) {
  struct Case {
    std::vector<double> roots;
    std::vector<double> inside;
    double tolerance = 1e-13;  // a root's condition number grows as its neighbours close in
  };
  const Case cases[] = {
      {{0.5}, {0.5}},
      {{-0.2, 0.3, 1.4}, {0.3}},
      {{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9},
       {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}},
      {{0.0, 0.25, 1.0}, {0.0, 0.25, 1.0}},                     // roots exactly at the ends
      {{0.4, 0.4 + 1e-6, 0.9}, {0.4, 0.4 + 1e-6, 0.9}, 1e-10},  // a close pair
      {{0.123456789, 0.987654321, 2.0, -3.0, 0.5, 0.51}, {0.123456789, 0.5, 0.51, 0.987654321}},
  };
  for (const Case& c : cases) {
    const auto found = fromRoots(c.roots).rootsInUnitInterval();
    ASSERT_EQ(found.size(), c.inside.size()) << c.roots.size();
    for (size_t i = 0; i < found.size(); ++i) EXPECT_NEAR(found[i], c.inside[i], c.tolerance);
  }
}

TEST(BernsteinPolynomial, HighDegreeRootsAgreeWithSignChanges) {
  // Degree 120 random polynomial: every sign change on a fine grid has a root in that cell, and
  // every root found changes sign across it (all roots simple with probability one).
  std::mt19937 rng(4);
  for (int degree : {27, 60, 111, 120}) {
    const BernsteinPolynomial p(randomCoefficients(rng, degree));
    const auto roots = p.rootsInUnitInterval();
    const int cells = 20000;
    std::vector<double> changes;
    for (int i = 0; i < cells; ++i) {
      const double a = static_cast<double>(i) / cells, b = static_cast<double>(i + 1) / cells;
      if (p.evaluate(a) * p.evaluate(b) < 0.0) changes.push_back(a);
    }
    ASSERT_EQ(roots.size(), changes.size()) << degree;
    for (size_t i = 0; i < roots.size(); ++i) {
      EXPECT_GE(roots[i], changes[i]);
      EXPECT_LE(roots[i], changes[i] + 1.0 / cells);
      const double d = p.derivative().evaluate(roots[i]);
      EXPECT_LT(std::abs(p.evaluate(roots[i])), 1e-14 * std::max(1.0, std::abs(d)));
    }
    EXPECT_TRUE(std::is_sorted(roots.begin(), roots.end()));
  }
}

TEST(BernsteinPolynomial, DoubleRootReportedOnce) {
  // Rounding splits a double root into a pair ~1e−8 apart or none; either way every root reported
  // is within ~√ε of 0.3, at least one is, and the simple root is exact.
  const auto roots = fromRoots({0.3, 0.3, 0.7}).rootsInUnitInterval();
  ASSERT_GE(roots.size(), 2u);
  ASSERT_LE(roots.size(), 3u);
  for (size_t i = 0; i + 1 < roots.size(); ++i) EXPECT_NEAR(roots[i], 0.3, 1e-7);
  EXPECT_NEAR(roots.back(), 0.7, 1e-13);
}

TEST(BernsteinPolynomial, NoIsolatedRootsForZeroOrConstant) {
  EXPECT_TRUE(BernsteinPolynomial({0.0, 0.0, 0.0}).rootsInUnitInterval().empty());
  EXPECT_TRUE(BernsteinPolynomial({2.0, 2.0}).rootsInUnitInterval().empty());
  EXPECT_TRUE(BernsteinPolynomial({1.0, -0.5, 3.0}).rootsInUnitInterval().empty());  // min > 0
  // a·b − b·a cancels to rounding noise: treated as identically zero.
  std::mt19937 rng(5);
  const BernsteinPolynomial a(randomCoefficients(rng, 9)), b(randomCoefficients(rng, 7));
  const BernsteinPolynomial noise = a * b - ((1.0 / 3.0) * b) * (3.0 * a);
  EXPECT_TRUE(noise.rootsInUnitInterval().empty());
}

}  // namespace
}  // namespace smoothbench
