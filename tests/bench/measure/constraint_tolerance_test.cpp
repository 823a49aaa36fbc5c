// The constraint check's tolerances follow the rounding of the quantities compared (issue 25;
// bench/measure/constraint_check.hpp, bench/README.md "Constraints are part of ok"): a degree-16
// composite chain 68 m long whose last leg is 5e-5 m has its goal speed |P'(1)| = 16 |p_n −
// p_{n−1}| off by ~2e-9 relative, only because p_{n−1} is stored next to p_n ≈ 68 m (ε/2 · 68 ≈
// 7e-15 m on a step of 3e-6 m); it was a false constraint_violation under a fixed 1e-9 relative
// tolerance and is ok now. Random chains with very uneven legs (1e-5 m to 100 m, up to 1000 m from
// the origin, degrees 5 to 16, both joinings, 2D and 3D): composite's exact answer is never a
// constraint_violation. The rounding allowance stays small: a speed, position or heading error
// far above it is still reported.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench/measure/constraint_check.hpp"
#include "bench/run/measure_result.hpp"
#include "solvers/composite_solver.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

Result solveComposite(const Problem& problem, const ParamSettings& setting) {
  const auto solver = makeCompositeSolver();
  auto params = resolveParams(solver->parameters(), setting);
  EXPECT_TRUE(params.ok()) << params.error();
  return params.ok() ? solver->solve(problem, *params)
                     : Result::failure(SolveStatus::kInvalidInput, params.error());
}

ResultRow measured(const Problem& problem, const Result& result) {
  const auto solver = makeCompositeSolver();
  return measureResult(problem, solver->capabilities(), result,
                       identityRow(*solver, problem, "", ""));
}

// The chain: 68 m, degree 16, the last leg 5e-5 m long (its default goal speed).
Problem longChainWithATinyLastLeg() {
  Problem problem;
  problem.name = "68 m chain, 5e-5 m last leg";
  problem.dim = 2;
  problem.degree = 16;
  problem.start.position = point(0.0, 0.0);
  problem.start.yaw_deg = 0.0;
  for (const Point& p : {point(20.0, 6.0), point(45.0, -4.0), point(68.0 - 5e-5, 0.0)}) {
    Waypoint waypoint;
    waypoint.position = p;
    problem.waypoints.push_back(waypoint);
  }
  problem.goal.position = point(68.0, 0.0);
  problem.goal.yaw_deg = 0.0;
  return problem;
}

TEST(ConstraintTolerance, TheLongChainWithATinyLastLegIsOkNotAViolation) {
  const Problem problem = longChainWithATinyLastLeg();
  for (const char* joining : {"joint", "sequential"}) {
    SCOPED_TRACE(joining);
    const Result result =
        solveComposite(problem, {{"w1", 0.0}, {"w2", 1.0}, {"joining", std::string(joining)}});
    ASSERT_TRUE(result.ok()) << result.message;
    const auto& last = std::get<BezierSegment>(result.path.segments.back()).curve;
    const double wanted = (problem.goal.position - problem.waypoints.back().position).norm();
    const double got = last.endDerivative(1).norm();
    // The case of the issue: the fixed relative tolerance alone is missed, by rounding only.
    EXPECT_GT(std::abs(got - wanted) / wanted, 1e-9);
    EXPECT_LT(std::abs(got - wanted) / wanted, 1e-8);
    EXPECT_TRUE(constraintViolations(result.path, problem, {}).empty());
    const ResultRow row = measured(problem, result);
    EXPECT_NE(row.status, "constraint_violation") << row.message;
  }
}

// A real error far above the rounding is still a violation: the goal speed off by 1e-6 relative,
// the goal heading turned by 1e-5 rad, the goal 1e-6 m away.
TEST(ConstraintTolerance, ErrorsFarAboveTheRoundingAreStillViolations) {
  const Problem problem = longChainWithATinyLastLeg();
  const Result result = solveComposite(problem, {{"w1", 0.0}, {"w2", 1.0}});
  ASSERT_TRUE(result.ok()) << result.message;
  const double wanted = (problem.goal.position - problem.waypoints.back().position).norm();

  Problem faster = problem;
  faster.goal.speed = wanted * (1.0 + 1e-6);
  const auto speed = constraintViolations(result.path, faster, {});
  ASSERT_EQ(speed.size(), 1u);
  EXPECT_NE(speed[0].find("goal speed"), std::string::npos) << speed[0];

  Problem turned = problem;
  turned.goal.yaw_deg = 1e-5 * 180.0 / std::numbers::pi;
  const auto heading = constraintViolations(result.path, turned, {});
  ASSERT_EQ(heading.size(), 1u);
  EXPECT_NE(heading[0].find("goal heading"), std::string::npos) << heading[0];

  Problem moved = problem;
  moved.goal.position = point(68.0, 1e-6);
  const auto position = constraintViolations(result.path, moved, {});
  ASSERT_FALSE(position.empty());
  EXPECT_NE(position[0].find("goal position"), std::string::npos) << position[0];
}

// A random unit vector of `dim` coordinates.
Point randomDirection(std::mt19937& random, int dim) {
  std::normal_distribution<double> normal;
  for (;;) {
    const double x = normal(random), y = normal(random), z = dim == 3 ? normal(random) : 0.0;
    const double norm = std::sqrt(x * x + y * y + z * z);
    if (norm < 1e-3) continue;
    return dim == 3 ? point(x / norm, y / norm, z / norm) : point(x / norm, y / norm);
  }
}

double randomYaw(std::mt19937& random) {
  return std::uniform_real_distribution<double>(-180.0, 180.0)(random);
}

// Legs log-uniform in [1e-5, 100] m, so neighbours can differ by seven orders of magnitude.
double randomLeg(std::mt19937& random) {
  return std::pow(10.0, std::uniform_real_distribution<double>(-5.0, 2.0)(random));
}

TEST(ConstraintTolerance, CompositeExactAnswersOnVeryUnevenRandomChainsAreNeverViolations) {
  std::mt19937 random(25);
  int solved = 0, beyond_fixed_tolerance = 0;
  for (int i = 0; i < 300; ++i) {
    Problem problem;
    problem.name = "uneven " + std::to_string(i);
    problem.dim = i % 3 == 0 ? 3 : 2;
    const int waypoints = std::uniform_int_distribution<int>(0, 4)(random);
    problem.degree = std::uniform_int_distribution<int>(waypoints > 0 ? 5 : 3, 16)(random);
    const double offset = std::pow(10.0, std::uniform_real_distribution<double>(0.0, 3.0)(random));
    Point at = offset * randomDirection(random, problem.dim);
    problem.start.position = at;
    problem.start.yaw_deg = randomYaw(random);
    problem.goal.yaw_deg = randomYaw(random);
    if (problem.dim == 3) {
      problem.start.pitch_deg = std::uniform_real_distribution<double>(-60.0, 60.0)(random);
      problem.goal.pitch_deg = std::uniform_real_distribution<double>(-60.0, 60.0)(random);
    }
    for (int w = 0; w < waypoints; ++w) {
      at = at + randomLeg(random) * randomDirection(random, problem.dim);
      Waypoint waypoint;
      waypoint.position = at;
      problem.waypoints.push_back(waypoint);
    }
    problem.goal.position = at + randomLeg(random) * randomDirection(random, problem.dim);
    if (random() % 3 == 0) problem.start.speed = randomLeg(random);
    if (random() % 3 == 0) problem.goal.speed = randomLeg(random);
    if (!validateProblem(problem).ok()) continue;  // e.g. a waypoint reversing its legs
    const double w1 = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    const ParamSettings setting{
        {"w1", w1},
        {"w2", 1.0 - w1},
        {"joining", std::string(random() % 2 == 0 ? "joint" : "sequential")}};
    SCOPED_TRACE(problem.name + ", degree " + std::to_string(problem.degree) + ", " +
                 std::to_string(waypoints) + " waypoints");
    const Result result = solveComposite(problem, setting);
    if (!result.ok()) continue;  // e.g. singular at a high degree: not an answer to judge
    ++solved;
    // What measureResult decides constraint_violation by (composite declares nothing free here);
    // every tenth answer also goes the whole way through measureResult (metrics are the cost).
    const auto violations = constraintViolations(result.path, problem, {});
    EXPECT_TRUE(violations.empty()) << violations.front();
    EXPECT_FALSE(result.summary.free_end_speed || result.summary.free_end_pitch);
    if (i % 10 == 0) {
      const ResultRow row = measured(problem, result);
      EXPECT_NE(row.status, "constraint_violation") << row.message;
    }
    // How many of these a fixed 1e-9 relative speed tolerance would have called violations.
    const auto& last = std::get<BezierSegment>(result.path.segments.back()).curve;
    const Point& before =
        problem.waypoints.empty() ? problem.start.position : problem.waypoints.back().position;
    const double wanted = problem.goal.speed.value_or((problem.goal.position - before).norm());
    if (std::abs(last.endDerivative(1).norm() - wanted) > 1e-9 * wanted) ++beyond_fixed_tolerance;
  }
  EXPECT_GE(solved, 250);
  // The property is not vacuous: many of these answers miss the fixed tolerance by rounding.
  EXPECT_GE(beyond_fixed_tolerance, 3);
}

}  // namespace
}  // namespace smoothbench
