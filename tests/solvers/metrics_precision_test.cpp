// The harness's curve metrics against a 34-digit reference (tests/support/precise_reference.hpp):
// near-cusps in 2D and 3D at relative minimum speeds 1e−2 … 1e−14, exact cusps and stops,
// hairpins, curves 1e4 and 1e9 from the origin, exact lines, tiny and huge scales, degrees up to
// 20 and random ordinary curves. Each metric is either within its stated accuracy of the
// reference or carries an inaccuracy flag, and the flag is set exactly where the documented
// threshold (minimum speed below kResolvedSpeedRelative of the hodograph scale) says so.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solvers/curve_geometry.hpp"
#include "solvers/energy_matrices.hpp"
#include "solvers/exact_functionals.hpp"
#include "support/precise_reference.hpp"

namespace smoothbench {
namespace {

using testing::Real;
using testing::ReferenceMetrics;

enum class Expect {
  kFromReference,  // accurate when the reference's minimum speed is ≥ 1e−10 of H, else flagged
  kCusp,           // P' = 0 exactly: κmax = ∫κ² ds = +inf, not flagged
  kDegenerateStop  // P' = 0 with P'' ∥ P''': flagged
};

struct Case {
  std::string name;
  ControlPoints points;
  Expect expect = Expect::kFromReference;
};

ControlPoints rows(int dim, std::initializer_list<double> values) {
  const int count = static_cast<int>(values.size()) / dim;
  ControlPoints p(count, dim);
  int k = 0;
  for (double v : values) p(k / dim, k % dim) = v, ++k;
  return p;
}

ControlPoints elevated(const ControlPoints& p, int degree) {
  BezierCurve curve(p);
  while (curve.degree() < degree) curve = curve.elevated();
  return curve.controlPoints();
}

ControlPoints scaled(ControlPoints p, double factor) {
  p *= factor;
  return p;
}

ControlPoints translated(ControlPoints p, const std::vector<double>& offset) {
  for (int i = 0; i < p.rows(); ++i)
    for (int c = 0; c < p.cols(); ++c) p(i, c) += offset[c];
  return p;
}

// Coordinates on the grid k·2^−20 within a few units: sums with offsets up to 2^30 stay exact,
// so a translated curve is exactly the same curve.
ControlPoints randomDyadic(std::mt19937& rng, int degree, int dim) {
  std::uniform_int_distribution<int> u(-(1 << 20), 1 << 20);
  ControlPoints p(degree + 1, dim);
  for (int i = 0; i <= degree; ++i)
    for (int c = 0; c < dim; ++c) p(i, c) = std::ldexp(u(rng), -20) + (c == 0 ? 1.25 * i : 0.0);
  return p;
}

// A cubic with a near-cusp at t = ½: P'(½) = (¾δ, 0) (2D), (¾δ, 0, ¾δ) (3D); δ = 0 is a cusp.
ControlPoints nearCusp2d(double delta) {
  return rows(2, {0, 0, 1, 1, 0, 1, 1 + delta, 0});
}
ControlPoints nearCusp3d(double delta) {
  return rows(3, {0, 0, 0, 1, 1, 0.5, 0, 1, 1, 1 + delta, 0, -0.5 + delta});
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (int k : {2, 3, 4, 6, 8, 9, 10, 11, 12, 14}) {
    // δ = 1e−9 would put r ≈ 1.8e−10 too close to the 1e−10 threshold.
    const double delta = (k == 9 ? 3.0 : 1.0) * std::pow(10.0, -k);
    all.push_back({"near-cusp-2d-1e-" + std::to_string(k), nearCusp2d(delta)});
    all.push_back({"near-cusp-3d-1e-" + std::to_string(k), nearCusp3d(delta)});
  }
  for (double delta : {1e-4, 1e-8}) {
    for (int degree : {7, 20}) {
      all.push_back({"near-cusp-2d-deg" + std::to_string(degree) + "-" + std::to_string(delta),
                     elevated(nearCusp2d(delta), degree)});
      all.push_back({"near-cusp-3d-deg" + std::to_string(degree) + "-" + std::to_string(delta),
                     elevated(nearCusp3d(delta), degree)});
    }
  }
  all.push_back({"cusp-2d", nearCusp2d(0.0), Expect::kCusp});
  all.push_back({"cusp-3d", nearCusp3d(0.0), Expect::kCusp});
  // P'(t) = 3(1 − 3t)(1 + t, 2 − t): a cusp at t = ⅓, which no double represents.
  all.push_back({"cusp-at-third", rows(2, {0, 0, 1, 2, 1, 0.5, -3, -1.5}), Expect::kCusp});
  all.push_back({"stop-at-start-3d", rows(3, {0, 0, 0, 0, 0, 0, 1, 1, 0, 2, 0, 1}), Expect::kCusp});
  all.push_back(
      {"stop-at-end-2d-deg5", rows(2, {0, 0, 1, 0, 2, 1, 3, 3, 2, 4, 2, 4}), Expect::kCusp});
  // (12τ², 16τ⁴), τ = t − ½: the parabola y = x²/9 run in and back out; κ(½) = 2/9 is bounded.
  all.push_back(
      {"reversal-stop", rows(2, {3, 1, 0, -1, -1, 1, 0, -1, 3, 1}), Expect::kDegenerateStop});
  all.push_back({"hairpin-1e-3", rows(2, {0, 0, 5, 0, 5, 0.01, 0, 0.01})});
  all.push_back({"hairpin-1e-6", rows(2, {0, 0, 5, 0, 5, 1e-5, 0, 1e-5})});
  all.push_back({"hairpin-3d", rows(3, {0, 0, 0, 5, 0, 1, 5, 0.002, 1, 0, 0.002, 0})});
  all.push_back({"line-uneven-2d", rows(2, {0, 0, 0.1875, -0.25, 1.6875, -2.25, 1.734375, -2.3125,
                                            2.625, -3.5, 3, -4})});
  all.push_back(
      {"line-uneven-3d", rows(3, {0, 0, 0, 0.125, -0.0625, 0.125, 1.5, -0.75, 1.5, 2, -1, 2})});
  // s = 0, 1, −½, ½ along (2, 1): the curve reverses twice (two stops on a straight line).
  all.push_back({"line-reversing", rows(2, {0, 0, 2, 1, -1, -0.5, 1, 0.5})});
  all.push_back({"tiny-near-cusp", scaled(nearCusp2d(std::ldexp(1.0, -14)), std::ldexp(1.0, -30))});
  std::mt19937 rng(20250609);
  for (int degree : {3, 5, 8, 12, 16, 20}) {
    for (int dim : {2, 3}) {
      all.push_back({"random-" + std::to_string(dim) + "d-deg" + std::to_string(degree),
                     randomDyadic(rng, degree, dim)});
    }
  }
  all.push_back({"tiny-random", scaled(randomDyadic(rng, 6, 3), std::ldexp(1.0, -30))});
  all.push_back({"huge-random", scaled(randomDyadic(rng, 6, 2), std::ldexp(1.0, 30))});
  return all;
}

// (n!/(n−k)!)² max_i |Δ^k p_i|², an upper bound of E_k: the scale its error is measured against.
double energyScale(const ControlPoints& p, int k) {
  const int n = static_cast<int>(p.rows()) - 1;
  if (k > n) return 0.0;
  ControlPoints d = p;
  for (int level = 1; level <= k; ++level)
    for (int i = 0; i + level <= n; ++i) d.row(i) = d.row(i + 1) - d.row(i);
  double largest = 0.0;
  for (int i = 0; i + k <= n; ++i) largest = std::max(largest, d.row(i).squaredNorm());
  return std::pow(fallingFactorial(n, k), 2) * largest;
}

double toDouble(const Real& x) {
  return static_cast<double>(x);
}

void expectClose(double value, const Real& reference, double tolerance, const std::string& what) {
  const double ref = toDouble(reference);
  EXPECT_NEAR(value, ref, tolerance * std::abs(ref)) << what;
}

// Checks one curve against its reference; `flag_expected` as decided by the case.
void checkCurve(const Case& c) {
  SCOPED_TRACE(c.name);
  const BezierCurve curve(c.points);
  const ReferenceMetrics ref = testing::referenceMetrics(c.points);
  const testing::ReferenceCurve ref_curve(c.points);
  const CurveExtremum peak = maxCurvature(curve);
  const CurveIntegral bending = bendingEnergy(curve);
  const CurveIntegral turning = totalCurvature(curve);
  const CurveIntegral length = arcLength(curve);
  ASSERT_FALSE(std::isnan(peak.value));
  ASSERT_FALSE(std::isnan(bending.value));
  ASSERT_FALSE(std::isnan(turning.value));
  ASSERT_FALSE(std::isnan(length.value));

  // Length and the internal energies are accurate everywhere, cusps included.
  expectClose(length.value, ref.length, 1e-12, "length");
  EXPECT_EQ(length.inaccuracy, "");
  for (int k = 1; k <= 3; ++k) {
    const double energy = internalEnergy(c.points, k);
    EXPECT_GE(energy, 0.0) << "E" << k;
    EXPECT_NEAR(energy, toDouble(ref.e[k - 1]), 1e-14 * energyScale(c.points, k)) << "E" << k;
  }
  const double min_speed = minSpeed(curve).value;
  EXPECT_NEAR(min_speed, toDouble(ref.min_relative_speed * ref_curve.speedScale()),
              1e-6 * min_speed + 1e-17 * toDouble(ref_curve.speedScale()));

  const double relative_speed = toDouble(ref.min_relative_speed);
  if (ref.max_curvature * ref.length < 1e-25) {  // a straight line (up to the reference's rounding)
    ASSERT_EQ(c.expect, Expect::kFromReference);
    EXPECT_EQ(peak.value, 0.0);
    EXPECT_EQ(bending.value, 0.0);
    EXPECT_EQ(turning.value, 0.0);
    EXPECT_EQ(peak.inaccuracy + bending.inaccuracy + turning.inaccuracy, "");
    return;
  }
  switch (c.expect) {
    case Expect::kCusp:
      ASSERT_LT(relative_speed, 1e-20) << "the case is meant to have P' = 0 exactly";
      EXPECT_TRUE(std::isinf(peak.value) && peak.value > 0);
      EXPECT_TRUE(std::isinf(bending.value) && bending.value > 0);
      EXPECT_EQ(peak.inaccuracy, "");
      EXPECT_EQ(bending.inaccuracy, "");
      expectClose(turning.value, ref.total_curvature, 1e-6, "total curvature");
      EXPECT_EQ(turning.inaccuracy, "");
      return;
    case Expect::kDegenerateStop:
      ASSERT_LT(relative_speed, 1e-20);
      EXPECT_NE(peak.inaccuracy.find("parallel"), std::string::npos) << peak.inaccuracy;
      EXPECT_NE(bending.inaccuracy.find("parallel"), std::string::npos) << bending.inaccuracy;
      EXPECT_NE(turning.inaccuracy.find("parallel"), std::string::npos) << turning.inaccuracy;
      return;
    case Expect::kFromReference:
      break;
  }
  // Keep the cases clear of the threshold, where the code's own estimate of r decides.
  ASSERT_TRUE(relative_speed > 2 * kResolvedSpeedRelative ||
              relative_speed < 0.5 * kResolvedSpeedRelative)
      << relative_speed;
  if (relative_speed < kResolvedSpeedRelative) {
    for (const std::string* flag : {&peak.inaccuracy, &bending.inaccuracy, &turning.inaccuracy}) {
      EXPECT_NE(flag->find("near-cusp"), std::string::npos) << *flag;
    }
    EXPECT_TRUE(std::isfinite(peak.value) && peak.value > 0);
    EXPECT_TRUE(std::isfinite(bending.value) && bending.value > 0);
    return;
  }
  EXPECT_EQ(peak.inaccuracy, "");
  EXPECT_EQ(bending.inaccuracy, "");
  EXPECT_EQ(turning.inaccuracy, "");
  // Ordinary curves are held to far more than the promised 1e−6.
  const double tolerance = relative_speed >= 1e-3 ? 1e-10 : kMetricRelativeAccuracy;
  expectClose(peak.value, ref.max_curvature, tolerance, "max curvature");
  // The reported t is where κ is that large (two equal peaks make t itself ambiguous).
  expectClose(toDouble(ref_curve.curvature(Real(peak.t))), ref.max_curvature, tolerance,
              "curvature at the reported t");
  expectClose(bending.value, ref.bending_energy, tolerance, "bending energy");
  expectClose(turning.value, ref.total_curvature, tolerance, "total curvature");
}

TEST(MetricsPrecision, EveryCaseAccurateOrFlagged) {
  for (const Case& c : cases()) checkCurve(c);
}

TEST(MetricsPrecision, TheAuditsNearCuspIsResolved) {
  // The audit's example: true κmax 1.07e19 at t = ½, ∫κ² ds ~1e19 (previously 3.0e10 at
  // t = 0.50000009 and 8.4).
  const ControlPoints p = rows(2, {0, 0, 1, 1, 0, 1, 1.000000001, 0});
  const ReferenceMetrics ref = testing::referenceMetrics(p);
  const CurveExtremum peak = maxCurvature(BezierCurve(p));
  EXPECT_GT(toDouble(ref.max_curvature), 1e19);
  expectClose(peak.value, ref.max_curvature, kMetricRelativeAccuracy, "max curvature");
  EXPECT_NEAR(peak.t, 0.5, 1e-12);
  expectClose(bendingEnergy(BezierCurve(p)).value, ref.bending_energy, kMetricRelativeAccuracy,
              "bending energy");
}

TEST(MetricsPrecision, TranslationChangesNothing) {
  // The same curves 1e4 and 1e9 from the origin (translations exact on the dyadic grid).
  std::mt19937 rng(77);
  for (int trial = 0; trial < 6; ++trial) {
    const int dim = 2 + trial % 2;
    const ControlPoints base = trial < 4 ? randomDyadic(rng, 4 + 3 * trial, dim)
                                         : (dim == 2 ? nearCusp2d(std::ldexp(1.0, -20))
                                                     : nearCusp3d(std::ldexp(1.0, -20)));
    for (double offset : {1e4, 1e9}) {
      const ControlPoints moved = translated(base, {offset, -offset, 0.5 * offset});
      SCOPED_TRACE(std::to_string(trial) + " offset " + std::to_string(offset));
      for (int k = 1; k <= 3; ++k) {
        EXPECT_NEAR(internalEnergy(moved, k), internalEnergy(base, k),
                    1e-11 * energyScale(base, k));
      }
      const BezierCurve a(base), b(moved);
      EXPECT_EQ(maxCurvature(a).value, maxCurvature(b).value);
      EXPECT_EQ(bendingEnergy(a).value, bendingEnergy(b).value);
      EXPECT_EQ(totalCurvature(a).value, totalCurvature(b).value);
      EXPECT_EQ(arcLength(a).value, arcLength(b).value);
    }
  }
}

TEST(MetricsPrecision, ExactLinesHaveNonNegativeEnergiesAndZeroCurvature) {
  // Collinear with uneven spacing, far from the origin: E3 once came out as −9.3e−10.
  const ControlPoints line =
      translated(rows(2, {0, 0, 0.0625, 0.0625, 0.5, 0.5, 0.515625, 0.515625, 0.875, 0.875, 1, 1}),
                 {1e4, 1e4});
  for (int k = 1; k <= 4; ++k) EXPECT_GE(internalEnergy(line, k), 0.0) << k;
  const BezierCurve curve(line);
  EXPECT_EQ(maxCurvature(curve).value, 0.0);
  EXPECT_EQ(bendingEnergy(curve).value, 0.0);
  EXPECT_EQ(totalCurvature(curve).value, 0.0);
  EXPECT_NEAR(arcLength(curve).value, std::sqrt(2.0), 1e-15);
  // Uniform spacing: P' constant, so E2 = E3 = 0 exactly.
  const ControlPoints uniform =
      translated(rows(3, {0, 0, 0, 1, 2, 3, 2, 4, 6, 3, 6, 9}), {1e9, -1e9, 1e9});
  EXPECT_EQ(internalEnergy(uniform, 2), 0.0);
  EXPECT_EQ(internalEnergy(uniform, 3), 0.0);
  EXPECT_NEAR(internalEnergy(uniform, 1), 9.0 * 14.0, 1e-12);
}

}  // namespace
}  // namespace smoothbench
