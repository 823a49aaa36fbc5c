// C2 chains of Bézier segments through waypoints (solvers/bezier_chain.hpp, chain_composite.hpp):
// the parametrization against its definition (C2 and fixed conditions for any z, adjoint), the
// joint solve against an independently assembled dense KKT system (every control point unknown,
// C2 joins, waypoint and pose conditions as equality constraints, Lagrange multipliers, LU), the
// sequential construction against its definition, energies by Gauss–Legendre quadrature (joint ≤
// sequential), straight lines, rigid-motion invariance, the one-curve case and bad input.
#include "solvers/bezier_chain.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "solvers/bezier.hpp"
#include "solvers/chain_composite.hpp"
#include "solvers/composite_energy.hpp"
#include "solvers/energy_matrices.hpp"
#include "solvers/quadrature.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;
using Segments = std::vector<ControlPoints>;

enum class Headings { kFree, kGiven, kGivenWithSpeed, kMixed };

struct ChainCase {
  int dim = 2;
  int degree = 8;
  int segments = 3;
  Headings headings = Headings::kFree;
  bool end_curvature_zero = false;
  std::array<double, 4> w{0.2, 0.8, 0.0, 0.0};
  unsigned seed = 1;
};

std::string describe(const ChainCase& c) {
  return "dim " + std::to_string(c.dim) + ", degree " + std::to_string(c.degree) + ", " +
         std::to_string(c.segments) + " segments, headings " +
         std::to_string(static_cast<int>(c.headings)) + ", ecz " +
         std::to_string(c.end_curvature_zero) + ", w (" + std::to_string(c.w[0]) + ", " +
         std::to_string(c.w[1]) + ", " + std::to_string(c.w[2]) + ", " + std::to_string(c.w[3]) +
         "), seed " + std::to_string(c.seed);
}

CompositeWeights weightsOf(const std::array<double, 4>& w) {
  CompositeWeights weights;
  weights.w = w;
  return weights;
}

/// A wiggly path: waypoints roughly 4 m apart along +x, random offsets, random headings.
Problem chainProblem(const ChainCase& c) {
  std::mt19937 rng(c.seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  std::uniform_real_distribution<double> yaw(-60.0, 60.0);
  std::uniform_real_distribution<double> pitch(-20.0, 20.0);
  const auto position = [&](int j) {
    Point p(c.dim);
    p[0] = 4.0 * j + jitter(rng);
    p[1] = 3.0 * std::sin(1.3 * j) + jitter(rng);
    if (c.dim == 3) p[2] = 0.5 * j + jitter(rng);
    return p;
  };
  Problem problem;
  problem.name = "chain-test";
  problem.dim = c.dim;
  problem.degree = c.degree;
  problem.end_curvature_zero = c.end_curvature_zero;
  problem.start.position = position(0);
  problem.start.yaw_deg = yaw(rng);
  problem.start.pitch_deg = c.dim == 3 ? pitch(rng) : 0.0;
  for (int j = 1; j < c.segments; ++j) {
    Waypoint waypoint;
    waypoint.position = position(j);
    const bool given = c.headings == Headings::kGiven || c.headings == Headings::kGivenWithSpeed ||
                       (c.headings == Headings::kMixed && j % 3 != 0);
    const bool with_speed =
        c.headings == Headings::kGivenWithSpeed || (c.headings == Headings::kMixed && j % 3 == 2);
    const double y = yaw(rng);
    const double p = pitch(rng);
    if (given) waypoint.heading = Heading{y, c.dim == 3 ? p : 0.0};
    if (with_speed) waypoint.speed = 2.0 + 3.0 * (0.5 + 0.5 * jitter(rng));
    problem.waypoints.push_back(waypoint);
  }
  problem.goal.position = position(c.segments);
  problem.goal.yaw_deg = yaw(rng);
  problem.goal.pitch_deg = c.dim == 3 ? pitch(rng) : 0.0;
  problem.start.speed = c.seed % 2 == 0 ? std::optional<double>(5.0) : std::nullopt;
  return problem;
}

std::vector<ChainCase> manyCases() {
  std::vector<ChainCase> cases;
  unsigned seed = 1;
  for (int dim : {2, 3}) {
    for (int degree : {5, 6, 8, 12}) {
      for (int segments : {2, 3, 5, 10}) {
        for (Headings h : {Headings::kFree, Headings::kGiven, Headings::kMixed}) {
          ChainCase c;
          c.dim = dim;
          c.degree = degree;
          c.segments = segments;
          c.headings = h;
          c.end_curvature_zero = (seed % 3 == 0);
          const std::array<std::array<double, 4>, 4> weights{{{0.0, 1.0, 0.0, 0.0},
                                                              {0.2, 0.8, 0.0, 0.0},
                                                              {1.0, 0.0, 0.0, 0.0},
                                                              {0.1, 0.5, 0.3, 0.1}}};
          c.w = weights[seed % 4];
          c.seed = seed++;
          cases.push_back(c);
        }
      }
    }
  }
  return cases;
}

// ------------------------------------------------------------------------------------------
// Independent references

/// Unit heading from yaw/pitch, written out here.
Point unitHeading(double yaw_deg, double pitch_deg, int dim) {
  const double a = yaw_deg * std::numbers::pi / 180.0;
  const double b = pitch_deg * std::numbers::pi / 180.0;
  return dim == 2 ? point(std::cos(a), std::sin(a))
                  : point(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
}

/// The path's points in order: start, waypoints, goal.
std::vector<Point> junctions(const Problem& problem) {
  std::vector<Point> points{problem.start.position};
  for (const Waypoint& w : problem.waypoints) points.push_back(w.position);
  points.push_back(problem.goal.position);
  return points;
}

/// The documented default speeds: first/last chord at the ends, mean of the chords at a waypoint.
double expectedWaypointSpeed(const Problem& problem, int i) {
  const auto p = junctions(problem);
  const Waypoint& w = problem.waypoints[static_cast<size_t>(i)];
  return w.speed ? *w.speed : 0.5 * ((p[i + 1] - p[i]).norm() + (p[i + 2] - p[i + 1]).norm());
}
double expectedStartSpeed(const Problem& problem) {
  const auto p = junctions(problem);
  return problem.start.speed ? *problem.start.speed : (p[1] - p[0]).norm();
}
double expectedGoalSpeed(const Problem& problem) {
  const auto p = junctions(problem);
  return problem.goal.speed ? *problem.goal.speed : (p[p.size() - 1] - p[p.size() - 2]).norm();
}

/// Σ_k w_k ∫0^1 |P^(k)(t)|² dt by Gauss–Legendre with n + 1 nodes (exact for these polynomials).
double energyByQuadrature(const ControlPoints& points, const std::array<double, 4>& w) {
  const BezierCurve curve(points);
  const int n = curve.degree();
  const QuadratureRule& rule = gaussLegendreRule(n + 1, 1);
  double energy = 0.0;
  for (int k = 1; k <= 4 && k <= n; ++k) {
    if (w[k - 1] == 0.0) continue;
    double integral = 0.0;
    for (size_t q = 0; q < rule.nodes.size(); ++q) {
      integral += rule.weights[q] * curve.derivative(rule.nodes[q], k).squaredNorm();
    }
    energy += w[k - 1] * integral;
  }
  return energy;
}

double chainEnergy(const Segments& segments, const std::array<double, 4>& w) {
  double energy = 0.0;
  for (const auto& s : segments) energy += energyByQuadrature(s, w);
  return energy;
}

double scaleOf(const Segments& segments) {
  double scale = 0.0;
  for (const auto& s : segments) scale = std::max(scale, s.cwiseAbs().maxCoeff());
  return std::max(scale, 1.0);
}

/// The dense KKT system, one coordinate at a time (every condition is per coordinate): unknowns
/// all S(n+1) control points and one multiplier per condition,
///   [2 Q_big  Cᵀ] [x]   [0]
///   [C        0 ] [λ] = [r],
/// the conditions written as derivative equalities (P^(k)(1) = Q^(k)(0), P'(1) = v u, ...).
Segments denseKktSolution(const Problem& problem, const std::array<double, 4>& w) {
  const int n = problem.degree;
  const int dim = problem.dim;
  const int segments = static_cast<int>(problem.waypoints.size()) + 1;
  const int unknowns = segments * (n + 1);
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int k = 1; k <= 4; ++k) {
    if (w[k - 1] > 0.0) q += w[k - 1] * Eigen::MatrixXd(energyMatrix(n, k));
  }
  const auto var = [&](int s, int i) { return s * (n + 1) + i; };
  const double d1 = n;
  const double d2 = n * (n - 1.0);
  const auto p = junctions(problem);

  Segments result(static_cast<size_t>(segments), ControlPoints::Zero(n + 1, dim));
  for (int c = 0; c < dim; ++c) {
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> rhs;
    const auto condition = [&](std::initializer_list<std::pair<int, double>> terms, double value) {
      Eigen::VectorXd row = Eigen::VectorXd::Zero(unknowns);
      for (const auto& [index, coefficient] : terms) row[index] += coefficient;
      rows.push_back(row);
      rhs.push_back(value);
    };
    const Point u_start = unitHeading(problem.start.yaw_deg, problem.start.pitch_deg, dim);
    const Point u_goal = unitHeading(problem.goal.yaw_deg, problem.goal.pitch_deg, dim);
    // start: P(0) = p0, P'(0) = v u, [P''(0) = 0]
    condition({{var(0, 0), 1.0}}, p.front()[c]);
    condition({{var(0, 1), d1}, {var(0, 0), -d1}}, expectedStartSpeed(problem) * u_start[c]);
    if (problem.end_curvature_zero) {
      condition({{var(0, 2), d2}, {var(0, 1), -2 * d2}, {var(0, 0), d2}}, 0.0);
    }
    const int last = segments - 1;
    condition({{var(last, n), 1.0}}, p.back()[c]);
    condition({{var(last, n), d1}, {var(last, n - 1), -d1}},
              expectedGoalSpeed(problem) * u_goal[c]);
    if (problem.end_curvature_zero) {
      condition({{var(last, n), d2}, {var(last, n - 1), -2 * d2}, {var(last, n - 2), d2}}, 0.0);
    }
    for (int j = 0; j + 1 < segments; ++j) {  // join of segment j into j + 1 at waypoint j
      const int a = j;
      const int b = j + 1;
      condition({{var(a, n), 1.0}}, p[j + 1][c]);             // through the waypoint
      condition({{var(a, n), 1.0}, {var(b, 0), -1.0}}, 0.0);  // C0
      condition({{var(a, n), d1}, {var(a, n - 1), -d1}, {var(b, 1), -d1}, {var(b, 0), d1}},
                0.0);  // C1
      condition({{var(a, n), d2},
                 {var(a, n - 1), -2 * d2},
                 {var(a, n - 2), d2},
                 {var(b, 2), -d2},
                 {var(b, 1), 2 * d2},
                 {var(b, 0), -d2}},
                0.0);  // C2
      const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(j)];
      if (waypoint.heading) {
        const Point u = unitHeading(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, dim);
        condition({{var(a, n), d1}, {var(a, n - 1), -d1}},
                  expectedWaypointSpeed(problem, j) * u[c]);
      }
    }
    const int r = static_cast<int>(rows.size());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(unknowns + r, unknowns + r);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(unknowns + r);
    for (int s = 0; s < segments; ++s) kkt.block(var(s, 0), var(s, 0), n + 1, n + 1) = 2.0 * q;
    for (int k = 0; k < r; ++k) {
      kkt.block(unknowns + k, 0, 1, unknowns) = rows[k].transpose();
      kkt.block(0, unknowns + k, unknowns, 1) = rows[k];
      b[unknowns + k] = rhs[k];
    }
    const Eigen::VectorXd x = kkt.fullPivLu().solve(b);
    for (int s = 0; s < segments; ++s) {
      for (int i = 0; i <= n; ++i) result[s](i, c) = x[var(s, i)];
    }
  }
  return result;
}

Segments jointSolve(const Problem& problem, const std::array<double, 4>& w,
                    ChainSolveInfo* info = nullptr) {
  auto chain = ChainParametrization::build(problem);
  EXPECT_TRUE(chain.ok()) << chain.error();
  if (!chain) return {};
  auto z = solveChainJoint(*chain, weightsOf(w), info);
  EXPECT_TRUE(z.ok()) << z.error();
  if (!z) return {};
  return chain->apply(*z);
}

Segments sequentialSolve(const Problem& problem, const std::array<double, 4>& w) {
  auto segments = solveChainSequential(problem, weightsOf(w), nullptr);
  EXPECT_TRUE(segments.ok()) << segments.error();
  return segments.ok() ? *segments : Segments{};
}

/// max over joins and k = 0, 1, 2 of |P^(k)(1) − Q^(k)(0)| / (extent · n!/(n−k)!), the derivatives
/// evaluated by de Casteljau on the hodographs (not from the end control points).
double worstC2Gap(const Segments& segments) {
  double worst = 0.0;
  const double extent = scaleOf(segments);
  for (size_t s = 0; s + 1 < segments.size(); ++s) {
    const BezierCurve p(segments[s]);
    const BezierCurve q(segments[s + 1]);
    for (int k = 0; k <= 2; ++k) {
      const double scale = extent * fallingFactorial(p.degree(), k);
      worst = std::max(worst, (p.derivative(1.0, k) - q.derivative(0.0, k)).norm() / scale);
    }
  }
  return worst;
}

/// The conditions every chain of the problem must meet, checked on control points.
void expectMeetsFixedConditions(const Problem& problem, const Segments& segments, double tol) {
  const int n = problem.degree;
  const int dim = problem.dim;
  ASSERT_EQ(static_cast<int>(segments.size()), static_cast<int>(problem.waypoints.size()) + 1);
  const double scale = scaleOf(segments) * n;
  const BezierCurve first(segments.front());
  const BezierCurve last(segments.back());
  const Point u_start = unitHeading(problem.start.yaw_deg, problem.start.pitch_deg, dim);
  const Point u_goal = unitHeading(problem.goal.yaw_deg, problem.goal.pitch_deg, dim);
  EXPECT_LE((first.evaluate(0.0) - problem.start.position).norm(), tol * scale);
  EXPECT_LE((first.derivative(0.0, 1) - expectedStartSpeed(problem) * u_start).norm(), tol * scale);
  EXPECT_LE((last.evaluate(1.0) - problem.goal.position).norm(), tol * scale);
  EXPECT_LE((last.derivative(1.0, 1) - expectedGoalSpeed(problem) * u_goal).norm(), tol * scale);
  if (problem.end_curvature_zero) {
    EXPECT_LE(first.derivative(0.0, 2).norm(), tol * scale * n);
    EXPECT_LE(last.derivative(1.0, 2).norm(), tol * scale * n);
  }
  for (size_t j = 0; j < problem.waypoints.size(); ++j) {
    const Waypoint& waypoint = problem.waypoints[j];
    const BezierCurve in(segments[j]);
    EXPECT_LE((in.evaluate(1.0) - waypoint.position).norm(), tol * scale) << "waypoint " << j;
    if (waypoint.heading) {
      const Point u = unitHeading(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, dim);
      EXPECT_LE(
          (in.derivative(1.0, 1) - expectedWaypointSpeed(problem, static_cast<int>(j)) * u).norm(),
          tol * scale)
          << "heading at waypoint " << j;
    }
  }
}

// ------------------------------------------------------------------------------------------
// The parametrization

TEST(ChainParametrization, AnyFreePointsGiveAC2ChainMeetingEveryFixedCondition) {
  for (const ChainCase& c : manyCases()) {
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    auto chain = ChainParametrization::build(problem);
    ASSERT_TRUE(chain.ok()) << chain.error();
    EXPECT_EQ(chain->segmentCount(), c.segments);
    std::mt19937 rng(c.seed + 1000);
    std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
    FreePoints z(chain->freePointCount(), c.dim);
    for (int k = 0; k < z.rows(); ++k) {
      for (int d = 0; d < c.dim; ++d) z(k, d) = coordinate(rng);
    }
    const Segments segments = chain->apply(z);
    EXPECT_LE(worstC2Gap(segments), 1e-13);
    expectMeetsFixedConditions(problem, segments, 1e-13);
  }
}

TEST(ChainParametrization, CountsFreePointsAsDocumented) {
  // Degree 8, three segments, free heading at waypoint 0, given at waypoint 1, no ecz:
  // segment 0 frees p2..p7 (6), segment 1 p3..p7 minus p7 (given heading) = 4, segment 2 p3..p6
  // (4).
  ChainCase c;
  c.degree = 8;
  c.segments = 3;
  Problem problem = chainProblem(c);
  problem.waypoints[1].heading = Heading{10.0, 0.0};
  auto chain = ChainParametrization::build(problem);
  ASSERT_TRUE(chain.ok()) << chain.error();
  EXPECT_EQ(chain->freePointCount(), 6 + 4 + 4);
  // Segment 1 reads segment 0's p6, p7 and its own four; segment 2 reads segment 1's p6 and its
  // own.
  EXPECT_EQ(chain->freePointSpan(0), 6);
  EXPECT_EQ(chain->firstFreePoint(1), 4);
  EXPECT_EQ(chain->freePointSpan(1), 6);
  EXPECT_EQ(chain->firstFreePoint(2), 9);
  EXPECT_EQ(chain->freePointSpan(2), 5);
  EXPECT_EQ(chain->bandwidth(), 5);
  for (int k = 0; k < chain->freePointCount(); ++k) {
    const ChainLocation& at = chain->location(k);
    EXPECT_GE(k, chain->firstFreePoint(at.segment));
    EXPECT_LT(k, chain->firstFreePoint(at.segment) + chain->freePointSpan(at.segment));
  }
}

TEST(ChainParametrization, TermsStayInsideEachSegmentsRangeAndTheBandIsNarrow) {
  for (const ChainCase& c : manyCases()) {
    SCOPED_TRACE(describe(c));
    auto chain = ChainParametrization::build(chainProblem(c));
    ASSERT_TRUE(chain.ok()) << chain.error();
    for (int s = 0; s < chain->segmentCount(); ++s) {
      for (const ChainTerm& t : chain->terms(s)) {
        EXPECT_GE(t.free_point, chain->firstFreePoint(s));
        EXPECT_LT(t.free_point, chain->firstFreePoint(s) + chain->freePointSpan(s));
        EXPECT_GE(t.row, 0);
        EXPECT_LE(t.row, c.degree);
      }
    }
    // Own free points ≤ n − 2 (segment 0) plus at most two of the previous segment.
    EXPECT_LE(chain->bandwidth(), c.degree);
  }
}

TEST(ChainParametrization, ApplyTransposeIsTheAdjointOfTheLinearPart) {
  for (const ChainCase& c : manyCases()) {
    if (c.seed % 5 != 0) continue;
    SCOPED_TRACE(describe(c));
    auto chain = ChainParametrization::build(chainProblem(c));
    ASSERT_TRUE(chain.ok()) << chain.error();
    std::mt19937 rng(c.seed);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    FreePoints z(chain->freePointCount(), c.dim);
    for (int k = 0; k < z.rows(); ++k) {
      for (int d = 0; d < c.dim; ++d) z(k, d) = value(rng);
    }
    Segments gradients(static_cast<size_t>(c.segments), ControlPoints(c.degree + 1, c.dim));
    for (auto& g : gradients) {
      for (int i = 0; i <= c.degree; ++i) {
        for (int d = 0; d < c.dim; ++d) g(i, d) = value(rng);
      }
    }
    const Segments with_z = chain->apply(z);
    const Segments at_zero = chain->apply(FreePoints::Zero(z.rows(), c.dim));
    double lhs = 0.0;  // ⟨G, C z⟩
    for (int s = 0; s < c.segments; ++s) {
      lhs += (gradients[s].array() * (with_z[s] - at_zero[s]).array()).sum();
    }
    const double rhs = (chain->applyTranspose(gradients).array() * z.array()).sum();  // ⟨Cᵀ G, z⟩
    EXPECT_NEAR(lhs, rhs, 1e-11 * (1.0 + std::abs(lhs)));
  }
}

TEST(ChainParametrization, StartingPointLiesOnEachSegmentsChord) {
  ChainCase c;
  c.segments = 4;
  const Problem problem = chainProblem(c);
  auto chain = ChainParametrization::build(problem);
  ASSERT_TRUE(chain.ok()) << chain.error();
  const FreePoints z = chain->startingPoint();
  const auto p = junctions(problem);
  for (int k = 0; k < chain->freePointCount(); ++k) {
    const ChainLocation& at = chain->location(k);
    const double t = static_cast<double>(at.row) / c.degree;
    const Point expected = (1.0 - t) * p[at.segment] + t * p[at.segment + 1];
    EXPECT_LE((z.row(k).transpose() - expected).norm(), 1e-14 * 40.0) << "free point " << k;
  }
}

TEST(ChainParametrization, AssembledNormalEquationsEqualTheDenseProduct) {
  for (const ChainCase& c : manyCases()) {
    if (c.segments > 3 || c.degree > 8) continue;
    SCOPED_TRACE(describe(c));
    auto chain = ChainParametrization::build(chainProblem(c));
    ASSERT_TRUE(chain.ok()) << chain.error();
    const int m = chain->freePointCount();
    const int n = c.degree;
    // Dense C (all segments stacked, (S(n+1)) × m) from apply() on unit vectors, one coordinate.
    const Segments base = chain->apply(FreePoints::Zero(m, c.dim));
    Eigen::MatrixXd dense_c(c.segments * (n + 1), m);
    Eigen::VectorXd dense_b(c.segments * (n + 1));
    for (int s = 0; s < c.segments; ++s) {
      for (int i = 0; i <= n; ++i) dense_b[s * (n + 1) + i] = base[s](i, 0);
    }
    for (int k = 0; k < m; ++k) {
      FreePoints unit = FreePoints::Zero(m, c.dim);
      unit(k, 0) = 1.0;
      const Segments column = chain->apply(unit);
      for (int s = 0; s < c.segments; ++s) {
        for (int i = 0; i <= n; ++i) dense_c(s * (n + 1) + i, k) = column[s](i, 0) - base[s](i, 0);
      }
    }
    Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 1, n + 1);
    for (int k = 1; k <= 4; ++k) {
      if (c.w[k - 1] > 0.0) q += c.w[k - 1] * Eigen::MatrixXd(energyMatrix(n, k));
    }
    Eigen::MatrixXd q_big = Eigen::MatrixXd::Zero(c.segments * (n + 1), c.segments * (n + 1));
    for (int s = 0; s < c.segments; ++s) q_big.block(s * (n + 1), s * (n + 1), n + 1, n + 1) = q;
    const Eigen::MatrixXd hessian = dense_c.transpose() * q_big * dense_c;
    const Eigen::VectorXd rhs = -dense_c.transpose() * q_big * dense_b;
    const ChainNormalEquations equations = assembleChainNormalEquations(*chain, weightsOf(c.w));
    const double scale = hessian.cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        EXPECT_NEAR(equations.hessian.entry(i, j), hessian(i, j), 1e-13 * scale) << i << "," << j;
      }
      EXPECT_NEAR(equations.rhs(i, 0), rhs[i], 1e-12 * scale * 40.0) << i;
    }
  }
}

// ------------------------------------------------------------------------------------------
// The joint solve

TEST(ChainJointSolve, EqualsTheDenseKktSolutionOnSmallCases) {
  int checked = 0;
  for (const ChainCase& c : manyCases()) {
    if (c.segments > 3 || c.degree > 8) continue;
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    const Segments joint = jointSolve(problem, c.w);
    const Segments kkt = denseKktSolution(problem, c.w);
    ASSERT_EQ(joint.size(), kkt.size());
    const double scale = scaleOf(kkt);
    for (size_t s = 0; s < kkt.size(); ++s) {
      EXPECT_LE((joint[s] - kkt[s]).cwiseAbs().maxCoeff(), 1e-9 * scale) << "segment " << s;
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(ChainJointSolve, IsC2AndMeetsEveryFixedCondition) {
  for (const ChainCase& c : manyCases()) {
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    ChainSolveInfo info;
    const Segments joint = jointSolve(problem, c.w, &info);
    EXPECT_LE(worstC2Gap(joint), 1e-9);
    expectMeetsFixedConditions(problem, joint, 1e-12);
    EXPECT_EQ(info.failure, ChainSolveInfo::Failure::kNone);
    EXPECT_GT(info.min_pivot_ratio, 1e-14);
    EXPECT_LE(info.min_pivot_ratio, 1.0);
  }
}

TEST(ChainJointSolve, EnergyNeverExceedsTheSequentialConstructions) {
  for (const ChainCase& c : manyCases()) {
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    const double joint = chainEnergy(jointSolve(problem, c.w), c.w);
    const double sequential = chainEnergy(sequentialSolve(problem, c.w), c.w);
    EXPECT_LE(joint, sequential * (1.0 + 1e-12))
        << "joint " << joint << " sequential " << sequential;
  }
}

TEST(ChainJointSolve, PerturbingTheMinimizerRaisesTheEnergy) {
  ChainCase c;
  c.segments = 4;
  c.headings = Headings::kMixed;
  const Problem problem = chainProblem(c);
  auto chain = ChainParametrization::build(problem);
  ASSERT_TRUE(chain.ok());
  auto z = solveChainJoint(*chain, weightsOf(c.w), nullptr);
  ASSERT_TRUE(z.ok()) << z.error();
  const double best = chainEnergy(chain->apply(*z), c.w);
  for (int k = 0; k < chain->freePointCount(); ++k) {
    for (double step : {-1e-3, 1e-3}) {
      FreePoints moved = *z;
      moved(k, 1) += step;
      EXPECT_GT(chainEnergy(chain->apply(moved), c.w), best) << "free point " << k;
    }
  }
}

TEST(ChainJointSolve, OneSegmentEqualsTheOneCurveSolveExactly) {
  for (int dim : {2, 3}) {
    for (int degree : {3, 6, 8, 12, 20}) {
      for (bool ecz : {false, true}) {
        if (ecz && degree < 5) continue;
        ChainCase c;
        c.dim = dim;
        c.degree = degree;
        c.segments = 1;
        c.end_curvature_zero = ecz;
        const Problem problem = chainProblem(c);
        auto bezier = bezierTemplate(problem);
        ASSERT_TRUE(bezier.ok()) << bezier.error();
        ControlPoints one_curve = bezier->points;
        ASSERT_TRUE(solveCompositeInPlace(one_curve, bezier->movable, weightsOf(c.w)).ok());
        const Segments chain = jointSolve(problem, c.w);
        ASSERT_EQ(chain.size(), 1u);
        for (int i = 0; i <= degree; ++i) {
          for (int d = 0; d < dim; ++d) {
            EXPECT_EQ(chain[0](i, d), one_curve(i, d)) << "degree " << degree << " p" << i;
          }
        }
      }
    }
  }
}

TEST(ChainJointSolve, ExplicitControlPointsWithoutWaypointsAreTheTemplatesMovableSet) {
  Problem problem = chainProblem(ChainCase{.segments = 1});
  problem.degree = 5;
  problem.control_points = {point(0, 0),  std::nullopt, point(2, 3),
                            std::nullopt, std::nullopt, point(6, 0)};
  auto chain = ChainParametrization::build(problem);
  ASSERT_TRUE(chain.ok()) << chain.error();
  EXPECT_EQ(chain->freePointCount(), 3);
  const Segments segments = jointSolve(problem, {0.0, 1.0, 0.0, 0.0});
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].row(2), point(2, 3).transpose());
}

// ------------------------------------------------------------------------------------------
// The sequential construction

TEST(ChainSequentialSolve, FollowsThePapersConstructionAtEveryWaypoint) {
  for (const ChainCase& c : manyCases()) {
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    const Segments segments = sequentialSolve(problem, c.w);
    ASSERT_EQ(static_cast<int>(segments.size()), c.segments);
    EXPECT_LE(worstC2Gap(segments), 1e-9);
    expectMeetsFixedConditions(problem, segments, 1e-12);
    const auto p = junctions(problem);
    const int n = c.degree;
    for (int j = 0; j + 1 < c.segments; ++j) {
      // Tangent: the given heading or the bisector of the legs; zero curvature at the join.
      const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(j)];
      const Point u =
          waypoint.heading
              ? unitHeading(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, c.dim)
              : Point(((p[j + 1] - p[j]).normalized() + (p[j + 2] - p[j + 1]).normalized())
                          .normalized());
      const BezierCurve in(segments[j]);
      const double v = expectedWaypointSpeed(problem, j);
      EXPECT_LE((in.derivative(1.0, 1) - v * u).norm(), 1e-12 * v * n) << "join " << j;
      EXPECT_LE(in.derivative(1.0, 2).norm(), 1e-11 * v * n * n) << "join " << j;
    }
  }
}

TEST(ChainSequentialSolve, EachSegmentIsItsOwnOneCurveMinimizer) {
  ChainCase c;
  c.segments = 4;
  c.headings = Headings::kMixed;
  const Problem problem = chainProblem(c);
  const Segments segments = sequentialSolve(problem, c.w);
  const int n = c.degree;
  for (int s = 0; s < c.segments; ++s) {
    MovableMask fixed = 0b111u | (0b111u << (n - 2));
    if (s == 0) fixed &= ~MovableMask{0b100u};
    if (s == c.segments - 1) fixed &= ~(MovableMask{1} << (n - 2));
    const MovableMask movable = lowBits(n + 1) & ~fixed;
    ControlPoints expected = segments[s];
    ASSERT_TRUE(solveCompositeInPlace(expected, movable, weightsOf(c.w)).ok());
    EXPECT_LE((expected - segments[s]).cwiseAbs().maxCoeff(), 1e-12 * scaleOf(segments))
        << "segment " << s;
  }
}

TEST(ChainSequentialSolve, ReversingLegsAtAFreeHeadingAreAClearError) {
  Problem problem = chainProblem(ChainCase{.segments = 1});
  problem.start.position = point(0, 0);
  problem.waypoints = {Waypoint{point(4, 0), std::nullopt, std::nullopt}};
  problem.goal.position = point(1, 0);
  auto segments = solveChainSequential(problem, weightsOf({0, 1, 0, 0}), nullptr);
  ASSERT_FALSE(segments.ok());
  EXPECT_NE(segments.error().find("waypoints[0]"), std::string::npos) << segments.error();
  EXPECT_NE(segments.error().find("reverses"), std::string::npos) << segments.error();
  // The joint solve optimizes the heading instead and has no difficulty there.
  EXPECT_EQ(jointSolve(problem, {0, 1, 0, 0}).size(), 2u);
  // A given heading resolves it for the sequential construction too.
  problem.waypoints[0].heading = Heading{90.0, 0.0};
  EXPECT_TRUE(solveChainSequential(problem, weightsOf({0, 1, 0, 0}), nullptr).ok());
}

// ------------------------------------------------------------------------------------------
// Shapes and invariances (both joinings)

TEST(ChainSolves, CollinearWaypointsAndHeadingsGiveAStraightChain) {
  for (int dim : {2, 3}) {
    for (bool given_headings : {false, true}) {
      const Point direction = dim == 2 ? Point(point(3, 4) / 5.0) : Point(point(2, -1, 2) / 3.0);
      const Point origin = dim == 2 ? point(1, -2) : point(1, -2, 0.5);
      const double yaw = std::atan2(direction[1], direction[0]) * 180.0 / std::numbers::pi;
      const double pitch = dim == 3 ? std::asin(direction[2]) * 180.0 / std::numbers::pi : 0.0;
      Problem problem;
      problem.dim = dim;
      problem.degree = 7;
      problem.start = Pose{origin, yaw, pitch, std::nullopt};
      for (double distance : {2.0, 3.5, 7.0, 8.0}) {
        Waypoint waypoint{Point(origin + distance * direction), std::nullopt, std::nullopt};
        if (given_headings) waypoint.heading = Heading{yaw, pitch};
        problem.waypoints.push_back(waypoint);
      }
      problem.goal = Pose{Point(origin + 12.0 * direction), yaw, pitch, std::nullopt};
      const std::array<double, 4> w{0.3, 0.7, 0.0, 0.0};
      for (const Segments& segments : {jointSolve(problem, w), sequentialSolve(problem, w)}) {
        ASSERT_EQ(segments.size(), 5u);
        for (const auto& s : segments) {
          for (int i = 0; i <= problem.degree; ++i) {
            const Point offset = s.row(i).transpose() - origin;
            const Point across = offset - offset.dot(direction) * direction;
            EXPECT_LE(across.norm(), 1e-12 * 12.0) << "dim " << dim << " p" << i;
          }
        }
      }
    }
  }
}

/// The problem moved by x ↦ R x + t (headings rotated, re-expressed as yaw/pitch).
Problem moved(const Problem& problem, const Eigen::MatrixXd& rotation, const Point& shift) {
  const auto move_point = [&](const Point& p) { return Point(rotation * p + shift); };
  const auto move_heading = [&](double& yaw, double& pitch) {
    const Point u = rotation * unitHeading(yaw, pitch, problem.dim);
    yaw = std::atan2(u[1], u[0]) * 180.0 / std::numbers::pi;
    if (problem.dim == 3) pitch = std::asin(u[2]) * 180.0 / std::numbers::pi;
  };
  Problem result = problem;
  result.start.position = move_point(problem.start.position);
  result.goal.position = move_point(problem.goal.position);
  move_heading(result.start.yaw_deg, result.start.pitch_deg);
  move_heading(result.goal.yaw_deg, result.goal.pitch_deg);
  for (Waypoint& w : result.waypoints) {
    w.position = move_point(w.position);
    if (w.heading) move_heading(w.heading->yaw_deg, w.heading->pitch_deg);
  }
  return result;
}

TEST(ChainSolves, CommuteWithRotationsAndTranslations) {
  for (const ChainCase& c : manyCases()) {
    if (c.seed % 4 != 1) continue;
    SCOPED_TRACE(describe(c));
    const Problem problem = chainProblem(c);
    Eigen::MatrixXd rotation;
    Point shift(c.dim);
    if (c.dim == 2) {
      rotation = Eigen::Rotation2Dd(0.7).toRotationMatrix();
      shift << 12.5, -3.0;
    } else {
      rotation =
          Eigen::AngleAxisd(0.9, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
      shift << 12.5, -3.0, 4.0;
    }
    const Problem other = moved(problem, rotation, shift);
    for (bool joint : {true, false}) {
      const Segments original = joint ? jointSolve(problem, c.w) : sequentialSolve(problem, c.w);
      const Segments transformed = joint ? jointSolve(other, c.w) : sequentialSolve(other, c.w);
      ASSERT_EQ(original.size(), transformed.size());
      const double scale = scaleOf(transformed);
      for (size_t s = 0; s < original.size(); ++s) {
        for (int i = 0; i <= c.degree; ++i) {
          const Point expected = rotation * original[s].row(i).transpose() + shift;
          EXPECT_LE((transformed[s].row(i).transpose() - expected).norm(), 1e-10 * scale)
              << (joint ? "joint" : "sequential") << " segment " << s << " p" << i;
        }
      }
    }
  }
}

// ------------------------------------------------------------------------------------------
// Bad input

TEST(ChainErrors, DegreeBelowFiveWithWaypointsIsRefused) {
  ChainCase c;
  c.degree = 5;
  Problem problem = chainProblem(c);
  problem.degree = 4;
  auto chain = ChainParametrization::build(problem);
  ASSERT_FALSE(chain.ok());
  EXPECT_NE(chain.error().find("field 'degree' = 4"), std::string::npos) << chain.error();
  EXPECT_NE(chain.error().find(">= 5"), std::string::npos) << chain.error();
  auto sequential = solveChainSequential(problem, weightsOf({0, 1, 0, 0}), nullptr);
  ASSERT_FALSE(sequential.ok());
  EXPECT_NE(sequential.error().find("field 'degree' = 4"), std::string::npos) << sequential.error();
}

TEST(ChainErrors, ExplicitControlPointsWithWaypointsAreRefused) {
  Problem problem = chainProblem(ChainCase{});
  problem.degree = 8;
  problem.control_points.assign(9, std::nullopt);
  auto chain = ChainParametrization::build(problem);
  ASSERT_FALSE(chain.ok());
  EXPECT_NE(chain.error().find("control_points"), std::string::npos) << chain.error();
  EXPECT_NE(chain.error().find("waypoints"), std::string::npos) << chain.error();
}

TEST(ChainErrors, InvalidWaypointsAreRefusedByTheBuilder) {
  Problem problem = chainProblem(ChainCase{});
  problem.waypoints[1].position = point(1.0, std::nan(""));
  auto chain = ChainParametrization::build(problem);
  ASSERT_FALSE(chain.ok());
  EXPECT_NE(chain.error().find("waypoints[1].position"), std::string::npos) << chain.error();
}

TEST(ChainErrors, InvalidWeightsAreReportedAsInvalidInput) {
  auto chain = ChainParametrization::build(chainProblem(ChainCase{}));
  ASSERT_TRUE(chain.ok());
  ChainSolveInfo info;
  auto z = solveChainJoint(*chain, weightsOf({0, 0, 0, 0}), &info);
  ASSERT_FALSE(z.ok());
  EXPECT_EQ(info.failure, ChainSolveInfo::Failure::kInvalidInput);
  EXPECT_NE(z.error().find("at least one weight"), std::string::npos) << z.error();
}

}  // namespace
}  // namespace smoothbench
