// Solver::solve around solveImpl, with test-only solvers: what a solver declares it cannot take
// is refused before solveImpl runs; the summary's path kind agrees with status and path; nothing
// escapes (exceptions, an ok without a path).
#include "solvers/solver.hpp"
#include "support/points.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace smoothbench {
namespace {

using testing::point;

class TestSolver final : public Solver {
 public:
  using Body = std::function<Result(const Problem&)>;
  TestSolver(SolverCapabilities can, Body body) : can_(can), body_(std::move(body)) {}

  std::string_view name() const override { return "test-solver"; }
  std::string_view description() const override { return "test-only solver"; }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> none;
    return none;
  }
  SolverCapabilities capabilities() const override { return can_; }
  int calls() const { return calls_; }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues&) const override {
    ++calls_;
    return body_(problem);
  }

 private:
  SolverCapabilities can_;
  Body body_;
  mutable int calls_ = 0;
};

Problem problemIn(int dim) {
  Problem problem;
  problem.name = "wrapper";
  problem.dim = dim;
  problem.start.position = Point::Zero(dim);
  problem.goal.position = Point::Constant(dim, 1.0);
  return problem;
}

Path linePath(const Problem& problem) {
  return Path{problem.dim, {LineSegment{problem.start.position, problem.goal.position}}};
}

Result okLine(const Problem& problem) {
  Result result;
  result.status = SolveStatus::kOk;
  result.message.clear();
  result.path = linePath(problem);
  return result;  // path_kind left at kNone: Solver::solve makes it kAnswer
}

SolverCapabilities planarOnly() {
  SolverCapabilities can;
  can.minimizes = "nothing (test)";
  can.spatial = false;
  return can;
}

TEST(SolverSolve, RefusesADimensionTheSolverDoesNotTakeBeforeItRuns) {
  const TestSolver planar(planarOnly(), okLine);
  const Result refused = planar.solve(problemIn(3), ParamValues());
  EXPECT_EQ(refused.status, SolveStatus::kUnsupported);
  EXPECT_EQ(refused.message, "test-solver does not take 3D problems (its capabilities: 2D only)");
  EXPECT_TRUE(refused.path.empty());
  EXPECT_EQ(planar.calls(), 0);
  EXPECT_TRUE(planar.solve(problemIn(2), ParamValues()).ok());
  EXPECT_EQ(planar.calls(), 1);

  SolverCapabilities spatial_only = planarOnly();
  spatial_only.planar = false;
  spatial_only.spatial = true;
  const TestSolver spatial(spatial_only, okLine);
  EXPECT_EQ(spatial.solve(problemIn(2), ParamValues()).message,
            "test-solver does not take 2D problems (its capabilities: 3D only)");
  EXPECT_TRUE(spatial.solve(problemIn(3), ParamValues()).ok());
  EXPECT_EQ(spatial.calls(), 1);
}

TEST(SolverSolve, AnInvalidProblemNeverReachesTheSolver) {
  const TestSolver solver(SolverCapabilities{}, okLine);
  Problem problem = problemIn(2);
  problem.turning_radius = 0.0;
  const Result result = solver.solve(problem, ParamValues());
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("field 'turning_radius' = 0"), std::string::npos) << result.message;
  EXPECT_EQ(solver.calls(), 0);
}

TEST(SolverSolve, PathKindAgreesWithStatusAndPath) {
  const Problem problem = problemIn(2);
  // ok: always the answer.
  EXPECT_EQ(TestSolver({}, okLine).solve(problem, {}).summary.path_kind, PathKind::kAnswer);
  // A failure without a path: nothing, whatever the solver said.
  const TestSolver empty({}, [](const Problem&) {
    Result result = Result::failure(SolveStatus::kNotConverged, "stopped");
    result.summary.path_kind = PathKind::kLastIterate;
    return result;
  });
  EXPECT_EQ(empty.solve(problem, {}).summary.path_kind, PathKind::kNone);
  // A failure keeping its last iterate: kept as the solver says, with the counts.
  const TestSolver iterate({}, [](const Problem& p) {
    Result result = Result::failure(SolveStatus::kIterationLimit, "limit");
    result.path = linePath(p);
    result.summary.iterations = 7;
    result.summary.evaluations = 12;
    result.summary.path_kind = PathKind::kLastIterate;
    return result;
  });
  const Result kept = iterate.solve(problem, {});
  EXPECT_EQ(kept.summary.path_kind, PathKind::kLastIterate);
  EXPECT_EQ(kept.summary.iterations, 7);
  EXPECT_EQ(kept.summary.evaluations, 12);
}

TEST(SolverSolve, ExceptionsAndOkWithoutAPathBecomeInternalErrors) {
  const Problem problem = problemIn(2);
  const Result thrown = TestSolver({}, [](const Problem&) -> Result {
                          throw std::runtime_error("deliberate");
                        }).solve(problem, {});
  EXPECT_EQ(thrown.status, SolveStatus::kInternalError);
  EXPECT_EQ(thrown.message, "test-solver threw: deliberate");
  const Result pathless = TestSolver({}, [](const Problem&) {
                            Result result;
                            result.status = SolveStatus::kOk;
                            return result;
                          }).solve(problem, {});
  EXPECT_EQ(pathless.status, SolveStatus::kInternalError);
  EXPECT_EQ(pathless.message, "test-solver reported ok but returned no path");
}

}  // namespace
}  // namespace smoothbench
