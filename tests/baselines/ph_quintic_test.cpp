// Tests of the PH quintic Hermite constructions (baselines/ph_hermite.hpp) and the ph-quintic
// solver. Reference values come from computations written here, independently of the code under
// test: Bernstein derivatives of the control points, and Gauss–Legendre quadrature of |P'| and of
// |P'×P''|²/|P'|⁵ with the square root (the code under test uses the polynomial σ instead).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <variant>

#include <Eigen/Geometry>

#include "baselines/builtin_solvers.hpp"
#include "baselines/ph_hermite.hpp"
#include "solvers/quadrature.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench {

namespace {

using testing::point;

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

// ---- spatial ----

struct SpatialCase {
  Vector3d p0, d0, p5, d1;
  double phi0, phi1, phi2;
};

std::vector<SpatialCase> spatialCases() {
  std::vector<SpatialCase> cases;
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> u(-3.0, 3.0), angle(-4.0, 4.0);
  auto v = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 10; ++i)
    cases.push_back({v(), v(), v(), v(), angle(rng), angle(rng), angle(rng)});
  // λ = −1 exactly (d0 against the chord) and within 1e-7 rad of it, where Sol(d, φ) is singular
  // without the rotated chart.
  cases.push_back({{0, 0, 0}, {-2, 0, 0}, {5, 0, 0}, {1, 1, 0}, 0.3, 1.1, -0.4});
  cases.push_back({{1, 2, 3}, {-2, 2e-7, -1e-7}, {6, 2, 3}, {-3, 0, 0}, 0.0, 2.0, 1.0});
  cases.push_back({{0, 0, 0}, {-1, 1e-3, 0}, {4, 0, 0}, {0, 0, 2}, 0.0, 0.0, 0.0});
  return cases;
}

PhQuintic build(const SpatialCase& c, double shift = 0.0) {
  return spatialPhHermite(c.p0, c.d0, c.p5, c.d1, c.phi0 + shift, c.phi1 + shift, c.phi2 + shift);
}

TEST(SpatialPhHermite, HodographIsPythagorean) {
  for (const auto& c : spatialCases()) {
    const PhQuintic curve = build(c);
    const double scale = maxSpeedCoefficient(curve);
    for (int k = 0; k <= 200; ++k) {
      const double t = k / 200.0;
      const double sigma = phSpeed(curve, t);
      EXPECT_NEAR(quinticDerivative(curve.points, t, 1).squaredNorm(), sigma * sigma,
                  1e-12 * scale * scale);
    }
    expectSpeedIsSigma(curve);
  }
}

TEST(SpatialPhHermite, MeetsHermiteData) {
  for (const auto& c : spatialCases()) {
    const PhQuintic curve = build(c);
    ASSERT_EQ(curve.points.rows(), 6);
    ASSERT_EQ(curve.points.cols(), 3);
    ASSERT_TRUE(curve.points.allFinite());
    expectHermiteData(curve, c.p0, c.d0, c.p5, c.d1);
  }
}

TEST(SpatialPhHermite, ClosedFormLengthEqualsQuadrature) {
  for (const auto& c : spatialCases()) {
    const PhQuintic curve = build(c);
    EXPECT_NEAR(curve.arc_length, referenceLength(curve.points), 1e-10 * curve.arc_length);
  }
}

TEST(SpatialPhHermite, CommonShiftOfTheThreeAnglesLeavesTheCurveUnchanged) {
  for (const auto& c : spatialCases()) {
    const PhQuintic curve = build(c);
    const double scale = curve.points.cwiseAbs().maxCoeff();
    for (double shift : {0.7, -2.0, 3.1}) {
      EXPECT_LT((build(c, shift).points - curve.points).cwiseAbs().maxCoeff(), 1e-12 * scale);
    }
    // ...while changing one angle alone does change it (two angles really are free).
    SpatialCase other = c;
    other.phi1 += 0.7;
    EXPECT_GT((build(other).points - curve.points).cwiseAbs().maxCoeff(), 1e-6 * scale);
  }
}

// ---- the solver ----

Problem makeProblem(int dim, const Point& p0, double yaw0, double pitch0, const Point& p5,
                    double yaw5, double pitch5) {
  Problem problem;
  problem.name = "ph-test";
  problem.dim = dim;
  problem.degree = 6;  // deliberately not 5: the PH quintic is degree 5 regardless
  problem.start.position = p0;
  problem.start.yaw_deg = yaw0;
  problem.start.pitch_deg = pitch0;
  problem.goal.position = p5;
  problem.goal.yaw_deg = yaw5;
  problem.goal.pitch_deg = pitch5;
  return problem;
}

Problem planarProblem() {
  return makeProblem(2, point({0, 0}), 30, 0, point({10, 4}), -20, 0);
}
Problem spatialProblem() {
  return makeProblem(3, point({0, 0, 0}), 0, 10, point({10, 5, 3}), 60, -5);
}

Result solve(const Problem& problem, const ParamSettings& settings) {
  const auto solver = makePhQuinticSolver();
  auto params = resolveParams(solver->parameters(), settings);
  EXPECT_TRUE(params.ok()) << params.error();
  return solver->solve(problem, *params);
}

const ControlPoints& pointsOf(const Result& result) {
  return std::get<BezierSegment>(result.path.segments.at(0)).curve.controlPoints();
}

double diagnosticNumber(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (value == nullptr) return std::nan("");
  if (const auto* d = std::get_if<double>(value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(value)) return static_cast<double>(*i);
  return std::nan("");
}

void expectExactPoses(const Problem& problem, const Result& result) {
  ASSERT_EQ(result.path.segments.size(), 1u);
  const ControlPoints& p = pointsOf(result);
  ASSERT_EQ(p.rows(), 6);
  ASSERT_EQ(p.cols(), problem.dim);
  EXPECT_LT((pointAt(p, 0.0) - lift(problem.start.position)).norm(), 1e-9);
  EXPECT_LT((pointAt(p, 1.0) - lift(problem.goal.position)).norm(), 1e-9);
  const Vector3d u0 =
      lift(headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim));
  const Vector3d u1 =
      lift(headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim));
  EXPECT_LT((quinticDerivative(p, 0.0, 1).normalized() - u0).norm(), 1e-9);
  EXPECT_LT((quinticDerivative(p, 1.0, 1).normalized() - u1).norm(), 1e-9);
}

TEST(PhQuinticSolver, WorkedExampleInHermiteMode) {
  const Vector2d d = 5.0 * Vector2d(1.6, -0.6);
  const double yaw = std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
  Problem problem = makeProblem(2, point({0.8, 1.4}), yaw, 0, point({4.2, 3.6}), yaw, 0);
  problem.start.speed = d.norm();
  problem.goal.speed = d.norm();
  const Result result = solve(problem, {{"mode", std::string("hermite")}});
  ASSERT_TRUE(result.ok()) << result.message;
  expectExactPoses(problem, result);
  EXPECT_NEAR(diagnosticNumber(result, "closed_form_length"), 4.824164, 5e-7);
  EXPECT_NEAR(referenceBending(pointsOf(result)), 2.8257, 5e-5);
  EXPECT_NEAR(result.summary.objective.value(), referenceBending(pointsOf(result)), 1e-6);
}

TEST(PhQuinticSolver, BothModesReturnExactPosesIn2DAnd3D) {
  for (const Problem& problem : {planarProblem(), spatialProblem()}) {
    for (const char* mode : {"hermite", "optimized"}) {
      SCOPED_TRACE(std::string(mode) + " dim " + std::to_string(problem.dim));
      const Result result = solve(problem, {{"mode", std::string(mode)}});
      ASSERT_TRUE(result.ok()) << result.message;
      expectExactPoses(problem, result);
      EXPECT_NEAR(diagnosticNumber(result, "closed_form_length"), referenceLength(pointsOf(result)),
                  1e-9 * referenceLength(pointsOf(result)));
    }
  }
}

TEST(PhQuinticSolver, OptimizedBendsNoMoreThanHermite) {
  for (const Problem& problem : {planarProblem(), spatialProblem()}) {
    SCOPED_TRACE("dim " + std::to_string(problem.dim));
    const Result hermite = solve(problem, {{"mode", std::string("hermite")}});
    const Result optimized = solve(problem, {{"mode", std::string("optimized")}});
    ASSERT_TRUE(hermite.ok() && optimized.ok()) << hermite.message << " / " << optimized.message;
    const double e_hermite = referenceBending(pointsOf(hermite));
    const double e_optimized = referenceBending(pointsOf(optimized));
    EXPECT_LE(e_optimized, e_hermite * (1.0 + 1e-9));
    EXPECT_GT(optimized.summary.evaluations.value(), 1);
  }
}

TEST(PhQuinticSolver, HeadingAgainstTheChordIn3D) {
  // λ = −1 for the start derivative in the chord frame: the rotated chart must take over.
  const Problem problem = makeProblem(3, point({0, 0, 0}), 180, 0, point({10, 0, 0}), 0, 0);
  for (const char* mode : {"hermite", "optimized"}) {
    const Result result = solve(problem, {{"mode", std::string(mode)}});
    ASSERT_TRUE(result.ok()) << result.message;
    expectExactPoses(problem, result);
  }
}

TEST(PhQuinticSolver, EvaluationLimitIsAStatusWithTheBestIterate) {
  const Problem problem = planarProblem();
  const Result result =
      solve(problem, {{"mode", std::string("optimized")}, {"max_evaluations", 3.0}});
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(result.summary.evaluations.value(), 3);
  EXPECT_FALSE(result.summary.iterations.has_value()) << "NLopt counts evaluations only";
  EXPECT_EQ(result.summary.path_kind, PathKind::kLastIterate);
  expectExactPoses(problem, result);
}

TEST(PhQuinticSolver, CoincidentEndsAreInvalidInput) {
  const Problem problem = makeProblem(2, point({1, 1}), 0, 0, point({1, 1}), 90, 0);
  const Result result = solve(problem, {});
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("chord"), std::string::npos) << result.message;
  EXPECT_TRUE(result.path.empty());
}

TEST(PhQuinticSolver, TimeLimitIsAStatusWithTheBestIterate) {
  const Problem problem = spatialProblem();
  const Result result = solve(problem, {{"mode", std::string("optimized")}, {"max_time_s", 1e-9}});
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
  EXPECT_NE(result.message.find("max_time_s"), std::string::npos) << result.message;
  expectExactPoses(problem, result);
}

TEST(PhQuinticSolver, NonFiniteObjectiveIsANumericalFailureNotACrash) {
  for (const Problem& base : {planarProblem(), spatialProblem()}) {
    // Valid, finite input whose energy overflows: σ⁵ ~ (1e150)^10 is Inf, so ∫κ² ds is NaN.
    Problem problem = base;
    problem.goal.position *= 1e150;
    for (const char* mode : {"hermite", "optimized"}) {
      const Result result = solve(problem, {{"mode", std::string(mode)}});
      EXPECT_EQ(result.status, SolveStatus::kNumericalFailure) << mode << ": " << result.message;
    }
  }
}

// 3D hermite mode scans φ1 over phi1_samples angles equally spaced on the whole circle, 2πj/N
// (φ0 = 0, φ2 = phi2_deg), and keeps the least ∫κ² ds: its objective is the least of the N
// candidates built here, at the scanned angle it names, whichever half of the circle that is
// (the best φ1 follows φ2: with φ2 = 0 it is φ1 = 0 on every case here, so φ2 takes four values).
TEST(PhQuinticSolver, HermiteIn3DKeepsTheLeastEnergyOfTheWholeCircleScan) {
  const QuadratureRule& rule = gaussLegendreRule(10, 4);  // the solver's objective rule
  std::mt19937 rng(2518);
  std::uniform_real_distribution<double> coordinate(-6.0, 6.0), yaw(-180.0, 180.0),
      pitch(-40.0, 40.0);
  int second_half = 0;
  for (int i = 0; i < 12; ++i) {
    const int samples = 3 + i % 6;
    const double phi2_deg = 90.0 * (i % 4);
    const Problem problem = makeProblem(3, point({0, 0, 0}), yaw(rng), pitch(rng),
                                        point({coordinate(rng), coordinate(rng), coordinate(rng)}),
                                        yaw(rng), pitch(rng));
    const Result result = solve(problem, {{"mode", std::string("hermite")},
                                          {"phi1_samples", static_cast<double>(samples)},
                                          {"phi2_deg", phi2_deg}});
    ASSERT_TRUE(result.ok()) << result.message;
    const double chord = (problem.goal.position - problem.start.position).norm();
    const Vector3d p0 = lift(problem.start.position), p5 = lift(problem.goal.position);
    const Vector3d d0 =
        chord * lift(headingVector(problem.start.yaw_deg, problem.start.pitch_deg, 3));
    const Vector3d d1 =
        chord * lift(headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, 3));
    double least = std::numeric_limits<double>::infinity();
    int best = -1;
    for (int j = 0; j < samples; ++j) {
      const double phi1 = 2.0 * std::numbers::pi * j / samples;
      const double energy = phBendingEnergy(
          spatialPhHermite(p0, d0, p5, d1, 0.0, phi1, phi2_deg * std::numbers::pi / 180.0), rule);
      if (energy < least) {
        least = energy;
        best = j;
      }
    }
    EXPECT_NEAR(result.summary.objective.value(), least, 1e-12 * least) << "case " << i;
    const DiagnosticValue* phi1 = result.diagnostics.find("phi1_deg");
    ASSERT_NE(phi1, nullptr);
    EXPECT_NEAR(std::get<double>(*phi1), 360.0 * best / samples, 1e-9) << "case " << i;
    if (2 * best >= samples) ++second_half;
  }
  EXPECT_GE(second_half, 2) << "the cases must exercise both halves of the circle";
}

}  // namespace
}  // namespace smoothbench
