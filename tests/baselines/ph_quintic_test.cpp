// Tests of the PH quintic Hermite constructions (baselines/ph_hermite.hpp) and the ph-quintic
// solver. Reference values come from computations written here, independently of the code under
// test: Bernstein derivatives of the control points, and Gauss–Legendre quadrature of |P'| and of
// |P'×P''|²/|P'|⁵ with the square root (the code under test uses the polynomial σ instead).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <variant>

#include <Eigen/Geometry>

#include "baselines/ph_hermite.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {

std::unique_ptr<Solver> makePhQuinticSolver();  // baselines/ph_quintic.cpp

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// ---- independent reference computations ----

double binomial5(int i) {
  static constexpr std::array<double, 6> c{1, 5, 10, 10, 5, 1};
  return c[static_cast<size_t>(i)];
}

// P^(order)(t) of a quintic, by differentiating the Bernstein basis term by term:
// d/dt [t^i (1−t)^(5−i)] computed from the product rule, in 3 components (z = 0 in 2D).
Vector3d quinticDerivative(const ControlPoints& p, double t, int order) {
  // Monomial coefficients of each basis function, then differentiate the power series.
  Vector3d result = Vector3d::Zero();
  for (int i = 0; i <= 5; ++i) {
    // B_i(t) = C(5,i) Σ_j C(5−i, j) (−1)^j t^(i+j)
    double value = 0.0;
    for (int j = 0; j <= 5 - i; ++j) {
      const int power = i + j;
      if (power < order) continue;
      double falling = 1.0;
      for (int k = 0; k < order; ++k) falling *= power - k;
      double c = 1.0;  // C(5−i, j)
      for (int k = 0; k < j; ++k) c = c * (5 - i - k) / (k + 1);
      value += c * ((j % 2) ? -1.0 : 1.0) * falling * std::pow(t, power - order);
    }
    value *= binomial5(i);
    for (int d = 0; d < p.cols(); ++d) result[d] += value * p(i, d);
  }
  return result;
}

// Composite 20-point Gauss–Legendre rule on [0, 1] (64 pieces); nodes by Newton on P_20.
const QuadratureRule& referenceRule() {
  static const QuadratureRule rule = [] {
    constexpr int n = 20, intervals = 64;
    QuadratureRule r;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 50; ++it) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        x -= p1 / dp;
      }
      const double w = 2.0 / ((1.0 - x * x) * dp * dp);
      for (int j = 0; j < intervals; ++j) {
        const double h = 1.0 / intervals;
        r.nodes.push_back(j * h + 0.5 * h * (x + 1.0));
        r.weights.push_back(0.5 * h * w);
      }
    }
    return r;
  }();
  return rule;
}

template <class F>
double integrate(F f) {
  const QuadratureRule& rule = referenceRule();
  double sum = 0.0;
  for (size_t q = 0; q < rule.nodes.size(); ++q) sum += rule.weights[q] * f(rule.nodes[q]);
  return sum;
}

double referenceLength(const ControlPoints& p) {
  return integrate([&](double t) { return quinticDerivative(p, t, 1).norm(); });
}

double referenceBending(const ControlPoints& p) {
  return integrate([&](double t) {
    const Vector3d d1 = quinticDerivative(p, t, 1), d2 = quinticDerivative(p, t, 2);
    return d1.cross(d2).squaredNorm() / std::pow(d1.norm(), 5);
  });
}

Vector3d pointAt(const ControlPoints& p, double t) {
  return quinticDerivative(p, t, 0);
}
Vector3d lift(const Point& v) {
  Vector3d r = Vector3d::Zero();
  r.head(v.size()) = v;
  return r;
}

double maxSpeedCoefficient(const PhQuintic& c) {
  double m = 0.0;
  for (double s : c.speed) m = std::max(m, std::abs(s));
  return m;
}

void expectSpeedIsSigma(const PhQuintic& c) {
  const double tolerance = 1e-12 * maxSpeedCoefficient(c);
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    EXPECT_NEAR(quinticDerivative(c.points, t, 1).norm(), phSpeed(c, t), tolerance) << "t=" << t;
  }
}

void expectHermiteData(const PhQuintic& c, const Vector3d& p0, const Vector3d& d0,
                       const Vector3d& p5, const Vector3d& d1) {
  const double scale = std::max({1.0, d0.norm(), d1.norm(), (p5 - p0).norm()});
  EXPECT_LT((pointAt(c.points, 0.0) - p0).norm(), 1e-12 * scale);
  EXPECT_LT((pointAt(c.points, 1.0) - p5).norm(), 1e-12 * scale);
  EXPECT_LT((quinticDerivative(c.points, 0.0, 1) - d0).norm(), 1e-12 * scale);
  EXPECT_LT((quinticDerivative(c.points, 1.0, 1) - d1).norm(), 1e-12 * scale);
}

// ---- planar ----

struct PlanarCase {
  Vector2d p0, d0, p5, d1;
};

const PlanarCase kWorkedExample{
    {0.8, 1.4}, 5.0 * Vector2d(1.6, -0.6), {4.2, 3.6}, 5.0 * Vector2d(1.6, -0.6)};

std::vector<PlanarCase> planarCases() {
  std::vector<PlanarCase> cases{kWorkedExample};
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 10; ++i) {
    cases.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}});
  }
  return cases;
}

TEST(PlanarPhHermite, SpeedEqualsSigmaPolynomial) {
  for (const auto& c : planarCases()) {
    for (const auto& curve : planarPhHermite(c.p0, c.d0, c.p5, c.d1)) expectSpeedIsSigma(curve);
  }
}

TEST(PlanarPhHermite, MeetsHermiteData) {
  for (const auto& c : planarCases()) {
    for (const auto& curve : planarPhHermite(c.p0, c.d0, c.p5, c.d1)) {
      EXPECT_EQ(curve.points.rows(), 6);
      EXPECT_EQ(curve.points.cols(), 2);
      expectHermiteData(curve, lift(c.p0), lift(c.d0), lift(c.p5), lift(c.d1));
    }
  }
}

TEST(PlanarPhHermite, ClosedFormLengthEqualsQuadrature) {
  for (const auto& c : planarCases()) {
    for (const auto& curve : planarPhHermite(c.p0, c.d0, c.p5, c.d1)) {
      EXPECT_NEAR(curve.arc_length, referenceLength(curve.points), 1e-10 * curve.arc_length);
    }
  }
}

TEST(PlanarPhHermite, WorkedExampleFromAlgorithmsDoc) {
  const auto& c = kWorkedExample;
  const auto curves = planarPhHermite(c.p0, c.d0, c.p5, c.d1);
  int best = -1;
  double best_energy = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double energy = referenceBending(curves[i].points);
    if (best < 0 || energy < best_energy) {
      best = i;
      best_energy = energy;
    }
  }
  EXPECT_NEAR(curves[best].arc_length, 4.824164, 5e-7);
  EXPECT_NEAR(referenceLength(curves[best].points), 4.824164, 5e-7);
  EXPECT_NEAR(best_energy, 2.8257, 5e-5);
  // The other three are visibly worse (loops): the choice is not a near tie.
  for (int i = 0; i < 4; ++i) {
    if (i != best) {
      EXPECT_GT(referenceBending(curves[i].points), 1.5 * best_energy);
    }
  }
}

TEST(PhBendingEnergy, MatchesIndependentQuadrature) {
  for (const auto& c : planarCases()) {
    for (const auto& curve : planarPhHermite(c.p0, c.d0, c.p5, c.d1)) {
      const double reference = referenceBending(curve.points);
      const double fine = phBendingEnergy(curve, referenceRule());
      EXPECT_NEAR(fine, reference, 1e-9 * reference);
    }
  }
}

}  // namespace
}  // namespace smoothbench
