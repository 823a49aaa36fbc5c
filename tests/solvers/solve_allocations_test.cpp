// Heap allocations on the success path of what runs inside every timed solve: validateProblem
// allocates nothing; the composite Solver::solve of one curve allocates nothing at all (its Result
// holds the one segment and the three diagnostics inline). Counted by replacing the global
// operator new in this test executable (this file only).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "solvers/composite_solver.hpp"
#include "solvers/problem.hpp"
#include "support/points.hpp"

namespace {

std::atomic<long> g_allocations{0};

void* countedAllocation(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
  return countedAllocation(size);
}
void* operator new[](std::size_t size) {
  return countedAllocation(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace smoothbench {
namespace {

using testing::point;

// Allocations made by `f` on this thread (the tests run single-threaded).
template <class F>
long allocationsDuring(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

// Every kind of field validateProblem walks: explicit points, weights, obstacles, speeds.
Problem fullProblem(int dim) {
  Problem problem;
  problem.name = "a-problem-name-longer-than-the-small-string-buffer";
  problem.source = "data/scenarios/a-file-name-longer-than-the-small-string-buffer.json";
  problem.dim = dim;
  problem.degree = 7;
  problem.start.position = Point::Zero(dim);
  problem.goal.position = Point::Constant(dim, 4.0);
  problem.start.speed = 3.0;
  problem.goal.yaw_deg = 45.0;
  problem.weights = {{0.2, 0.8}, {0.0, 1.0, 0.1, 0.01}};
  problem.turning_radius = 1.5;
  problem.obstacles = {{Point::Constant(dim, 2.0), 0.5}, {Point::Constant(dim, 3.0), 0.25}};
  return problem;
}

TEST(SolveAllocations, CountingSeesAnAllocation) {
  // The counter works: a failure builds its message on the heap.
  Problem problem = fullProblem(2);
  problem.obstacles[1].radius = -1.0;
  EXPECT_GT(allocationsDuring([&] { EXPECT_FALSE(validateProblem(problem).ok()); }), 0);
}

TEST(SolveAllocations, ValidateProblemAllocatesNothingOnSuccess) {
  for (int dim : {2, 3}) {
    Problem problem = fullProblem(dim);
    EXPECT_EQ(allocationsDuring([&] { EXPECT_TRUE(validateProblem(problem).ok()); }), 0) << dim;
    problem.control_points.assign(8, std::nullopt);
    problem.control_points[0] = Point::Zero(dim);
    problem.control_points[7] = Point::Constant(dim, 4.0);
    EXPECT_EQ(allocationsDuring([&] { EXPECT_TRUE(validateProblem(problem).ok()); }), 0) << dim;
  }
}

TEST(SolveAllocations, CompositeSolveAllocatesNothing) {
  const auto solver = makeCompositeSolver();
  const auto params = resolveParams(solver->parameters(), {{"w1", 0.2}, {"w2", 0.8}});
  ASSERT_TRUE(params.ok());
  for (int dim : {2, 3}) {
    // Without obstacles: the avoidance (clearance check, possible splits into a chain) builds
    // its own data and is measured by bench/microbench/microbench_obstacles.cpp.
    Problem problem = fullProblem(dim);
    problem.obstacles.clear();
    ASSERT_TRUE(solver->solve(problem, *params).ok());  // energy matrices cached
    long during = 0;
    {
      const long before = g_allocations.load();
      const Result result = solver->solve(problem, *params);
      during = g_allocations.load() - before;
      ASSERT_TRUE(result.ok()) << result.message;
    }
    // Nothing in validation, the template, the parameter lookup, the linear solve or the Result
    // (one segment and three diagnostics fit inline).
    EXPECT_EQ(during, 0) << dim;
  }
}

}  // namespace
}  // namespace smoothbench
