// exact-bending and exact-length through waypoints: over the free points z of the composite joint
// solve's C2 chain parametrization (solvers/bezier_chain.hpp). On small 2D and 3D chains the
// answer is a chain of that family (it is apply(z) of its own z, C2 at every join, through the
// waypoints, fixed headings met), no worse than the composite joint chain (which the family
// contains) in the solver's functional as the harness measures it (adaptive quadrature), its
// central-difference gradient over z is ~0, and random steps in z never decrease the functional
// (an independent check of a local minimum). The chain Hessian of the smoothed length is checked
// against finite differences of its gradient.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "baselines/bezier_variables.hpp"
#include "baselines/smoothed_length_model.hpp"
#include "solvers/bezier_chain.hpp"
#include "solvers/chain_composite.hpp"
#include "support/conformance_checks.hpp"
#include "support/optimizing_baselines.hpp"

namespace smoothbench {
namespace {

using testing::builtinSolver;
using testing::diagnosticNumber;
using testing::point;
using testing::solveWith;

using Segments = std::vector<ControlPoints>;
using Functional = double (*)(const Segments&);

double chainBending(const Segments& segments) {
  double sum = 0.0;
  for (const ControlPoints& points : segments) sum += bendingEnergy(BezierCurve(points)).value;
  return sum;
}

double chainLength(const Segments& segments) {
  double sum = 0.0;
  for (const ControlPoints& points : segments) sum += arcLength(BezierCurve(points)).value;
  return sum;
}

Problem chain2d() {
  Problem problem;
  problem.name = "chain-2d-deg6";
  problem.dim = 2;
  problem.degree = 6;
  problem.start = Pose{point(0, 0), 0.0, 0.0, std::nullopt};
  problem.waypoints = {Waypoint{point(5, 2), std::nullopt, std::nullopt},
                       Waypoint{point(10, 2), Heading{-10.0, 0.0}, std::nullopt}};
  problem.goal = Pose{point(15, 0), -20.0, 0.0, std::nullopt};
  return problem;
}

Problem chain3d() {
  Problem problem;
  problem.name = "chain-3d-deg7";
  problem.dim = 3;
  problem.degree = 7;
  problem.start = Pose{point(0, 0, 0), 0.0, 0.0, std::nullopt};
  problem.waypoints = {Waypoint{point(4, 3, 1), std::nullopt, std::nullopt},
                       Waypoint{point(9, 2, 2), Heading{-30.0, 10.0}, 5.0}};
  problem.goal = Pose{point(13, 5, 2), 45.0, 0.0, std::nullopt};
  return problem;
}

std::vector<Problem> chainProblems() {
  return {chain2d(), chain3d()};
}

ChainParametrization chainOf(const Problem& problem) {
  auto chain = ChainParametrization::build(problem);
  if (!chain) throw std::runtime_error(chain.error());
  return std::move(chain).value();
}

Segments resultSegments(const Result& result) {
  Segments segments;
  for (const auto& segment : result.path.segments)
    segments.push_back(std::get<BezierSegment>(segment).curve.controlPoints());
  return segments;
}

// The free points of a chain: every free point is one control point of its own segment.
FreePoints freePointsOf(const ChainParametrization& chain, const Segments& segments) {
  FreePoints z(chain.freePointCount(), chain.dim());
  for (int k = 0; k < chain.freePointCount(); ++k) {
    const ChainLocation& at = chain.location(k);
    z.row(k) = segments[static_cast<size_t>(at.segment)].row(at.row);
  }
  return z;
}

Segments compositeChain(const ChainParametrization& chain, std::array<double, 4> weights) {
  CompositeWeights w;
  w.w = weights;
  auto z = solveChainJoint(chain, w, nullptr);
  if (!z) throw std::runtime_error(z.error());
  return chain.apply(*z);
}

// The largest distance between start, waypoints and goal: the problem's length scale.
double scaleOf(const Problem& problem) {
  double scale = 0.0;
  for (int a = 0; a <= segmentCount(problem); ++a) {
    for (int b = a + 1; b <= segmentCount(problem); ++b)
      scale = std::max(scale, (junctionPosition(problem, a) - junctionPosition(problem, b)).norm());
  }
  return scale;
}

// The answer belongs to the family: it is apply(z) of its own free points (so C2 by
// construction), and independently of that C2 at every join, through every waypoint, with every
// fixed heading.
void expectChainOfTheFamily(const Problem& problem, const Result& result) {
  const ChainParametrization chain = chainOf(problem);
  const Segments segments = resultSegments(result);
  ASSERT_EQ(static_cast<int>(segments.size()), chain.segmentCount());
  const Segments rebuilt = chain.apply(freePointsOf(chain, segments));
  const double scale = scaleOf(problem);
  for (size_t s = 0; s < segments.size(); ++s) {
    EXPECT_LE((rebuilt[s] - segments[s]).cwiseAbs().maxCoeff(), 1e-12 * scale) << "segment " << s;
  }
  for (size_t s = 0; s + 1 < segments.size(); ++s) {
    const BezierCurve incoming(segments[s]);
    const BezierCurve outgoing(segments[s + 1]);
    for (int order = 0; order <= 2; ++order) {
      const Point end = incoming.derivative(1.0, order);
      const Point begin = outgoing.derivative(0.0, order);
      EXPECT_LE((end - begin).norm(), 1e-9 * std::max(1.0, end.norm()))
          << problem.name << ": join " << s << " derivative " << order;
    }
    const Waypoint& waypoint = problem.waypoints[s];
    EXPECT_LE((incoming.evaluate(1.0) - waypoint.position).norm(), 1e-12 * scale);
    if (waypoint.heading) {
      const Point u =
          headingVector(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, problem.dim);
      const Point tangent = incoming.derivative(1.0, 1);
      EXPECT_LE((tangent.normalized() - u).norm(), 1e-12) << problem.name << ": join " << s;
      if (waypoint.speed) {
        EXPECT_NEAR(tangent.norm(), *waypoint.speed, 1e-12 * *waypoint.speed);
      }
    }
  }
  testing::expectPosesMetAndFiniteMetrics(problem, result);
}

// Central differences of F(apply(z)) over every coordinate of z, step h_relative · scale, made
// dimensionless: |∇F| · scale / F.
double relativeFdGradient(const ChainParametrization& chain, const FreePoints& z, Functional f,
                          double scale, double h_relative) {
  const double h = h_relative * scale;
  double sum = 0.0;
  for (int k = 0; k < z.rows(); ++k) {
    for (int c = 0; c < z.cols(); ++c) {
      FreePoints plus = z;
      FreePoints minus = z;
      plus(k, c) += h;
      minus(k, c) -= h;
      const double g = (f(chain.apply(plus)) - f(chain.apply(minus))) / (2.0 * h);
      sum += g * g;
    }
  }
  return std::sqrt(sum) * scale / f(chain.apply(z));
}

// Random directions in z (seeded), each at several step sizes: none may decrease F by more than
// `slack` (relative).
void expectNoRandomStepDecreases(const ChainParametrization& chain, const FreePoints& z,
                                 Functional f, double scale, const std::vector<double>& steps,
                                 double slack) {
  std::mt19937 generator(20261223u);
  std::normal_distribution<double> normal;
  const double value = f(chain.apply(z));
  for (int trial = 0; trial < 40; ++trial) {
    FreePoints direction(z.rows(), z.cols());
    for (Eigen::Index i = 0; i < direction.size(); ++i) direction.data()[i] = normal(generator);
    direction /= direction.norm();
    for (double step : steps) {
      const double moved = f(chain.apply(z + (step * scale) * direction));
      EXPECT_GE(moved, value * (1.0 - slack)) << "trial " << trial << " step " << step;
    }
  }
}

// What a minimum over the chain must satisfy, for one functional.
struct MinimumCheck {
  Functional functional;
  // Composite joint chains (weights) of the family that the answer must not be worse than.
  std::vector<std::array<double, 4>> composite_weights;
  double fd_step_relative;  // central differences over z, step · scale
  double fd_bound;          // bound on |∇F| · scale / F
  std::vector<double> random_steps;
  double random_slack;  // relative decrease allowed for a random step (rounding)
};

// The answer is a chain of the family, no worse than the composite chains, reports the harness's
// value as its objective, is stationary by central differences and no random step decreases it.
void expectChainMinimum(const Problem& problem, const Result& result, const MinimumCheck& check) {
  ASSERT_TRUE(result.ok()) << result.message;
  expectChainOfTheFamily(problem, result);
  EXPECT_EQ(diagnosticNumber(result, "segments"), segmentCount(problem));
  const ChainParametrization chain = chainOf(problem);
  const FreePoints z = freePointsOf(chain, resultSegments(result));
  const double value = check.functional(chain.apply(z));
  for (const std::array<double, 4>& weights : check.composite_weights) {
    EXPECT_LE(value, check.functional(compositeChain(chain, weights)) * (1 + 1e-12));
  }
  EXPECT_NEAR(result.summary.objective.value(), value, 1e-11 * value);
  const double scale = scaleOf(problem);
  EXPECT_LT(relativeFdGradient(chain, z, check.functional, scale, check.fd_step_relative),
            check.fd_bound);
  expectNoRandomStepDecreases(chain, z, check.functional, scale, check.random_steps,
                              check.random_slack);
}

TEST(ChainExactBending, IsAStationaryMinimumOverTheChainNoWorseThanComposite) {
  const Solver& solver = builtinSolver("exact-bending");
  for (const Problem& problem : chainProblems()) {
    for (const char* init : {"composite", "linear"}) {
      SCOPED_TRACE(problem.name + " init=" + init);
      const Result result = solveWith(solver, problem, {{"init", std::string(init)}});
      // The composite joint chain (w1 = 0, w2 = 1, the start for init=composite) is in the
      // family. The differences' truncation error goes like h²: ~4e−5 at h = 1e−5 · scale, ~1e−7
      // at the step used. ∫κ²ds is not convex: small random steps only.
      expectChainMinimum(problem, result,
                         {chainBending, {{0, 1, 0, 0}}, 1e-6, 1e-5, {1e-4, 1e-3, 1e-2}, 1e-10});
    }
  }
}

TEST(ChainExactBending, BothStartsReachTheSameChain) {
  // ∫κ²ds is not convex, but on these gentle chains both starts must find the same minimum:
  // a second, independent descent to the answer.
  const Solver& solver = builtinSolver("exact-bending");
  for (const Problem& problem : chainProblems()) {
    SCOPED_TRACE(problem.name);
    const Result composite = solveWith(solver, problem, {{"init", std::string("composite")}});
    const Result linear = solveWith(
        solver, problem, {{"init", std::string("linear")}, {"algorithm", std::string("LD_SLSQP")}});
    ASSERT_TRUE(composite.ok()) << composite.message;
    ASSERT_TRUE(linear.ok()) << linear.message;
    const double a = chainBending(resultSegments(composite));
    const double b = chainBending(resultSegments(linear));
    EXPECT_NEAR(a, b, 1e-8 * a);
  }
}

// A U-turn leg (heading reversed at the waypoint) lets ∫κ²ds decrease as the chain grows, as the
// U-turn of one curve does: never ok. SLSQP's descent walks out and is stopped as a runaway;
// LBFGS stalls on the near-cusps on the way (not converged). Both keep the best iterate.
TEST(ChainExactBending, UTurnChainIsNeverOk) {
  Problem problem;
  problem.name = "chain-u-turn";
  problem.dim = 2;
  problem.degree = 8;
  problem.start = Pose{point(0, 0), 0.0, 0.0, std::nullopt};
  problem.waypoints = {Waypoint{point(0, 4), Heading{180.0, 0.0}, std::nullopt}};
  problem.goal = Pose{point(-6, 4), 180.0, 0.0, std::nullopt};
  const Solver& solver = builtinSolver("exact-bending");
  const Result slsqp = solveWith(solver, problem, {{"algorithm", std::string("LD_SLSQP")}});
  EXPECT_EQ(slsqp.status, SolveStatus::kNotConverged) << slsqp.message;
  EXPECT_NE(slsqp.message.find("no minimizer"), std::string::npos) << slsqp.message;
  EXPECT_EQ(testing::diagnosticText(slsqp, "runaway"), "yes");
  const Result lbfgs = solveWith(solver, problem);
  EXPECT_FALSE(lbfgs.ok()) << lbfgs.message;
  EXPECT_FALSE(lbfgs.message.empty());
  for (const Result* result : {&slsqp, &lbfgs}) {
    EXPECT_EQ(result->summary.path_kind, PathKind::kLastIterate);
    ASSERT_EQ(result->path.segments.size(), 2u);
  }
  // The runaway's chain is far lower in ∫κ²ds and far longer than the composite one.
  const ChainParametrization chain = chainOf(problem);
  const Segments composite = compositeChain(chain, {0, 1, 0, 0});
  EXPECT_LT(chainBending(resultSegments(slsqp)), 0.5 * chainBending(composite));
  EXPECT_GT(chainLength(resultSegments(slsqp)), 10 * chainLength(composite));
}

TEST(ChainExactLength, IsTheMinimumOverTheChainNoLongerThanComposite) {
  const Solver& solver = builtinSolver("exact-length");
  for (const Problem& problem : chainProblems()) {
    for (const char* init : {"linear", "composite"}) {
      SCOPED_TRACE(problem.name + " init=" + init);
      const Result result = solveWith(solver, problem, {{"init", std::string(init)}});
      // Length minimizers slow down almost to a stop (min speed ~1e−2 of the mean here), where L
      // has third derivatives ~ 1/speed²: a small step keeps the differences' error below 1e−7.
      // L is convex in z: no step of any size decreases it (the answer is within ε = 1e−9 · scale
      // of the minimum).
      expectChainMinimum(
          problem, result,
          {chainLength, {{1, 0, 0, 0}, {0, 1, 0, 0}}, 1e-7, 1e-6, {1e-6, 1e-3, 1e-1}, 1e-9});
    }
  }
}

TEST(ChainExactLength, LimitedMemoryHessianNeverClaimsAWorseAnswer) {
  // Ipopt's L-BFGS is slow on chains (the length has flat directions: points sliding along the
  // curve); whatever it reaches, ok must mean the minimum and anything else a limit.
  const Solver& solver = builtinSolver("exact-length");
  for (const Problem& problem : chainProblems()) {
    SCOPED_TRACE(problem.name);
    const Result exact = solveWith(solver, problem);
    const Result quasi = solveWith(
        solver, problem, {{"hessian", std::string("limited-memory")}, {"max_iterations", 300.0}});
    ASSERT_TRUE(exact.ok()) << exact.message;
    if (quasi.ok()) {
      EXPECT_NEAR(chainLength(resultSegments(quasi)), chainLength(resultSegments(exact)),
                  1e-9 * chainLength(resultSegments(exact)));
    } else {
      EXPECT_EQ(quasi.status, SolveStatus::kIterationLimit) << quasi.message;
      EXPECT_EQ(quasi.summary.path_kind, PathKind::kLastIterate);
    }
  }
}

TEST(ChainSmoothedLength, GradientAndBandedHessianMatchFiniteDifferences) {
  for (const Problem& problem : chainProblems()) {
    SCOPED_TRACE(problem.name);
    const ChainParametrization chain = chainOf(problem);
    const Segments start = compositeChain(chain, {0, 1, 0, 0});
    const BezierVariables variables = BezierVariables::chain(chain, freePointsOf(chain, start));
    SmoothedLengthModel model(variables);
    const int n = model.size();
    ASSERT_EQ(n, chain.freePointCount() * chain.dim());
    std::vector<double> x = variables.start();
    const double epsilon = 1e-2 * scaleOf(problem);
    std::vector<double> gradient(static_cast<size_t>(n));
    std::vector<double> hessian(static_cast<size_t>(model.hessianNonzeros()));
    const double value = model.smoothedLength(x.data(), epsilon, gradient.data(), hessian.data());
    EXPECT_NEAR(value, chainLength(start), epsilon * chain.segmentCount());

    // The lower triangle into a dense symmetric matrix; the structure has no duplicates.
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXi seen = Eigen::MatrixXi::Zero(n, n);
    for (int k = 0; k < model.hessianNonzeros(); ++k) {
      const int r = model.hessianRows()[static_cast<size_t>(k)];
      const int c = model.hessianColumns()[static_cast<size_t>(k)];
      ASSERT_GE(r, c);
      ASSERT_EQ(seen(r, c)++, 0);
      dense(r, c) = dense(c, r) = hessian[static_cast<size_t>(k)];
    }
    EXPECT_LT(model.hessianNonzeros(), n * (n + 1) / 2) << "banded, not dense";

    const double h = 1e-6 * scaleOf(problem);
    for (int k = 0; k < n; ++k) {
      std::vector<double> plus = x;
      std::vector<double> minus = x;
      plus[static_cast<size_t>(k)] += h;
      minus[static_cast<size_t>(k)] -= h;
      std::vector<double> g_plus(static_cast<size_t>(n));
      std::vector<double> g_minus(static_cast<size_t>(n));
      const double f_plus = model.smoothedLength(plus.data(), epsilon, g_plus.data(), nullptr);
      const double f_minus = model.smoothedLength(minus.data(), epsilon, g_minus.data(), nullptr);
      EXPECT_NEAR(gradient[static_cast<size_t>(k)], (f_plus - f_minus) / (2 * h), 1e-7);
      for (int l = 0; l < n; ++l) {
        const double fd =
            (g_plus[static_cast<size_t>(l)] - g_minus[static_cast<size_t>(l)]) / (2 * h);
        EXPECT_NEAR(dense(l, k), fd, 1e-6 * dense.norm()) << "entry " << l << ", " << k;
      }
    }
  }
}

TEST(ChainOptimizingBaselines, DegreeBelowFiveWithWaypointsIsAnInputError) {
  Problem problem = chain2d();
  problem.degree = 4;
  for (const char* name : {"exact-bending", "exact-length"}) {
    const Result result = solveWith(builtinSolver(name), problem);
    EXPECT_EQ(result.status, SolveStatus::kInvalidInput) << name;
    EXPECT_NE(result.message.find("degree"), std::string::npos) << result.message;
  }
}

}  // namespace
}  // namespace smoothbench
