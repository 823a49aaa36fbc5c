#include "solvers/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

namespace smoothbench {
namespace {

double applyRule(const QuadratureRule& rule, double (*f)(double, int), int k) {
  double sum = 0.0;
  for (size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * f(rule.nodes[i], k);
  return sum;
}

double power(double t, int k) {
  return std::pow(t, k);
}

TEST(GaussLegendreRule, FivePointNodesAndWeightsMatchClosedForm) {
  // On [−1, 1]: 0, ±⅓√(5 ∓ 2√(10/7)); weights 128/225, (322 ± 13√70)/900. Mapped to [0, 1].
  const QuadratureRule& rule = gaussLegendreRule(5, 1);
  ASSERT_EQ(rule.nodes.size(), 5u);
  const double inner = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double outer = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double expected_nodes[5] = {(1 - outer) / 2, (1 - inner) / 2, 0.5, (1 + inner) / 2,
                                    (1 + outer) / 2};
  const double w_inner = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double w_outer = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double expected_weights[5] = {w_outer / 2, w_inner / 2, 128.0 / 450.0, w_inner / 2,
                                      w_outer / 2};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(rule.nodes[i], expected_nodes[i], 1e-15);
    EXPECT_NEAR(rule.weights[i], expected_weights[i], 1e-15);
  }
}

TEST(GaussLegendreRule, ExactUpToDegreeTwoPointsMinusOne) {
  for (int points : {1, 2, 3, 7, 12, 20, 32}) {
    for (int intervals : {1, 3}) {
      const QuadratureRule& rule = gaussLegendreRule(points, intervals);
      ASSERT_EQ(rule.nodes.size(), static_cast<size_t>(points * intervals));
      double weight_sum = 0.0;
      for (size_t i = 0; i < rule.nodes.size(); ++i) {
        weight_sum += rule.weights[i];
        EXPECT_GT(rule.nodes[i], 0.0);
        EXPECT_LT(rule.nodes[i], 1.0);
        EXPECT_GT(rule.weights[i], 0.0);
        if (i > 0) {
          EXPECT_LT(rule.nodes[i - 1], rule.nodes[i]);
        }
      }
      EXPECT_NEAR(weight_sum, 1.0, 1e-14);
      for (int k = 0; k <= 2 * points - 1; ++k) {
        EXPECT_NEAR(applyRule(rule, power, k), 1.0 / (k + 1), 2e-15)
            << "points " << points << " intervals " << intervals << " degree " << k;
      }
    }
    // Degree 2·points is not integrated exactly by a single panel: the rule has no spare degree.
    if (points <= 7) {
      const double error =
          applyRule(gaussLegendreRule(points, 1), power, 2 * points) - 1.0 / (2 * points + 1);
      EXPECT_GT(std::abs(error), 1e-14) << points;
    }
  }
}

TEST(GaussLegendreRule, CachedAndThreadSafe) {
  const QuadratureRule* first = &gaussLegendreRule(17, 5);
  EXPECT_EQ(first, &gaussLegendreRule(17, 5));
  std::vector<const QuadratureRule*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&seen, i] { seen[i] = &gaussLegendreRule(23, 2 + i % 2); });
  }
  for (auto& thread : threads) thread.join();
  for (int i = 0; i < 8; ++i) EXPECT_EQ(seen[i], seen[i % 2]);
  EXPECT_NE(seen[0], seen[1]);
}

TEST(GaussKronrod, SinglePanelExactForPolynomialsOfDegree22) {
  // One panel (max_subintervals = 1): K15 is exact to degree 22, so the value is the exact one.
  const auto estimate = integrateAdaptive([](double t) { return std::pow(t, 22) - 3.0 * t * t; },
                                          0.0, 1.0, 1e-14, 0.0, 1);
  EXPECT_EQ(estimate.evaluations, 15);
  EXPECT_NEAR(estimate.value, 1.0 / 23.0 - 1.0, 1e-15);
  // G7 is exact to degree 13, so |G7 − K15| vanishes for t^13 and not for t^14.
  const auto degree13 = integrateAdaptive([](double t) { return std::pow(t, 13); }, 0, 1, 0, 0, 1);
  const auto degree14 = integrateAdaptive([](double t) { return std::pow(t, 14); }, 0, 1, 0, 0, 1);
  EXPECT_LT(degree13.error_estimate, 1e-16);
  EXPECT_GT(degree14.error_estimate, 1e-12);
}

TEST(GaussKronrod, EmbeddedGaussRuleExactToDegree13OnAnyInterval) {
  // The hard-coded G7 nodes/weights inside the K15 table: with every degree 0..13 present, a
  // wrong constant would show as a G7−K15 difference (and K15 being exact, as a value error).
  const auto estimate = integrateAdaptive(
      [](double t) {
        double sum = 0.0;
        for (int k = 0; k <= 13; ++k) sum += (k + 1) * std::pow(t, k);
        return sum;
      },
      -0.3, 1.7, 0, 0, 1);
  double exact = 0.0;
  for (int k = 0; k <= 13; ++k) exact += std::pow(1.7, k + 1) - std::pow(-0.3, k + 1);
  EXPECT_NEAR(estimate.value, exact, 1e-12 * std::abs(exact));
  EXPECT_LT(estimate.error_estimate, 1e-12 * std::abs(exact));
}

TEST(GaussKronrod, AdaptiveReachesToleranceOnHardIntegrands) {
  struct Case {
    double (*f)(double);
    double a, b, exact;
  };
  const Case cases[] = {
      {[](double x) { return std::exp(x); }, 0.0, 1.0, std::exp(1.0) - 1.0},
      {[](double x) { return 1.0 / (1.0 + 25.0 * x * x); }, -1.0, 1.0, 0.4 * std::atan(5.0)},
      {[](double x) { return std::sqrt(x); }, 0.0, 1.0, 2.0 / 3.0},
      {[](double x) { return std::log(x); }, 0.0, 1.0, -1.0},
      {[](double x) { return std::sin(50.0 * x); }, 0.0, 1.0, (1.0 - std::cos(50.0)) / 50.0},
  };
  for (const Case& c : cases) {
    const auto estimate = integrateAdaptive(c.f, c.a, c.b, 1e-13, 0.0, 1000);
    const double error = std::abs(estimate.value - c.exact);
    EXPECT_LT(error, 1e-12 * std::abs(c.exact)) << c.exact;
    // The |G7 − K15| estimate is conservative: it bounds the actual error.
    EXPECT_GE(estimate.error_estimate + 1e-16, error);
  }
}

TEST(GaussKronrod, ReversedAndEmptyIntervals) {
  const auto forward = integrateAdaptive([](double x) { return x * x; }, 0.0, 2.0);
  const auto backward = integrateAdaptive([](double x) { return x * x; }, 2.0, 0.0);
  EXPECT_NEAR(forward.value, 8.0 / 3.0, 1e-15);
  EXPECT_NEAR(backward.value, -8.0 / 3.0, 1e-15);
  const auto empty = integrateAdaptive([](double x) { return x; }, 1.0, 1.0);
  EXPECT_EQ(empty.value, 0.0);
  EXPECT_EQ(empty.evaluations, 0);
}

}  // namespace
}  // namespace smoothbench
